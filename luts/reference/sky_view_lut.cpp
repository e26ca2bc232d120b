#include "sky_view_lut.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sky/model/lut_mapping.h"
#include "parallel.h"

namespace sky::ref {

LutImage bakeSkyViewLut(const ScatteringOrdersSolver& solver, int width, int height, double altitude_m,
                        double sun_zenith) {
  const Atmosphere& atm = solver.atmosphere();
  if (!(altitude_m >= 0 && altitude_m < atm.top_radius_m - atm.bottom_radius_m))
    throw std::invalid_argument("--altitude: the sky-view LUT needs a camera inside the atmosphere, [0, top)");
  const size_t nw = atm.wavelengths_nm.size();
  LutImage img{width, height, static_cast<int>(nw), std::vector<double>(static_cast<size_t>(width) * height * nw)};
  const model::lut::vec2 size(width, height);
  const double r0 = atm.bottom_radius_m + altitude_m;
  parallelFor(static_cast<size_t>(width) * height, 0, [&](size_t i) {
    const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
    const model::lut::vec2 uv((x + 0.5) / width, (y + 0.5) / height);
    const model::lut::vec2 theta_phi = model::lut::skyViewZenithAzimuthFromUv(atm.bottom_radius_m, r0, uv, size);
    // The rows next to the horizon hold its sky and ground limits (lut_mapping.glsl): nudged by
    // 1e-9 rad to their side, so the solver classifies the tangent ray as the row means it.
    const int n_sky = height / 2;
    double theta = theta_phi.x;
    if (y == n_sky - 1) theta -= 1e-9;
    if (y == n_sky) theta += 1e-9;
    const ViewQuery q{altitude_m, sun_zenith, std::clamp(theta, 0.0, std::numbers::pi), theta_phi.y};
    const Spectrum L = solver.radiance(q).radiance;
    for (size_t w = 0; w < nw; ++w) img.values[i * nw + w] = L[w];
  });
  return img;
}

}  // namespace sky::ref
