// aerial_perspective_lut: the atmosphere in front of opaque geometry, through the host-targets
// path. A host surface of radiance 0 at eye depth z leaves only the in-scattering between the
// camera and the surface, whose exact value follows from two all-orders radiances:
//   L_in(0, t) = L(x_0, w) - T(x_0, x_t) L(x_t, w)
// (the radiance along w from the camera, minus what arrives at x_t from beyond, attenuated).
// The test compares the centre pixel (distance t = z) with that reference; the threshold comes
// from the froxel sampling (32 slices, 2 steps each, quadratic in distance) measured here.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl/handles.h"
#include "gl_test_env.h"
#include "reference_queries.h"
#include "reference/geometry.h"
#include "reference/transmittance.h"
#include "frame/view_params.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class AerialPerspectiveLutTest : public GlTest {};

constexpr double kDeg = std::numbers::pi / 180.0;

// Host targets of constant radiance 0 and constant window depth for eye depth z.
struct HostSurface {
  gl::Texture color, depth;
  HostSurface(int w, int h, double z, double near_m, double far_m) {
    color = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color.id(), 1, GL_RGBA32F, w, h);
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(color.id(), 0, GL_RGBA, GL_FLOAT, zero);
    depth = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(depth.id(), 1, GL_DEPTH_COMPONENT32F, w, h);
    // Window depth of eye depth z for glm::perspective: ndc = (f + n - 2 n f / z) / (f - n).
    const float ndc = static_cast<float>((far_m + near_m - 2.0 * near_m * far_m / z) / (far_m - near_m));
    const float window = 0.5f * ndc + 0.5f;
    glClearTexImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &window);
  }
};

TEST_F(AerialPerspectiveLutTest, InScatteringInFrontOfASurfaceMatchesTheReference) {
  const model::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const AerialCase ac;
  Scene s;
  s.width = 33;
  s.height = 17;
  s.camera.altitude_m = ac.camera_altitude_m;
  s.camera.heading_deg = ac.heading_deg;
  s.camera.pitch_deg = ac.pitch_deg;
  s.sun.zenith_deg = ac.sun_zenith_deg;
  s.sun.azimuth_deg = ac.sun_azimuth_deg;
  Renderer r(glContext());
  r.setScene(s);
  const std::vector<double>& distances = kAerialDistances;
  const double view_zenith = (90.0 - s.camera.pitch_deg) * kDeg;
  const double r0 = atm.bottom_radius_m + s.camera.altitude_m;
  const double mu = std::cos(view_zenith);
  const std::vector<ReferenceQuery> queries = aerialQueries(atm, ac);
  const auto ref_radiance = referenceRadiance(atm, queries, "aerial-perspective-earth");
  for (size_t k = 0; k < 3; ++k) {
    const double t = distances[k];
    // The host's geometry at distance t, made with the scene view's projection.
    HostSurface surface(s.width, s.height, t, kSceneNearM, kSceneFarM);
    View v = r.sceneView();
    v.host = {surface.color.id(), surface.depth.id()};
    r.render(v);
    ASSERT_TRUE(r.plan().has("aerial_perspective_lut"));
    const Image img = r.readRadiance();
    // Reference along the centre pixel's ray (the camera axis).
    const auto& L0 = ref_radiance[0];
    const auto& Lt = ref_radiance[k + 1];
    const ref::Vec3 a{0, 0, r0};
    const ref::Vec3 b{t * std::sin(view_zenith), 0, r0 + t * mu};
    const auto T = ref::transmittanceBetween(atm, a, b);
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double want = L0[static_cast<size_t>(c)] - T[static_cast<size_t>(c)] * Lt[static_cast<size_t>(c)];
      const double got = img.at(s.width / 2, s.height / 2, c);
      worst = std::max(worst, std::abs(got - want) / want);
      std::printf("t = %6.0f m, channel %d: in-scattering %.5e (reference %.5e)\n", t, c, got, want);
    }
    EXPECT_LT(worst, 0.03) << "t " << t;
  }
}

TEST_F(AerialPerspectiveLutTest, NoOpaqueGeometryPlansAndAllocatesNoVolume) {
  Scene s;
  s.width = 16;
  s.height = 8;
  Renderer r(glContext());
  r.setScene(s);
  r.renderFrame();
  EXPECT_FALSE(r.plan().has("aerial_perspective_lut"));
  EXPECT_FALSE(r.plan().has("terrain"));
  for (const std::string& t : sky::testing::allocatedTextures(r)) EXPECT_NE(t, "aerial_perspective_lut");
  s.terrain.enabled = true;
  r.setScene(s);
  EXPECT_TRUE(r.plan().has("terrain"));
  EXPECT_TRUE(r.plan().has("aerial_perspective_lut"));
}

}  // namespace
}  // namespace sky::test
