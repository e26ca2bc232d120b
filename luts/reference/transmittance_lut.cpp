#include "transmittance_lut.h"

#include "sky/model/lut_mapping.h"
#include "parallel.h"
#include "transmittance.h"

namespace sky::ref {

LutImage bakeTransmittanceLut(const Atmosphere& atm, int width, int height) {
  const size_t nw = atm.wavelengths_nm.size();
  LutImage img{width, height, static_cast<int>(nw), std::vector<double>(static_cast<size_t>(width) * height * nw)};
  const model::lut::vec2 size(width, height);
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m;
  parallelFor(static_cast<size_t>(height), 0, [&](size_t y) {
    for (int x = 0; x < width; ++x) {
      const model::lut::vec2 uv((x + 0.5) / width, (static_cast<double>(y) + 0.5) / height);
      const model::lut::vec2 r_mu = model::lut::transmittanceRMuFromUv(Rg, Rt, uv, size);
      // Rays of this LUT never hit the ground; at the horizon row's last texel the ray grazes
      // it, so nudge r onto the shell rather than ask for a ground hit.
      const Spectrum T = transmittanceToTop(atm, std::max(r_mu.x, Rg), r_mu.y);
      for (size_t c = 0; c < nw; ++c) img.values[(y * width + x) * nw + c] = T[c];
    }
  });
  return img;
}

}  // namespace sky::ref
