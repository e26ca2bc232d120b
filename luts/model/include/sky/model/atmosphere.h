#pragma once
// The atmosphere description, shared by the engine and the CPU reference: a spherical-shell
// atmosphere made of any number of components. Each component has absorption, scattering and
// emission coefficient spectra at unit density, a density profile and a phase function;
// coefficients of components add linearly (sigma_t = sum_i rho_i(x) (sigma_a,i + sigma_s,i)).
// Double precision, SI units: metres, m^-1, W m^-2 nm^-1; wavelengths in nm. Descriptions only:
// evaluating them (transmittance, phase values, scattering) is the engine's or the reference's.
#include <memory>
#include <string>
#include <vector>

namespace sky::model {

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

// A phase function p(cos theta), normalised over the sphere (sr^-1); theta is the angle between
// the incident and scattered propagation directions (forward scattering: cos theta = 1).
struct PhaseFunction {
  enum class Kind { Uniform, Rayleigh, HenyeyGreenstein, CornetteShanks, TwoLobeHG, JendersieDeon };
  Kind kind = Kind::Uniform;
  double g = 0;            // HG, Cornette-Shanks: asymmetry; TwoLobeHG: forward lobe g
  double g_back = 0;       // TwoLobeHG: second (usually backward) lobe
  double weight = 1;       // TwoLobeHG: weight of the forward lobe, (1 - weight) of the second
  double diameter_um = 0;  // JendersieDeon: water droplet diameter (valid 0.1..50 um)
};

// Throws std::invalid_argument naming the field and its range (e.g. "g must be in (-1, 1)").
void validatePhase(const PhaseFunction& p);
std::string phaseName(PhaseFunction::Kind k);

// Jendersie & d'Eon 2023, "An Approximate Mie Scattering Function for Fog and Cloud Rendering":
// p = (1 - w_d) HG(g_hg) + w_d Draine(g_d, alpha). The four parameters are the paper's published
// fits in the droplet diameter d (um), data both evaluators take.
struct JendersieDeonFit {
  double g_hg = 0, g_d = 0, alpha = 0, w_d = 0;
};
JendersieDeonFit jendersieDeonFit(double diameter_um);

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

}  // namespace sky::model
