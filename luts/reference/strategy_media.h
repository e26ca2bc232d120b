#pragma once
// The media of the strategy comparison (strategy_medium.h), one wavelength each:
//   slab        homogeneous plane-parallel slab, -tau <= z <= 0, sigma_t = 1 (lengths in optical
//               depth), laterally infinite; closed-form optical depth and inverse.
//   atmosphere  a spherically symmetric Atmosphere (atmosphere.h) at one of its wavelengths:
//               components with exponential / layer / constant profiles, Lambertian ground.
//   cloud       the cloud layer of cloud_field.h (sigma_t = extinction rho, albedo, the droplet
//               phase function) over its planet, black ground (it only blocks the sun).
//   grid        a DensityGrid (trilinear) in a box, sigma_t = sigma_scale rho.
// The point-set medium is in point_set_medium.h.
#include <memory>

#include "cloud_field.h"
#include "phase.h"
#include "strategy_medium.h"

namespace sky::ref::strategy {

struct SlabSpec {
  double tau = 1;
  double albedo = 1;
  PhaseFunction phase;
  double window = 8;  // half width of the structure box (laterally the slab is infinite)
};
std::shared_ptr<const Medium> makeSlabMedium(const SlabSpec& spec);

// Throws std::invalid_argument for Grid components (the orders truth needs spherical symmetry).
std::shared_ptr<const Medium> makeAtmosphereMedium(const Atmosphere& atm, size_t wavelength_index);

// The structure box: [cx +- half_width] x [cy +- half_width] over the layer's altitudes.
std::shared_ptr<const Medium> makeCloudMedium(std::shared_ptr<const CloudField> field, double cx, double cy,
                                              double half_width_m);

struct GridSpec {
  std::shared_ptr<const DensityGrid> grid;
  double sigma_scale = 1;  // sigma_t = sigma_scale * rho, m^-1
  double albedo = 1;
  PhaseFunction phase;
};
std::shared_ptr<const Medium> makeGridMedium(const GridSpec& spec);

}  // namespace sky::ref::strategy
