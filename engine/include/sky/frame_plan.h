#pragma once
// The frame plan: the ordered list of passes the content needs, with their shader permutations,
// how often each runs and why it is there. The renderer runs exactly these passes and allocates
// only what they use, so leaving a feature out of a scene leaves its cost out of the frame. It
// is built when the content changes (or the view crosses the atmosphere's top or changes its
// projection kind), never for a frame where only the camera moved.
#include <string>
#include <utility>
#include <vector>

#include "sky/scene.h"

namespace sky {

// Every pass the engine has; engine/src/frame/pass_table.cpp describes each once (driver,
// shader stages, permutation defines, inputs, outputs).
enum class PassId {
  TransmittanceLut,
  MultipleScatteringLut,
  IrradianceLut,
  CloudNoise,
  CloudWeather,
  CloudShadowMap,
  Terrain,
  AerialPerspectiveLut,
  SkyViewLut,
  BruteForceSky,
  CloudMarch,
  CloudReprojection,
  Sky,
  Tonemap,
  Count
};

// When a planned pass runs: once its inputs changed, or every frame.
enum class PassSchedule {
  AtmosphereChange,  // the atmosphere or its LUT quality (and the first frame)
  SkyViewChange,     // those, or the camera altitude or the sun's zenith at the camera
  CloudSeedChange,   // clouds.seed
  EveryFrame,
};

struct ShaderProgram {
  std::string vertex, fragment, compute;  // files of the compiled-in shader tree ("" = unused)
  std::vector<std::pair<std::string, std::string>> defines;  // per-program defines (the pass's come first)
};

struct PlannedPass {
  PassId id = PassId::Count;
  std::string name;    // one name across driver, shader, reference and test
  std::string stage;   // "fragment" | "compute"
  std::vector<ShaderProgram> programs;  // what the driver runs, in order
  std::vector<std::pair<std::string, std::string>> defines;  // the permutation
  PassSchedule schedule = PassSchedule::EveryFrame;
  std::string reason;
  // Density evaluations per pixel (machine-independent cost), and the shader loop iterations
  // one invocation runs (llvmpipe caps these at 65535 per invocation; see docs/llvmpipe.md).
  long long samples_per_pixel = 0;
  long long loop_iterations = 0;
  std::string define(const std::string& name) const;  // its value, "" when unset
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
  bool operator==(const OutputRequest&) const = default;
};

// What the plan depends on besides the scene's content.
struct PlanContext {
  double atmosphere_top_altitude_m = 60e3;  // of the scene's atmosphere (decides sky-view vs march)
  double camera_altitude_m = 100;           // the view's (the scene camera's when planning a scene)
  bool host_geometry = false;               // the view composites over the host's colour and depth
  bool equirect = false;                    // the view is an equirect capture
};

// View samples of cloud_march beyond quality.steps: each entry into cloud steps back once.
inline constexpr int kCloudMarchStepBacks = 8;
// Optical-depth slices along the sun per cloud shadow-map texel.
inline constexpr int kCloudShadowSlices = 32;

// The passes for `scene` (its camera and size are ignored: `context` has the view's part).
FramePlan planFrame(const Scene& scene, const OutputRequest& output, const PlanContext& context);
// A scene file's own capture view: its camera altitude and projection, no host geometry.
FramePlan planFrame(const Scene& scene, const OutputRequest& output = {});

std::string passScheduleName(PassSchedule s);

}  // namespace sky
