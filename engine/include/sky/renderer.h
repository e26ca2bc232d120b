#pragma once
// The renderer: turns a Scene into a frame plan and runs it. Output targets are its own
// (RGBA32F physical radiance; RGBA8 tone-mapped when planned); a host blits or samples them.
#include <memory>

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "sky/context.h"
#include "sky/frame_plan.h"
#include "sky/image.h"
#include "sky/scene.h"

namespace sky {

struct PassTime {
  std::string name;
  double gpu_ms = 0;  // GL_TIME_ELAPSED
  double cpu_ms = 0;  // wall time of the pass after glFinish (synchronous timing only)
};

// An integrator's opaque geometry: its colour (physical radiance, the same units as the sky) and
// depth, rendered with Renderer::camera()'s matrices at the scene's size. The sky pass shows the
// sky where depth is 1 and the surface through aerial perspective elsewhere.
struct HostTargets {
  unsigned color_texture = 0;  // GL texture, RGBA16F or RGBA32F
  unsigned depth_texture = 0;  // GL depth texture, window depth in [0, 1]
};

// World frame for opaque geometry: origin on the ground below the camera, +Z up, metres; the
// camera sits at (0, 0, altitude). OpenGL clip conventions.
struct CameraMatrices {
  glm::dmat4 view, projection;
  double near_m = 0, far_m = 0;
};

// A 3D (or 2D, depth 1) texture's texels as floats: x fastest, then y, then z, `channels` per
// texel; texel (i, j, k) has its centre at ((i, j, k) + 0.5) / size in the unit tile.
struct VolumeImage {
  int width = 0, height = 0, depth = 0, channels = 0;
  std::vector<float> texels;
  float at(int x, int y, int z, int c) const {
    return texels[((static_cast<size_t>(z) * static_cast<size_t>(height) + static_cast<size_t>(y)) *
                       static_cast<size_t>(width) + static_cast<size_t>(x)) * static_cast<size_t>(channels) +
                  static_cast<size_t>(c)];
  }
};

struct RendererOptions {
  std::string shader_dir;    // empty: the default shader root
  bool synchronous_timing = true;  // glFinish around passes so cpu_ms is meaningful
  bool cloud_jitter = true;  // false: the cloud march samples its steps' midpoints (tests)
};

class Renderer {
 public:
  explicit Renderer(Context& context, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Opaque geometry of the host (both 0: none). Aerial perspective is planned only with it (or
  // with the scene's terrain).
  void setHostTargets(const HostTargets& targets);
  CameraMatrices camera() const;

  // Validates the scene (throws std::invalid_argument naming the field) and plans the frame.
  void setScene(const Scene& scene, const OutputRequest& output = {});
  const FramePlan& plan() const;
  const Scene& scene() const;

  // Forgets the cached LUTs so the next frame rebuilds them (benchmarks time LUT builds this way).
  void invalidateLuts();

  // Runs the planned passes; returns their timings in plan order.
  std::vector<PassTime> renderFrame();

  Image readRadiance() const;    // RGB float, W m^-2 sr^-1 nm^-1 at (680, 550, 440) nm
  Image readTonemapped() const;  // RGB in [0,1], sRGB-encoded; requires a planned tonemap pass
  // Copies the tone-mapped image into `framebuffer` (0 = the host's default) of the given size.
  void blitTonemapped(unsigned framebuffer, int width, int height) const;

  // The clouds of the last frame at full precision (a scene with clouds.enabled): the cloud
  // target, rows top to bottom like readRadiance, at the cloud resolution (resolution_scale):
  // channels (L_c rgb in W m^-2 sr^-1 nm^-1, T_c); and the transmittance-weighted cloud
  // distance in m (1 channel, 0 where T_c = 1). Under clouds.quality.reprojection: the
  // resolved full-resolution layer of cloud_reprojection.
  Image readCloudLayer() const;
  Image readCloudDistance() const;
  // A cloud noise volume as generated (cloud_base_noise, cloud_detail_noise, cloud_curl_noise,
  // cloud_weather; docs/clouds.md section 4), for texel tests against the CPU reference.
  VolumeImage readCloudVolume(const std::string& name) const;

  // Names of GPU textures currently allocated (for tests of "leave out what is not needed").
  std::vector<std::string> allocatedTextures() const;
  // GL name of a LUT texture ("transmittance_lut", "multiple_scattering_lut", "irradiance_lut",
  // "sky_view_lut"); 0 until built. For tests, benchmarks and engines that sample them.
  unsigned lutTexture(const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sky
