#pragma once
// The participating medium as the strategy comparison sees it (docs/strategies.md): one
// wavelength, any geometry (slab, spherical shell, cloud layer, box), sigma_t(x) = sigma_a +
// sigma_s in m^-1, a phase function that may be a mixture (by sigma_s of the components), and at
// most one Lambertian surface (the ground) that can end a ray.
//
// The shape follows pbrt-v4 (src/pbrt/media.h): a medium answers point queries and hands out
// majorants along a ray (strategy_majorants.h); the estimators (strategy_tracking.h) walk them.
// Ray parameters are t >= 0 from the ray's origin everywhere. Besides, each medium gives what the
// non-tracking strategies need: conservative bounds of
// sigma_t over an axis-aligned box (the min-max grid and the kd-tree are built from them), where
// along a ray sigma_t has kinks or is certainly 0 (the deterministic quadratures cut there), and
// closed forms of the optical depth and its inverse where its profile has them.
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere.h"
#include "rng.h"

namespace sky::ref::strategy {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Ray {
  Vec3 o, d;  // |d| = 1
  Vec3 at(double t) const { return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z}; }
};

struct Box {
  Vec3 lo, hi;
  double volume() const { return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
  double area() const;
  // Intersects [t0, t1] with the ray's parameter range inside the closed box; false if empty.
  bool clip(const Ray& r, double& t0, double& t1) const;
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

// The part of a ray inside the medium's support, and whether the Lambertian ground ends it.
struct RayExtent {
  bool empty = true;
  double t_in = 0, t_out = 0;
  bool hits_surface = false;  // the ray ends on the ground at t_out
};

// Counters of every estimator (majorant events, density evaluations, majorant violations).
struct TrackStats {
  long long tentative = 0;    // tentative collisions of a majorant process
  long long evaluations = 0;  // sigma_t evaluations (tracking, marching, quadrature)
  long long violations = 0;   // sigma_t > sigma_hi (or < sigma_lo) at a checked point
  double worst_ratio = 0;     // largest sigma_t / sigma_hi among the violations
  void merge(const TrackStats& o);
};

class MajorantSource;

class Medium {
 public:
  virtual ~Medium() = default;
  virtual std::string name() const = 0;

  virtual double sigmaT(const Vec3& p) const = 0;
  virtual double sigmaS(const Vec3& p) const = 0;
  // Phase function at p, normalised over the sphere (sr^-1); theta between the propagation
  // directions of the incident and the scattered light.
  virtual double phase(const Vec3& p, double cos_theta) const = 0;
  // cos theta with density phase(p, .) * 2 pi.
  virtual double samplePhaseCos(const Vec3& p, Rng& rng) const = 0;

  virtual RayExtent extent(const Ray& ray) const = 0;
  // The ground: Lambertian albedo (0: black or none), outward normal, and the projection of a
  // point found by a ray onto it (rounding would otherwise leave it just inside the planet).
  virtual double surfaceAlbedo() const { return 0; }
  virtual Vec3 surfaceNormal(const Vec3& p) const;
  virtual Vec3 onSurface(const Vec3& p) const { return p; }

  // Conservative bounds: lo <= sigma_t(x) <= hi for every x in the closed box.
  virtual void sigmaTBounds(const Box& box, double& lo, double& hi) const = 0;
  // The box the grid and kd-tree majorants cover: the whole support where it is bounded, a
  // window around the scene where it is not (outside it they fall back to globalSigmaTMax).
  virtual Box structureBox() const = 0;
  virtual double globalSigmaTMax() const = 0;

  // The parts of [ta, tb] where sigma_t may be > 0 (sorted; outside them it is certainly 0): the
  // empty-space skipping every marcher and quadrature uses.
  virtual void supportIntervals(const Ray& ray, double ta, double tb,
                                std::vector<std::pair<double, double>>& out) const;
  // Cuts of the support intervals for the deterministic quadratures: sorted pieces, each short
  // enough to hold no unresolved feature of sigma_t (default: featureLength()).
  virtual void quadraturePieces(const Ray& ray, double ta, double tb,
                                std::vector<std::pair<double, double>>& out) const;
  // Length over which sigma_t changes appreciably (quadrature pieces, default march steps), m.
  virtual double featureLength() const = 0;

  // Closed forms where the profile has them (false: not available, use quadrature).
  virtual bool closedFormOpticalDepth(const Ray&, double /*ta*/, double /*tb*/, double& /*tau*/) const {
    return false;
  }
  // t in [ta, tb] where the optical depth from ta reaches tau; +inf if it never does.
  virtual bool closedFormInverse(const Ray&, double /*ta*/, double /*tb*/, double /*tau*/, double& /*t*/) const {
    return false;
  }

  // The reference's own majorant for this medium (analytic envelopes, the 8^3 min-max grid,
  // the cloud's block bound, the point set's BVH, the exact value of a homogeneous slab).
  virtual std::shared_ptr<const MajorantSource> nativeMajorant() const = 0;
  virtual std::string nativeMajorantName() const = 0;
  // Bytes of the density representation (grid texels, particles, noise volumes; 0: analytic).
  virtual size_t memoryBytes() const = 0;
};

// A medium with one phase function everywhere (the slab, the cloud, the grid, the point set).
class UniformPhaseMedium : public Medium {
 public:
  explicit UniformPhaseMedium(const PhaseFunction& phase) : phase_(phase) {}
  double phase(const Vec3&, double cos_theta) const final;
  double samplePhaseCos(const Vec3&, Rng& rng) const final;

 private:
  PhaseFunction phase_;
};

// The extent of a ray in a medium whose support is the closed box (t >= 0, no surface).
RayExtent boxExtent(const Box& box, const Ray& ray);

// The collimated sun: unit direction towards it and its irradiance normal to the beam.
struct Sun {
  Vec3 to_sun{0, 0, 1};
  double irradiance = 1;  // W m^-2 nm^-1 (or 1: results per unit irradiance)
};

// One radiance value to estimate: the light arriving at camera.o from direction camera.d
// (excluding the direct sun), orders 1..max_orders (-1: all).
struct RenderProblem {
  std::shared_ptr<const Medium> medium;
  Sun sun;
  Ray camera;
  int max_orders = -1;
};

}  // namespace sky::ref::strategy
