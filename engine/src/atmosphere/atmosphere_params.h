#pragma once
// The GPU atmosphere block (std140; mirrors shaders/atmosphere/atmosphere_params.glsl), filled
// from the model's atmosphere description sampled at the channel wavelengths
// (sky/model/units.h: 680, 550, 440 nm).
#include <array>
#include <string>

#include "sky/model/atmosphere.h"
#include "sky/model/units.h"

namespace sky {

using model::kChannelWavelengthsNm;

struct alignas(16) GpuMediumComponent {
  float sigma_s[4];
  float sigma_a[4];
  float layer_altitude[4];
  float layer_density[4];
  float phase[4];  // g, g_back, forward weight
  int kind[4];     // profile kind, phase kind, layer count
  float profile[4];  // scale height
  float phase_moments[4];  // Legendre moments lambda_l of the phase function, l = 0..3
};

struct alignas(16) GpuAtmosphere {
  float solar_irradiance[4];
  float ground_albedo[4];
  float bottom_radius, top_radius, sun_angular_radius;
  int component_count;
  float kink_altitude[8];  // sorted distinct layer breakpoints: where the density has kinks
  int kink_count;
  int pad[3];
  GpuMediumComponent components[4];
};
static_assert(sizeof(GpuMediumComponent) == 128);
static_assert(sizeof(GpuAtmosphere) == 96 + 4 * 128);

// Throws std::invalid_argument when the atmosphere cannot be represented on the GPU (more than
// 4 components, a 3D grid profile, more than 4 layer breakpoints, a phase kind the shader lacks),
// naming the component and field.
GpuAtmosphere toGpuAtmosphere(const model::Atmosphere& atmosphere);

// The atmosphere of a scene: a preset name or a JSON file, at the channel wavelengths.
model::Atmosphere loadChannelAtmosphere(const std::string& preset, const std::string& file);

}  // namespace sky
