#pragma once
// The renderer: turns a Scene into a frame plan and runs it. Output targets are its own
// (RGBA32F physical radiance; RGBA8 tone-mapped when planned); a host blits or samples them.
#include <memory>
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

struct RendererOptions {
  std::string shader_dir;    // empty: the default shader root
  bool synchronous_timing = true;  // glFinish around passes so cpu_ms is meaningful
};

class Renderer {
 public:
  explicit Renderer(Context& context, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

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
