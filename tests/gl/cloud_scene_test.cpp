// The cloud layer checked against the atmosphere it sits in (the fields themselves:
// tests/model/scene_fields_test.cpp).
#include <string>

#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "sky/renderer.h"

namespace sky::test {
namespace {

class CloudSceneGlTest : public GlTest {};

TEST_F(CloudSceneGlTest, LayerMustBeBelowTheAtmosphereTop) {
  Renderer r(glContext());
  Scene s = smallCloudScene(4, 2);
  s.clouds.bottom_m = 20000;
  s.clouds.top_m = 30000;
  try {
    // The earth preset's top is 60 km: 30 km is allowed there. A planet whose atmosphere ends
    // lower is not tested here (no such preset); the check itself is exercised directly.
    r.setScene(s);
  } catch (const std::invalid_argument& e) {
    FAIL() << e.what();
  }
  EXPECT_THROW(validateSceneAgainstAtmosphere(s, 25000), std::invalid_argument);
  try {
    validateSceneAgainstAtmosphere(s, 25000);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clouds.top_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace sky::test
