#pragma once
// A view ray of a radiance query and the quadrature nodes along it.
//
// Geometry (ViewQuery's frame): camera at r0 = bottom + altitude, view direction cosine
// mu = cos(view_zenith), sun cosine mu_s = cos(sun_zenith), and the cosine of the angle between
// view and sun directions nu = mu mu_s + sin(vz) sin(sz) cos(view_azimuth) (constant along the
// ray). At distance t: r(t), mu(t) = (r mu + t)/r(t), mu_s(t) = (r mu_s + t nu)/r(t).
// A camera above the top starts at its entry point into the atmosphere.
//
// Nodes: the ray is cut where it crosses altitude levels (a fraction of each exponential
// profile's scale height apart, plus layer vertices), at its lowest point, at the edges of the
// planet's shadow (penumbra: where the sun disc crosses the horizon seen from r(t)), and into
// pieces no longer than max_segment_m; each piece gets an n-point Gauss-Legendre rule. The
// column densities from the ray origin to every node are exact (adaptive quadrature).
#include <vector>

#include "atmosphere.h"

namespace sky::ref {

struct ViewRay {
  bool in_atmosphere = false;  // false: the ray misses the atmosphere (radiance 0, T = 1)
  double r = 0, mu = 1;        // start point (camera, or entry point from space)
  double mu_s = 1, nu = 1;
  double length = 0;           // to the ground or to the top
  bool hits_ground = false;
};

// Throws std::invalid_argument naming the field for an altitude < 0 or angles out of range.
ViewRay makeViewRay(const Atmosphere& atm, const ViewQuery& q);

struct RayNode {
  double t = 0, weight = 0;
  double r = 0, mu = 0, mu_s = 0;
  std::vector<double> column;  // per component, from the ray origin to the node
};

struct RayNodeOptions {
  double level_fraction = 0.25;  // altitude levels every fraction * H of each exponential
  double max_level_step_m = 2000;
  double max_segment_m = 10000;
  int gauss_points = 8;
  bool shadow_breaks = true;
};

// Nodes on [0, ray.length], and the columns over the whole ray (last element of `total`).
std::vector<RayNode> viewRayNodes(const Atmosphere& atm, const ViewRay& ray,
                                  const RayNodeOptions& opt, std::vector<double>& total_column);

// Altitude levels (metres above the ground, ascending, 0 and top included) used to cut rays.
std::vector<double> altitudeLevels(const Atmosphere& atm, double fraction, double max_step_m);
// Distances in (0, d) where the ray from (r, mu) crosses any of the level radii, plus the lowest
// point; sorted, with 0 and d at the ends.
std::vector<double> rayBreakpoints(double r, double mu, double d, double bottom_radius,
                                   const std::vector<double>& levels, double max_segment_m);

}  // namespace sky::ref
