// Soak: one renderer renders a changing sequence of scenes (atmosphere presets, sky methods and
// multiple-scattering models, projections, image sizes, LUT quality levels, clouds on and off
// with their passes, shadow map and reprojection, terrain) and after each cycle the live GL
// objects (textures, buffers, programs, framebuffers, vertex arrays, samplers, queries: counted
// by probing names with glIs*) and the resident memory (/proc/self/statm) are recorded. Flat:
// after the first cycle (which compiles every program and allocates every kind of target) the
// object counts never change, and resident memory grows by less than kMaxGrowthMiB from the end
// of the second cycle to the end of the last. Short: 3 cycles (default suite); Long: cycles for
// SKY_SOAK_SECONDS (default 180 s) per backend, label slow.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

struct GlCensus {
  std::array<int, 7> counts{};  // textures, buffers, programs, framebuffers, vertex arrays, samplers, queries
  bool operator==(const GlCensus&) const = default;
};

const char* const kKinds[] = {"textures", "buffers", "programs", "framebuffers", "vertex arrays", "samplers", "queries"};

// Names are small integers, reused after deletion; every live object has a name below this.
constexpr GLuint kMaxName = 4096;

GlCensus census() {
  GlCensus c;
  for (GLuint n = 1; n < kMaxName; ++n) {
    c.counts[0] += glIsTexture(n) ? 1 : 0;
    c.counts[1] += glIsBuffer(n) ? 1 : 0;
    c.counts[2] += glIsProgram(n) ? 1 : 0;
    c.counts[3] += glIsFramebuffer(n) ? 1 : 0;
    c.counts[4] += glIsVertexArray(n) ? 1 : 0;
    c.counts[5] += glIsSampler(n) ? 1 : 0;
    c.counts[6] += glIsQuery(n) ? 1 : 0;
  }
  return c;
}

std::string text(const GlCensus& c) {
  std::string s;
  for (size_t i = 0; i < c.counts.size(); ++i) s += (i ? ", " : "") + std::to_string(c.counts[i]) + " " + kKinds[i];
  return s;
}

double residentMiB() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  in >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The scenes of one cycle: each differs from the one before in what it plans or allocates.
std::vector<Scene> cycle() {
  std::vector<Scene> scenes;
  const char* presets[] = {"earth", "mars", "hazy-earth", "clear-sky-2016"};
  for (int i = 0; i < 8; ++i) {
    Scene s;
    s.atmosphere = {presets[i % 4], ""};
    s.width = 24 + 8 * (i % 3);
    s.height = 12 + 4 * (i % 2);
    s.sky.quality = atmosphereQualityLevel("low");
    s.sky.quality.sky_view_width = 32 + 16 * (i % 2);
    s.sky.method = i % 4 == 1 ? SkyMethod::PerPixel : i % 4 == 3 ? SkyMethod::BruteForce : SkyMethod::Lut;
    s.sky.multiple_scattering = i % 2 ? MultipleScatteringModel::Hillaire : MultipleScatteringModel::Directional;
    s.sky_march.primary_steps = 8;
    s.sky_march.light_steps = 2;
    s.sun.zenith_deg = 20.0 + 10.0 * i;
    s.camera.projection = i % 3 == 2 ? Projection::Equirect : Projection::Perspective;
    s.camera.altitude_m = i == 5 ? 100000.0 : 100.0 + 50.0 * i;
    s.terrain.enabled = i % 4 == 0 && s.camera.projection == Projection::Perspective;
    s.terrain.cells = 8;
    s.clouds.enabled = i % 2 == 0;
    s.clouds.seed = 0;  // the noise is regenerated once a cycle (soak() changes the seed per cycle)
    s.clouds.time_s = i;
    s.clouds.quality.steps = 8;
    s.clouds.quality.light_steps = 2;
    s.clouds.quality.shadow_map = i == 2;
    s.clouds.quality.shadow_map_size = 32;
    s.clouds.quality.reprojection = i == 4;
    s.clouds.quality.reprojection_pixels = 4;
    s.clouds.quality.pass = i == 6 ? CloudPass::Compute : CloudPass::Fragment;
    scenes.push_back(s);
  }
  return scenes;
}

constexpr double kMaxGrowthMiB = 8;

void soak(double seconds, int min_cycles) {
  Renderer renderer(glContext());
  const std::vector<Scene> scenes = cycle();
  std::vector<GlCensus> censuses;
  std::vector<double> rss;
  const auto t0 = std::chrono::steady_clock::now();
  int frames = 0;
  for (int c = 0;; ++c) {
    for (size_t i = 0; i < scenes.size(); ++i) {
      Scene scene = scenes[i];
      scene.clouds.seed = c % 2;
      renderer.setScene(scene, OutputRequest{i % 2 == 0});
      const auto& times = renderer.renderFrame();
      if (std::getenv("SKY_SOAK_VERBOSE")) {
        for (const PassTime& t : times) std::printf("  scene %zu pass %s %.1f ms\n", i, std::string(t.name).c_str(), t.cpu_ms);
      }
      const Image img = renderer.readRadiance();
      for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0) << "cycle " << c << " scene " << i;
      ++frames;
    }
    glFinish();
    censuses.push_back(census());
    rss.push_back(residentMiB());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("cycle %d (%.1f s): %s; resident %.1f MiB\n", c, elapsed, text(censuses.back()).c_str(), rss.back());
    if (c + 1 >= min_cycles && elapsed >= seconds) break;
  }
  for (size_t c = 1; c < censuses.size(); ++c) {
    EXPECT_EQ(censuses[c], censuses[0]) << "cycle " << c << ": " << text(censuses[c]) << " after " << text(censuses[0]);
  }
  const double growth = rss.back() - rss[1];
  std::printf("%d frames in %zu cycles: GL objects %s every cycle; resident memory %.1f -> %.1f MiB (%+.1f MiB "
              "after the second cycle, gate %.0f MiB)\n",
              frames, censuses.size(), text(censuses[0]).c_str(), rss[1], rss.back(), growth, kMaxGrowthMiB);
  EXPECT_LT(growth, kMaxGrowthMiB);
}

class SoakTest : public GlTest {};

TEST_F(SoakTest, ShortChangingScenesKeepGlObjectsAndMemoryFlat) { soak(0, 3); }

TEST_F(SoakTest, LongChangingScenesKeepGlObjectsAndMemoryFlat) {
  const char* s = std::getenv("SKY_SOAK_SECONDS");
  soak(s && *s ? std::atof(s) : 180.0, 4);
}

}  // namespace
}  // namespace sky::test
