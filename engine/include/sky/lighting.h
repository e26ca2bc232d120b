#pragma once
// Light for a host's own materials, from the same atmosphere and clouds the engine renders:
// the sun's direction and irradiance at a point (atmosphere transmittance times the clouds'),
// the sky's ambient radiance at a point as spherical harmonics, and the aerial-perspective
// volume with a GLSL library that applies it to forward-shaded surfaces. Radiometric units of
// the engine: spectral, W m^-2 (sr^-1) nm^-1 at the channel wavelengths (680, 550, 440) nm.
#include <array>
#include <string>

#include <glm/glm.hpp>

namespace sky {

struct SunLight {
  glm::dvec3 direction{0, 0, 1};  // unit, towards the sun's centre, world frame
  // E_sun T_atm T_cloud on a surface facing the sun (W m^-2 nm^-1): a directional light's
  // intensity. A Lambertian surface of albedo rho and normal n reflects rho/pi E max(n.s, 0).
  glm::dvec3 irradiance{0.0};
  glm::dvec3 atmosphere_transmittance{0.0};  // T_atm from the point to the sun (0 behind the planet)
  double cloud_transmittance = 1;            // T_cloud = exp(-tau) through the cloud layer (1: none)
};

// Radiance of the sky and the lit ground seen from a point, without the sun's disc, projected
// on the real spherical harmonics of degree <= 2 in the world frame:
//   L(w) ~ sum_k sh[k] Y_k(w),  Y_0 = 0.282095, Y_1..3 = 0.488603 (y, z, x),
//   Y_4..8 = 1.092548 xy, 1.092548 yz, 0.315392 (3z^2 - 1), 1.092548 xz, 0.546274 (x^2 - y^2).
struct SkyAmbient {
  std::array<glm::dvec3, 9> sh{};
  // The irradiance on the upper and the lower face of a horizontal surface at the point (its own
  // zenith), integrated from the same directions without the SH's truncation: the SH's
  // irradiance(up) differs from irradiance_up by up to ~35% at altitude, where a bright lit ground
  // and the horizon band leak through degree 2 (tests/gl/lighting_test.cpp).
  glm::dvec3 irradiance_up{0.0}, irradiance_down{0.0};
  // Irradiance on a surface of unit normal n (world frame), E(n) = int L(w) max(n.w, 0) dw, from
  // the SH by the clamped-cosine convolution (Ramamoorthi and Hanrahan 2001: factors pi, 2pi/3,
  // pi/4 for degrees 0, 1, 2).
  glm::dvec3 irradiance(const glm::dvec3& n) const;
};

// GL names of what host shaders sample, and the numbers hostShaderLibrary's functions need.
// Valid until the next frame changes them (a LUT quality change reallocates).
struct HostLightingResources {
  unsigned transmittance_lut = 0;            // sampler2D: rgb optical depth tau to the top (T = exp(-tau))
  unsigned aerial_perspective_inscatter = 0;  // sampler3D: rgb in-scattered radiance to the slice
  unsigned aerial_perspective_transmittance = 0;  // sampler3D: rgb transmittance to the slice
  double aerial_perspective_distance_m = 0;  // the last slice's distance from the camera
};

// The matrix that takes the engine's channel radiance (680, 550, 440 nm samples) to linear sRGB
// scaled so that Y is luminance in cd m^-2, for the sun at `sun_zenith_rad` from the camera's
// zenith and the camera at `camera_altitude_m` above the ground: 3x3 matrices fitted to CIEDE2000,
// one per sun angle and camera altitude, on the CPU reference's sky spectra at 48 wavelengths
// through the CIE 1931 2-degree functions, bilinear between sun 15 and 98 deg and camera 0 and
// 50 km and held beyond (its error against the full spectrum: docs/atmosphere.md, "Colour").
// What the engine's tone mapping applies first (Renderer::radianceToLinearSrgb() gives the last
// frame's), and what a host's own tone mapping needs (column-major, glm).
glm::dmat3 radianceToLinearSrgb(double sun_zenith_rad, double camera_altitude_m);

// GLSL 4.50 the host pastes after its #version line: uniforms sky_aerial_inscatter,
// sky_aerial_transmittance (sampler3D) and sky_aerial_max_distance (float) that the host binds
// from HostLightingResources, and
//   vec3 skyApplyAerialPerspective(vec3 surface_radiance, vec2 screen_uv, float distance_m)
// which returns surface_radiance T + L_in for a surface at distance_m along the pixel's ray,
// screen_uv in [0, 1] over the view's viewport: the same lookup as the engine's composite.
std::string hostShaderLibrary();

}  // namespace sky
