#pragma once
// The frame plan: the ordered list of passes a scene needs, with their shader permutations and
// the reason each is there. The renderer runs exactly these passes and allocates only what they
// use, so leaving a feature out of a scene leaves its cost out of the frame.
#include <string>
#include <utility>
#include <vector>

#include "sky/scene.h"

namespace sky {

struct PlannedPass {
  std::string name;                  // one name across driver, shader, reference and test
  std::string stage;                 // "fragment" | "compute"
  std::vector<std::string> shaders;  // files under shaders/
  std::vector<std::pair<std::string, std::string>> defines;  // permutation
  std::string reason;
  // Density evaluations per pixel (machine-independent cost), and the shader loop iterations
  // one invocation runs (llvmpipe caps these at 65535 per invocation; see docs/llvmpipe.md).
  long long samples_per_pixel = 0;
  long long loop_iterations = 0;
};

struct FramePlan {
  std::vector<PlannedPass> passes;
  bool has(const std::string& name) const;
  std::string toJson() const;  // {"passes":[{"name":...,"stage":...,"defines":{...},"reason":...}]}
};

// What the caller reads back: the physical float image always; the tone-mapped 8-bit image only
// when asked (a float EXR capture plans no tonemap pass).
struct OutputRequest {
  bool tonemapped = false;
};

// What the renderer still holds from earlier frames; a pass whose inputs did not change is left
// out of the plan (a static sun and atmosphere recompute no LUT).
struct FrameCache {
  double atmosphere_top_altitude_m = 60e3;  // of the scene's atmosphere (decides sky-view vs march)
  bool atmosphere_luts_valid = false;       // transmittance, multiple-scattering, irradiance LUTs
  bool sky_view_valid = false;              // sky-view LUT for this camera altitude and sun zenith
  bool host_geometry = false;               // the host gave colour + depth of opaque geometry
  int cloud_noise_seed = -1;                // seed the cloud noise volumes hold (-1: none built)
  int cloud_weather_seed = -1;              // seed the cloud weather map holds (-1: none built)
};

// View samples of cloud_march beyond quality.steps: each entry into cloud steps back once.
inline constexpr int kCloudMarchStepBacks = 8;
// Optical-depth slices along the sun per cloud shadow-map texel.
inline constexpr int kCloudShadowSlices = 32;

FramePlan planFrame(const Scene& scene, const OutputRequest& output, const FrameCache& cache = {});

}  // namespace sky
