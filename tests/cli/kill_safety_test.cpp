// SIGKILL at any moment leaves no partial output under the requested name, and the next
// successful run leaves no temporary behind (sky/model/output_file.h: a locked temporary beside
// the target, renamed into place; stale ones removed by the next write of the same target).
// sky-render writes a 1024 x 1024 float EXR and a PNG over an existing 16 x 16 pair (about a
// second of writing on llvmpipe, so kills land in every phase: start-up, rendering, compressing,
// renaming).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "process.h"
#include "sky/image.h"

namespace {

namespace fs = std::filesystem;

std::string renderExe() { return sky::test::toolPath("SKY_RENDER_EXE", SKY_RENDER_EXE_PATH); }

constexpr int kSide = 1024;

std::vector<std::string> args(const sky::test::TempDir& d, int side) {
  const std::string s = std::to_string(side);
  return {renderExe(), "--width", s, "--height", s, "--quality", "low", "--out", d / "sky.exr", "--out", d / "sky.png"};
}

std::vector<std::string> temporaries(const sky::test::TempDir& d) {
  std::vector<std::string> t;
  for (const auto& e : fs::directory_iterator(d.path())) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".sky-tmp-", 0) == 0) t.push_back(n);
  }
  return t;
}

// The target is the previous complete file or a complete new one, never anything in between.
void expectComplete(const sky::test::TempDir& d, int old_side) {
  for (const char* name : {"sky.exr", "sky.png"}) {
    ASSERT_TRUE(fs::exists(d / name)) << name;
    const sky::Image img = sky::readImageFile(d / name);
    EXPECT_TRUE((img.width == kSide && img.height == kSide) || (img.width == old_side && img.height == old_side))
        << name << " is " << img.width << " x " << img.height;
    EXPECT_EQ(img.pixels.size(), static_cast<size_t>(img.width) * img.height * img.channels);
  }
}

pid_t start(const std::vector<std::string>& argv, const sky::test::TempDir& d) {
  const pid_t pid = sky::test::spawnTool(argv, d.path().string(), "kill");
  EXPECT_GT(pid, 0);
  return pid;
}

void killAndReap(pid_t pid) {
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

TEST(KillSafety, SigkillAtAnyMomentLeavesTheOldOrTheNewFileAndTheNextRunCleansUp) {
  sky::test::TempDir d("kill");
  const int old_side = 16;
  ASSERT_EQ(sky::test::runTool(args(d, old_side), d.path().string()).exit_code, 0);  // the files to protect
  // One full run, for its duration.
  const sky::test::RunResult full = sky::test::runTool(args(d, kSide), d.path().string());
  ASSERT_EQ(full.exit_code, 0) << full.err;
  ASSERT_EQ(sky::test::runTool(args(d, old_side), d.path().string()).exit_code, 0);

  // Kills spread over the whole run.
  const int kills = 6;
  int stale = 0;
  for (int k = 0; k < kills; ++k) {
    const pid_t pid = start(args(d, kSide), d);
    std::this_thread::sleep_for(std::chrono::duration<double>(full.seconds * (k + 0.5) / kills));
    killAndReap(pid);
    expectComplete(d, old_side);
    stale += static_cast<int>(temporaries(d).size());
  }
  // A kill while the EXR is being written: as soon as its temporary has bytes in it.
  bool caught = false;
  {
    const pid_t pid = start(args(d, kSide), d);
    const auto t0 = std::chrono::steady_clock::now();
    while (!caught && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
      for (const std::string& t : temporaries(d)) {
        std::error_code ec;
        if (t.find("sky.exr") != std::string::npos && fs::file_size(d / t, ec) > 0 && !ec) caught = true;
      }
      if (!caught) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    killAndReap(pid);
    expectComplete(d, old_side);
  }
  EXPECT_TRUE(caught) << "never saw the EXR's temporary being written";
  EXPECT_FALSE(temporaries(d).empty()) << "the killed writer's temporary";
  std::printf("%d kills over a %.2f s run left %d temporaries; one kill mid-write (%s)\n", kills, full.seconds, stale,
              caught ? "caught" : "missed");
  // The next successful run replaces the targets and removes every stale temporary.
  const sky::test::RunResult next = sky::test::runTool(args(d, kSide), d.path().string());
  ASSERT_EQ(next.exit_code, 0) << next.err;
  EXPECT_EQ(temporaries(d), std::vector<std::string>{});
  const sky::Image img = sky::readImageFile(d / "sky.exr");
  EXPECT_EQ(img.width, kSide);
  for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0);
}

}  // namespace
