// The atmosphere as the GPU sees it: up to 4 components at the three channel wavelengths
// (680, 550, 440 nm), filled from the same preset/JSON definition the CPU reference reads.
// Must match engine/src/atmosphere/atmosphere_params.h (std140).
const int PROFILE_CONSTANT = 0;
const int PROFILE_EXPONENTIAL = 1;
const int PROFILE_LAYERS = 2;
const int PHASE_UNIFORM = 0;
const int PHASE_RAYLEIGH = 1;
const int PHASE_HG = 2;
const int PHASE_CORNETTE_SHANKS = 3;
const int PHASE_TWO_LOBE_HG = 4;

struct MediumComponent {
  vec4 sigma_s;          // rgb: scattering coefficient at density 1, m^-1
  vec4 sigma_a;          // rgb: absorption coefficient at density 1, m^-1
  vec4 layer_altitude;   // PROFILE_LAYERS: breakpoints (m), unused ones repeat the last
  vec4 layer_density;    // PROFILE_LAYERS: density at the breakpoints
  vec4 phase;            // x: g, y: g_back, z: forward weight
  ivec4 kind;            // x: profile kind, y: phase kind, z: layer count
  vec4 profile;          // x: scale height (m) for PROFILE_EXPONENTIAL
  vec4 phase_moments;    // lambda_l = 2 pi int p(t) P_l(t) dt, l = 0..3 (Funk-Hecke factors)
};

layout(std140, binding = 0) uniform AtmosphereBlock {
  vec4 solar_irradiance;  // rgb, W m^-2 nm^-1 at the top, normal incidence
  vec4 ground_albedo;     // rgb, Lambertian
  float bottom_radius;    // m
  float top_radius;       // m
  float sun_angular_radius;
  int component_count;
  vec4 kink_altitude[2];  // sorted distinct breakpoints of all layer profiles (m), kink_count used
  int kink_count;
  MediumComponent components[4];
} atmosphere;
