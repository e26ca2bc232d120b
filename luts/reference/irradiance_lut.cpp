#include "irradiance_lut.h"

#include <algorithm>
#include <cmath>

#include "sky/model/lut_mapping.h"

namespace sky::ref {

LutImage bakeIrradianceLut(const ScatteringOrdersSolver& solver, int width, int height) {
  const Atmosphere& atm = solver.atmosphere();
  const size_t nw = atm.wavelengths_nm.size();
  LutImage img{width, height, static_cast<int>(nw), std::vector<double>(static_cast<size_t>(width) * height * nw)};
  const model::lut::vec2 size(width, height);
  // Texel by texel; irradiance() itself runs its 384 directions in parallel.
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const model::lut::vec2 uv((x + 0.5) / width, (y + 0.5) / height);
      const model::lut::vec2 h_mu_s = model::lut::irradianceHMuSFromUv(atm.bottom_radius_m, atm.top_radius_m, uv, size);
      const double h = std::max(h_mu_s.x, 0.0);
      const SkyIrradiance e = solver.irradiance(h, std::acos(std::clamp(h_mu_s.y, -1.0, 1.0)));
      for (size_t w = 0; w < nw; ++w) img.values[(static_cast<size_t>(y) * width + x) * nw + w] = e.diffuse[w];
    }
  }
  return img;
}

}  // namespace sky::ref
