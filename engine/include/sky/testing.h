#pragma once
// Test hooks: what tests and benchmarks look into, and nothing a host needs (not part of the
// stable API). Each takes the renderer it inspects.
#include <string>
#include <vector>

#include "sky/renderer.h"

namespace sky::testing {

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

// A cloud noise volume as generated (cloud_base_noise, cloud_detail_noise, cloud_curl_noise,
// cloud_weather; docs/clouds.md section 4), for texel tests against the CPU reference.
VolumeImage readCloudVolume(const Renderer& renderer, const std::string& name);
// Names of the GPU textures the renderer holds ("leave out what is not needed").
std::vector<std::string> allocatedTextures(const Renderer& renderer);
// GL name of a LUT texture ("transmittance_lut", "multiple_scattering_lut", "irradiance_lut",
// "sky_view_lut"); 0 until built.
unsigned lutTexture(const Renderer& renderer, const std::string& name);
// Forgets the built LUTs and noise so the next frame rebuilds them (benchmarks time builds so).
void invalidateLuts(Renderer& renderer);
// The names of the passes the next frame of `view` would run (the plan less what is up to date).
std::vector<std::string> passesDue(Renderer& renderer, const View& view);
// How many times the renderer has built a frame plan.
long long planBuilds(const Renderer& renderer);

}  // namespace sky::testing
