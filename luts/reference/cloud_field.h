#pragma once
// The cloud layer's extinction field (docs/clouds.md sections 1 and 5) in the world frame of the
// sky passes: origin on the ground below the camera, +Z up, planet centre at (0, 0, -R_g).
//
//   q(p)  = p.xy + offset_m + wind_mps time_s            (cloud-field coordinates, metres)
//   h(p)  = |p - c| - R_g,  hn = (h - bottom) / (top - bottom)
//   rho   = s' wd,  sigma_t = extinction_per_m rho,  sigma_s = albedo sigma_t
//
// with s' the eroded base shape of section 5 (weather, height profile, base and detail noise,
// curl distortion), the volumes baked once per seed (cloud_noise.h) and shared between fields.
//
// Majorant (section 5's bound, which holds because rho is non-decreasing in B, c, H and wd and
// erosion only lowers it): on a straight segment,
//   rho <= saturate(remap(B_max, 1 - c_max, 1, 0, 1)) H_max wd_max,
// B_max the largest base texel, c_max / wd_max / the type range from the largest and smallest
// weather texels the bilinear lookups under the segment's q footprint can touch (a block-max
// grid of 4 x 4 texels, wrap-aware), and H_max from the exact altitude range of the segment on
// the sphere. It is multiplied by (1 + 1e-12) so the rounding of a bilinear blend of equal
// texels can never exceed it.
#include <cstdint>
#include <memory>

#include "atmosphere.h"
#include "cloud_noise.h"
#include "phase.h"
#include "sky/scene.h"

namespace sky::ref {

using sky::CloudsDesc;

// The cloud layer as the reference evaluates it: the model's description of docs/clouds.md
// section 7 (sky::CloudsDesc, whose fields, ranges and validation the model layer owns; the
// reference ignores `enabled`, `ms_*`, `powder` and `quality`, which are the GPU's
// approximations) on a planet of radius R_g.
struct CloudParams : CloudsDesc {
  double planet_radius_m = 6360e3;  // R_g, the atmosphere's bottom radius
};

// The model's validation of the fields (sky::validateClouds) and the planet radius in [1e3, 1e9] m.
void validateCloudParams(const CloudParams& p);
// The phase function of the droplets: two-lobe HG or Jendersie-d'Eon.
PhaseFunction cloudPhaseFunction(const CloudParams& p);

struct CloudFieldOptions {
  int threads = 0;             // for the bake (0: all cores)
  // Test hooks. homogeneous_density >= 0 replaces rho by that constant inside the shell (no
  // volumes are baked); majorant_scale < 1 deliberately underestimates the majorant, which the
  // trackers must detect.
  double homogeneous_density = -1;
  double majorant_scale = 1;
  clouds::VolumeSizes volume_sizes;  // section 4's sizes; weather a multiple of 4
};

class CloudField {
 public:
  explicit CloudField(const CloudParams& params, const CloudFieldOptions& options = {});

  const CloudParams& params() const { return params_; }
  // h(p), computed as (|p|^2 + 2 R_g z) / (|p - c| + R_g): no cancellation of planet-scale terms.
  double altitude(const Vec3& p) const;
  double density(const Vec3& p) const;  // rho, dimensionless in [0, 1]
  double sigmaT(const Vec3& p) const { return params_.extinction_per_m * density(p); }
  // Upper bound of sigma_t on the straight segment a -> b (world frame), times majorant_scale.
  double majorant(const Vec3& a, const Vec3& b) const;
  // Bound of rho given the altitude range and the q footprint [qx0, qx1] x [qy0, qy1].
  double densityBound(double h_lo, double h_hi, double qx0, double qx1, double qy0, double qy1) const;
  double baseMax() const { return base_max_; }
  bool homogeneous() const { return options_.homogeneous_density >= 0; }
  // Cloud-field coordinates q(p).
  void cloudCoordinates(const Vec3& p, double& qx, double& qy) const;
  const clouds::CloudVolumes* volumes() const { return volumes_.get(); }

 private:
  struct WeatherBlocks {
    int blocks = 0, texels_per_block = 4;
    // Per block: max coverage r, min and max type g, max density b.
    std::vector<double> max_cov, min_type, max_type, max_dens;
  };
  void buildWeatherBlocks();

  CloudParams params_;
  CloudFieldOptions options_;
  std::shared_ptr<const clouds::CloudVolumes> volumes_;
  WeatherBlocks blocks_;
  double base_max_ = 1;
};

// The volumes for a seed, baked on first use and shared (thread-safe cache: a test suite or a
// tool rendering several images bakes each seed once).
std::shared_ptr<const clouds::CloudVolumes> sharedCloudVolumes(std::uint32_t seed, const clouds::VolumeSizes& sizes,
                                                               int threads);

}  // namespace sky::ref
