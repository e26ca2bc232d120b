// The atmosphere as the GPU sees it: up to 4 components at the channel wavelengths
// (680, 550, 440 nm), filled by engine/src/atmosphere/atmosphere_params.cpp from the model's
// atmosphere description. Enumerations: contract/enums.glsl.
#include "prelude.glsl"
#include "bindings.glsl"
#include "enums.glsl"

SKY_STRUCT(MediumComponent)
  SKY_MEMBER(vec4, sigma_s)         // rgb: scattering coefficient at density 1, m^-1
  SKY_MEMBER(vec4, sigma_a)         // rgb: absorption coefficient at density 1, m^-1
  SKY_MEMBER(vec4, layer_altitude)  // PROFILE_LAYERS: breakpoints (m), unused ones repeat the last
  SKY_MEMBER(vec4, layer_density)   // PROFILE_LAYERS: density at the breakpoints
  SKY_MEMBER(vec4, phase)           // x: g, y: g_back, z: forward weight
  SKY_MEMBER(ivec4, kind)           // x: profile kind, y: phase kind, z: layer count
  SKY_MEMBER(vec4, profile)         // x: scale height (m) for PROFILE_EXPONENTIAL
  SKY_MEMBER(vec4, phase_moments)   // lambda_l = 2 pi int p(t) P_l(t) dt, l = 0..3 (Funk-Hecke factors)
SKY_END_STRUCT(MediumComponent)

SKY_BLOCK(AtmosphereBlock, BLOCK_ATMOSPHERE)
  SKY_MEMBER(vec4, solar_irradiance)  // rgb, W m^-2 nm^-1 at the top, normal incidence
  SKY_MEMBER(vec4, ground_albedo)     // rgb, Lambertian
  SKY_MEMBER(float, bottom_radius)    // m
  SKY_MEMBER(float, top_radius)       // m
  SKY_MEMBER(float, sun_angular_radius)
  SKY_MEMBER(int, component_count)
  SKY_ARRAY(vec4, kink_altitude, 2)   // sorted distinct breakpoints of all layer profiles (m), kink_count used
  SKY_MEMBER(int, kink_count)
  SKY_MEMBER(int, mie_table_component)  // directional MS: the component whose source is tabulated, -1: none
  SKY_ARRAY(MediumComponent, components, 4)
SKY_END_BLOCK(AtmosphereBlock, atmosphere)
