// Render-level mutation test over the demo scenes (tests/support/scene_mutants.h: every value
// replaced by huge, tiny, out-of-double, non-integer and wrongly typed values, every key removed,
// unknown keys, truncated files), in one process as sky-render does it: each mutant is either
// rejected with std::invalid_argument (sky-render's exit 2) of one line without library text, by
// the reader or by the renderer (a scene against its atmosphere), or renders with every pixel
// finite and non-negative. Anything else (another exception: exit 1; a NaN; a GL error) fails.
// The image is capped at 32 x 16 pixels; the mutated size is still read and checked. Sample:
// every 53rd mutant (default suite); All: every mutant (label slow).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "gl_test_env.h"
#include "scene_mutants.h"

namespace sky::test {
namespace {

struct Counts {
  int tried = 0, rejected_by_reader = 0, rejected_by_renderer = 0, rendered = 0;
};

void checkMessage(const std::string& m, const std::string& what) {
  EXPECT_EQ(m.find('\n'), std::string::npos) << what << ": " << m;
  for (const char* library : {"json.exception", "basic_filebuf", "filesystem error"}) {
    EXPECT_EQ(m.find(library), std::string::npos) << what << ": " << m;
  }
}

Counts mutate(int stride) {
  Counts n;
  auto renderer = std::make_unique<Renderer>(glContext());
  int index = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SKY_DEMO_SCENES_DIR)) {
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    for (const SceneMutant& m : sceneMutants(text.str())) {
      if (index++ % stride != 0) continue;
      const std::string what = entry.path().filename().string() + ": " + m.what;
      ++n.tried;
      Scene s;
      try {
        s = sceneFromJson(m.text, "mutant.json");
      } catch (const std::invalid_argument& e) {
        checkMessage(e.what(), what);
        ++n.rejected_by_reader;
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not a bad-input error: " << e.what();
        continue;
      }
      s.width = std::min(s.width, 32);
      s.height = std::min(s.height, 16);
      try {
        renderer->setScene(s, OutputRequest{true});
        renderer->renderFrame();
      } catch (const std::invalid_argument& e) {
        checkMessage(e.what(), what);
        ++n.rejected_by_renderer;
        renderer = std::make_unique<Renderer>(glContext());  // a fresh one after a refused scene
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not a bad-input error: " << e.what();
        renderer = std::make_unique<Renderer>(glContext());
        continue;
      }
      const Image img = renderer->readRadiance();
      size_t bad = 0;
      for (float v : img.pixels) bad += std::isfinite(v) && v >= 0 ? 0 : 1;
      EXPECT_EQ(bad, 0u) << what;
      ++n.rendered;
    }
  }
  std::printf("scene mutants tried %d: rejected by the reader %d, by the renderer %d (exit 2, one line), rendered "
              "finite %d (exit 0), anything else %d\n",
              n.tried, n.rejected_by_reader, n.rejected_by_renderer, n.rendered,
              n.tried - n.rejected_by_reader - n.rejected_by_renderer - n.rendered);
  EXPECT_EQ(n.tried, n.rejected_by_reader + n.rejected_by_renderer + n.rendered);
  return n;
}

class SceneMutationTest : public GlTest {};

TEST_F(SceneMutationTest, SampleIsRejectedInOneLineOrRendersFinite) { mutate(53); }

TEST_F(SceneMutationTest, AllMutantsAreRejectedInOneLineOrRenderFinite) { mutate(1); }

}  // namespace
}  // namespace sky::test
