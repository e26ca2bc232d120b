#include <stdexcept>
#include <string>

#include "gl/shader_files.h"
#include "post/spectral_to_srgb.h"
#include "sky/lighting.h"

namespace sky {

// The engine's own lookup (shaders/atmosphere/aerial_perspective_lookup.glsl) and the LUT
// mapping it uses, with the host's samplers: one implementation for both.
std::string hostShaderLibrary() {
  const gl::ShaderFiles files;
  std::string text = "// sky engine: aerial perspective for host shaders (sky/lighting.h)\n#define SKY_HOST_LIBRARY 1\n";
  for (const char* f : {"model/lut_mapping.glsl", "atmosphere/aerial_perspective_lookup.glsl"}) {
    const auto source = files.read(f);
    if (!source) throw std::logic_error(std::string("hostShaderLibrary: ") + f + " is not compiled in");
    text += *source;
  }
  text +=
      "uniform float sky_aerial_max_distance;\n"
      "vec3 skyApplyAerialPerspective(vec3 surface_radiance, vec2 screen_uv, float distance_m) {\n"
      "  return applyAerialPerspective(surface_radiance, screen_uv, distance_m, sky_aerial_max_distance);\n"
      "}\n";
  return text;
}

glm::dmat3 radianceToLinearSrgb(double sun_zenith_rad, double camera_altitude_m) {
  const SpectralToSrgb m = channelSpectralToSrgb(sun_zenith_rad, camera_altitude_m);
  glm::dmat3 out;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out[col][row] = m.m[row][col];
  }
  return out;
}

}  // namespace sky
