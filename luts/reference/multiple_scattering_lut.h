#pragma once
// multiple_scattering_lut (directional model), CPU bake: per texel (h, mu_s) of the GPU LUT
// (multipleScatteringHMuSFromUv, lut_mapping.h), the 10 azimuth-even real SH coefficients of
// degree <= 3 (shBasis of sh_basis.glsl, through lut_mapping.h) of the radiance of all orders
// arriving at the point, per unit solar irradiance, as shaders/atmosphere/directional_ms_lut.comp
// (+ directional_ms_tail.comp) stores it in `total`:
//   c_k(h, mu_s) = integral over the sphere of L(h, mu_s, w) Y_k(w) dw / E_sun,
// w the look direction (the radiance seen looking along w, i.e. arriving from w), in the local
// frame z = up, x = towards the sun's azimuth; L = the converged orders solver's radiance()
// (orders >= 1, ground included, no direct sun), exactly the GPU's field.
// Quadrature, as the GPU's but finer: cos(theta) by Gauss-Legendre on each side of the horizon's
// cosine mu_h = -sqrt(r^2 - Rg^2)/r (the field jumps there, sky to ground), phi by
// Gauss-Legendre on [0, pi] (the field is even in phi: the half circle counts twice).
#include <string>
#include <vector>

#include "scattering_orders.h"
#include "transmittance_lut.h"

namespace sky::ref {

constexpr int kShCoefficients = 10;

struct ShQuadrature {
  int cosines_per_side = 12;  // Gauss-Legendre nodes in cos(theta) below and above mu_h
  int azimuths = 16;          // Gauss-Legendre nodes in phi on [0, pi]
};

// A size x size LUT with kShCoefficients * wavelengths channels; channel k * nw + w holds c_k at
// wavelength w (nw = the atmosphere's wavelength count).
// The EXR channel names of that layout: "Y00.680nm", "Y10.680nm", ..., "Y33.440nm" (Ylm: band l,
// order m of the basis; k runs (0,0) (1,0) (1,1) (2,0) ... (3,3)).
std::vector<std::string> multipleScatteringChannelNames(const std::vector<double>& wavelengths_nm);

LutImage bakeMultipleScatteringLut(const ScatteringOrdersSolver& solver, int size, const ShQuadrature& quadrature = {});

}  // namespace sky::ref
