// The render-level mutation test through sky-render itself (tests/support/scene_mutants.h on the
// demo scenes): every mutant exits 0 with finite, non-negative pixels, or exits 2 with one line
// on stderr without library text; nothing else (exit 1, a signal, a hang). The in-process sweep
// of every mutant is tests/gl/scene_mutation_test.cpp; here every 307th (6 mutants, default suite)
// or every 5th (label slow) goes through the tool, at 32 x 16 pixels (--width/--height override the
// scene's size, which is still read and checked).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "process.h"
#include "scene_mutants.h"
#include "sky/image.h"

namespace {

void sweep(int stride) {
  sky::test::TempDir d("mutants");
  const std::string exe = sky::test::toolPath("SKY_RENDER_EXE", SKY_RENDER_EXE_PATH);
  int tried = 0, clean_errors = 0, successes = 0, other = 0, index = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SKY_SOURCE_DIR "/demo/scenes")) {
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    for (const sky::test::SceneMutant& m : sky::test::sceneMutants(text.str())) {
      if (index++ % stride != 0) continue;
      ++tried;
      const std::string what = entry.path().filename().string() + ": " + m.what;
      std::ofstream(d / "mutant.json") << m.text;
      std::filesystem::remove(d / "out.exr");
      const sky::test::RunResult r = sky::test::runTool(
          {exe, "--scene", d / "mutant.json", "--width", "32", "--height", "16", "--out", d / "out.exr"}, d.path().string(), 120);
      bool ok = false;
      if (r.exit_code == 2) {
        ok = std::count(r.err.begin(), r.err.end(), '\n') == 1 && r.err.rfind("sky-render: ", 0) == 0 &&
             r.err.find("json.exception") == std::string::npos && !std::filesystem::exists(d / "out.exr");
        clean_errors += ok ? 1 : 0;
      } else if (r.exit_code == 0) {
        const sky::Image img = sky::readImageFile(d / "out.exr");
        ok = img.width == 32 && img.height == 16;
        for (float v : img.pixels) ok = ok && std::isfinite(v) && v >= 0;
        successes += ok ? 1 : 0;
      }
      if (!ok) {
        ++other;
        ADD_FAILURE() << what << ": exit " << r.exit_code << " signal " << r.signal << (r.timed_out ? " (timed out)" : "")
                      << "\nstderr: " << r.err;
      }
    }
  }
  std::printf("sky-render on scene mutants: tried %d, clean errors (exit 2, one line) %d, successes (exit 0, finite "
              "pixels) %d, anything else %d\n",
              tried, clean_errors, successes, other);
  EXPECT_EQ(other, 0);
}

TEST(SceneMutationCli, SampleExitsZeroOrTwo) { sweep(307); }
TEST(SceneMutationCli, EveryFifthMutantExitsZeroOrTwo) { sweep(5); }

}  // namespace
