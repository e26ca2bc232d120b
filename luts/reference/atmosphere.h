#pragma once
// The participating medium of the CPU reference: a spherical-shell atmosphere made of any number
// of components. Each component has absorption, scattering and emission coefficient spectra at
// unit density and a density profile; coefficients of components add linearly
// (sigma_t = sum_i rho_i(x) (sigma_a,i + sigma_s,i)). Double precision, SI units: metres, m^-1,
// W m^-2 nm^-1; wavelengths in nm.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "phase.h"

namespace sky::ref {

// One value per wavelength of the owning Atmosphere's `wavelengths_nm`.
using Spectrum = std::vector<double>;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// 3D density grid, trilinear lookup, axis-aligned box in the planet-centred frame (metres).
// Outside the box the density is 0. values[(k * ny + j) * nx + i], sample (i,j,k) sits at the
// texel centre lo + (i + 0.5) * (hi - lo) / n.
struct DensityGrid {
  int nx = 0, ny = 0, nz = 0;
  Vec3 lo, hi;
  std::vector<double> values;
};

// Density profile rho(altitude) (dimensionless, multiplies the component's coefficients).
struct DensityProfile {
  enum class Kind { Constant, Exponential, Layers, Grid };
  Kind kind = Kind::Constant;
  double scale_height_m = 0;  // Exponential: rho = exp(-h / H)
  // Layers: piecewise linear in altitude through (altitude_m[i], density[i]), 0 outside
  // [altitude_m.front(), altitude_m.back()]; the ozone tent is {10e3, 25e3, 40e3} -> {0, 1, 0}.
  std::vector<double> layer_altitude_m, layer_density;
  std::shared_ptr<const DensityGrid> grid;  // Grid: rho(x) by trilinear lookup
};

struct Component {
  std::string name;
  Spectrum sigma_a, sigma_s, sigma_e;  // m^-1 at density 1 (sigma_e: emission, W m^-3 sr^-1 nm^-1)
  DensityProfile density;
  PhaseFunction phase;
};

struct Atmosphere {
  std::string name;
  std::vector<double> wavelengths_nm;
  double bottom_radius_m = 6360e3;
  double top_radius_m = 6420e3;
  Spectrum solar_irradiance;  // W m^-2 nm^-1, top of atmosphere, normal incidence
  double sun_angular_radius_rad = 0.004675;
  Spectrum ground_albedo;  // Lambertian
  std::vector<Component> components;
};

// A radiance query in the reference's local frame: camera at `altitude_m` above the ground,
// +Z up, the sun in the x-z plane at azimuth 0; angles in radians.
struct ViewQuery {
  double altitude_m = 0;
  double sun_zenith = 0;
  double view_zenith = 0;
  double view_azimuth = 0;  // from the sun's azimuth, 0 = looking towards the sun
};

}  // namespace sky::ref
