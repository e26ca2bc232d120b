#include "multiple_scattering_lut.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gauss_legendre.h"
#include "lut_file.h"
#include "sky/model/lut_mapping.h"
#include "parallel.h"

namespace sky::ref {

std::vector<std::string> multipleScatteringChannelNames(const std::vector<double>& wavelengths_nm) {
  static const char* lm[kShCoefficients] = {"Y00", "Y10", "Y11", "Y20", "Y21", "Y22", "Y30", "Y31", "Y32", "Y33"};
  std::vector<std::string> names;
  for (const char* k : lm)
    for (const std::string& c : wavelengthChannelNames(wavelengths_nm, std::string(k) + ".")) names.push_back(c);
  return names;
}

LutImage bakeMultipleScatteringLut(const ScatteringOrdersSolver& solver, int size, const ShQuadrature& quad) {
  if (quad.cosines_per_side < 1 || quad.azimuths < 1)
    throw std::invalid_argument("multiple_scattering quadrature: at least one node per axis");
  const Atmosphere& atm = solver.atmosphere();
  const double pi = std::numbers::pi;
  const size_t nw = atm.wavelengths_nm.size(), nk = kShCoefficients;
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m;
  const model::lut::vec2 lut_size(size, size);
  const GaussLegendreRule gc = gaussLegendre(quad.cosines_per_side), gp = gaussLegendre(quad.azimuths);
  const size_t nc = gc.x.size(), np = gp.x.size(), per_texel = 2 * nc * np;
  const size_t texels = static_cast<size_t>(size) * size;

  struct Direction {
    double cos_t, phi, weight;
  };
  auto direction = [&](double r0, size_t d) {
    const size_t side = d / (nc * np), c = (d / np) % nc, p = d % np;
    const double mu_h = -std::sqrt(std::max((r0 - Rg) * (r0 + Rg), 0.0)) / r0;
    const double lo = side == 0 ? -1.0 : mu_h, hi = side == 0 ? mu_h : 1.0;
    const double cos_t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gc.x[c];
    const double phi = 0.5 * pi * (1 + gp.x[p]);
    // 2x: phi in [0, pi] stands for the whole circle.
    return Direction{cos_t, phi, 0.5 * (hi - lo) * gc.w[c] * 0.5 * pi * gp.w[p] * 2.0};
  };
  auto texelHMuS = [&](size_t t) {
    const model::lut::vec2 uv((static_cast<double>(t % size) + 0.5) / size, (static_cast<double>(t / size) + 0.5) / size);
    return model::lut::multipleScatteringHMuSFromUv(Rg, Rt, uv, lut_size);
  };

  // Every (texel, direction) radiance in one parallel loop, then the projection in a fixed order.
  std::vector<double> L(texels * per_texel * nw);
  parallelFor(texels * per_texel, 0, [&](size_t i) {
    const model::lut::vec2 h_mu_s = texelHMuS(i / per_texel);
    const double h = std::max(h_mu_s.x, 0.0);
    const Direction d = direction(Rg + h, i % per_texel);
    const ViewQuery q{h, std::acos(std::clamp(h_mu_s.y, -1.0, 1.0)), std::acos(std::clamp(d.cos_t, -1.0, 1.0)), d.phi};
    const Spectrum v = solver.radiance(q).radiance;
    for (size_t w = 0; w < nw; ++w) L[i * nw + w] = v[w] / atm.solar_irradiance[w];
  });
  LutImage img{size, size, static_cast<int>(nk * nw), std::vector<double>(texels * nk * nw, 0.0)};
  for (size_t t = 0; t < texels; ++t) {
    const double r0 = Rg + std::max(texelHMuS(t).x, 0.0);
    for (size_t j = 0; j < per_texel; ++j) {
      const Direction d = direction(r0, j);
      const double s2 = std::max(1.0 - d.cos_t * d.cos_t, 0.0);
      const double a = std::sqrt(s2) * std::cos(d.phi);
      for (size_t k = 0; k < nk; ++k) {
        const double y = d.weight * model::lut::shBasis(static_cast<int>(k), d.cos_t, a, s2);
        for (size_t w = 0; w < nw; ++w) img.values[(t * nk + k) * nw + w] += y * L[(t * per_texel + j) * nw + w];
      }
    }
  }
  return img;
}

}  // namespace sky::ref
