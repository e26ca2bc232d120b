#pragma once
// The renderer: sky, clouds and aerial perspective for a host's views.
//
// Content is set rarely and compared with what the renderer holds: a setter given what is
// already there does nothing, and the atmosphere's LUTs, the cloud noise and the frame plan are
// rebuilt only when their inputs change. Each frame the host gives a View (its own view and
// projection matrices, any camera position in the world frame of sky/view.h, its viewport and
// targets); a frame where only the camera moved validates nothing, plans nothing and builds no
// strings (docs/architecture.md).
//
// Scene files (sky/scene.h) are a convenience over the same calls: setScene sets every content
// field and a capture view from scene.camera, and renderFrame renders that view into the
// renderer's own float target.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "sky/context.h"
#include "sky/frame_plan.h"
#include "sky/image.h"
#include "sky/lighting.h"
#include "sky/model/atmosphere.h"
#include "sky/scene.h"
#include "sky/view.h"

namespace sky {

struct PassTime {
  std::string_view name;  // the pass's name (frame_plan.h), valid for the renderer's lifetime
  // GL_TIME_ELAPSED (0 unless timing is on). Synchronous timing: -1 where the driver's result is
  // impossible, longer than the pass's wall time (llvmpipe after compute-only passes).
  double gpu_ms = 0;
  double cpu_ms = 0;      // wall time of the pass after glFinish (synchronous timing only)
  // Shader invocations the driver counted (synchronous timing with pipeline statistics, else -1).
  long long fragment_invocations = -1, compute_invocations = -1;
};

enum class PassTiming {
  Off,          // no queries, no glFinish
  Queries,      // GL_TIME_ELAPSED never waited for: gpu_ms of the newest finished frame (interactive)
  Synchronous,  // glFinish around every pass: cpu_ms and gpu_ms of this frame (captures, benchmarks)
};

struct RendererOptions {
  std::string shader_dir;   // empty: the compiled-in shaders ($SKY_SHADER_DIR, if set, overrides them)
  PassTiming timing = PassTiming::Synchronous;
  bool cloud_jitter = true;  // false: the cloud march samples its steps' midpoints (tests)
};

class Renderer {
 public:
  explicit Renderer(Context& context, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Content. Each throws std::invalid_argument naming the field and its range and then leaves
  // the renderer as it was.
  void setAtmosphere(const AtmosphereDesc& atmosphere);  // a preset or a JSON file
  // An atmosphere built in code, at the channel wavelengths (sky/model/units.h).
  void setAtmosphere(const model::Atmosphere& atmosphere);
  void setSky(const SkyDesc& sky);  // method, multiple-scattering model, sun disc, LUT quality
  void setSkyMarch(const SkyMarchQuality& quality);
  void setSun(const SunDesc& sun);  // its direction in the world frame
  void setClouds(const CloudsDesc& clouds);
  void setTerrain(const TerrainDesc& terrain);  // the demo's own opaque geometry
  void setExposure(const ExposureDesc& exposure);
  void setOutput(const OutputRequest& output);

  // One frame of `view`: runs the passes whose inputs changed and those every frame needs; with
  // view.host set, composites into the host's colour. Returns the passes run, in order (the
  // vector is reused by the next frame).
  const std::vector<PassTime>& render(const View& view);

  // Lighting for the host's own materials (sky/lighting.h), valid after the frame that built
  // them (the atmosphere LUTs): computed on the GPU and read back (a sync point).
  SunLight sunLight(const glm::dvec3& world_position_m);
  SkyAmbient skyAmbient(const glm::dvec3& world_position_m);
  // What host shaders sample to apply aerial perspective themselves (sky/lighting.h).
  HostLightingResources lightingResources() const;

  // Scene files: every content field of `scene` and a capture view of scene.camera at
  // scene.width x scene.height, rendered by renderFrame into the renderer's float target.
  void setScene(const Scene& scene, const OutputRequest& output = {});
  const std::vector<PassTime>& renderFrame();
  View sceneView() const;  // the capture view of the last setScene
  const Scene& scene() const;  // the content as a scene (camera and size: the last setScene's)

  // The passes the content needs (built when it changes), and the ones the next frame runs.
  const FramePlan& plan() const;

  Image readRadiance() const;    // RGB float, W m^-2 sr^-1 nm^-1 at (680, 550, 440) nm
  Image readTonemapped() const;  // RGB in [0,1], sRGB-encoded; requires a planned tonemap pass
  // The colour conversion of the last frame (its sun zenith at the camera and the camera's
  // altitude; sky/lighting.h).
  glm::dmat3 radianceToLinearSrgb() const;
  // Copies the tone-mapped image into `framebuffer` (0 = the host's default) of the given size.
  void blitTonemapped(unsigned framebuffer, int width, int height) const;

  // The clouds of the last frame at full precision (clouds.enabled): the cloud target, rows top
  // to bottom like readRadiance, at the cloud resolution (resolution_scale): channels (L_c rgb in
  // W m^-2 sr^-1 nm^-1, T_c); and the transmittance-weighted cloud distance in m (1 channel, 0
  // where T_c = 1). Under clouds.quality.reprojection: the resolved full-resolution layer.
  Image readCloudLayer() const;
  Image readCloudDistance() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  friend struct RendererTesting;
};

}  // namespace sky
