#pragma once
// Volumetric photon mapping with the beam radiance estimate (Jensen & Christensen 1998; Jarosz,
// Zwicker & Jensen 2008), and its progressive form (Knaus & Zwicker 2011).
//
// Photons leave the sun (PhotonEmitter) with power Phi = E A / N (A: the emitting area, or
// 1 / pdf for a non-uniform emission density), are tracked by a free-flight sampler (delta
// tracking on the kd-tree in the comparison), stored at every collision in the medium (x, their
// direction w, Phi before the collision's albedo) and at every hit of a reflecting ground, then
// scattered (phase sampling; w *= sigma_s / sigma_t; cosine at the ground, Phi *= albedo) with
// Russian roulette below 0.1 Phi0. The density of stored power is the collision density
// sigma_t L, so the in-scattered radiance along the camera ray is gathered by the beam radiance
// estimate
//   L = sum_i K_r(d_i) T(0, t_i) (sigma_s / sigma_t)(x_i) p(x_i, w_i . -d) Phi_i
//       + T(0, t_g) (a / pi) sum_j K_r(|x_j - x_g|) Phi_j          (camera ray ends on the ground)
// with t_i the photon's projection on the ray (photons projecting outside the medium part of the
// ray are skipped), d_i its distance from it, K_r(d) = 2 / (pi r^2) (1 - d^2 / r^2) the 2D
// Epanechnikov kernel (integral over the disc = 1; on the ground the same kernel in the
// ground's tangent plane), T from a 512-node table of the exact optical depth along the camera
// ray (linear in tau between nodes). Bias: the kernel smooths the radiance over r (O(r^2));
// variance ~ 1 / (N r^2).
//
// Passes: `passes` independent photon maps of `photons_per_pass` photons each, radius r_i.
// Fixed radius: r_i = r, the estimate is the mean of the passes and its standard error their
// spread (the passes are i.i.d.). Progressive: r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1) (the
// 2D-kernel form of Knaus & Zwicker), so bias and variance both vanish as passes grow; the
// standard error from the passes' spread is then approximate (their variance grows as r
// shrinks). Lateral periodicity (the slab): photons are wrapped into [0, W)^2, photons within
// r of an edge get ghost copies across it, and the camera ray is cut at the period's lines and
// each piece shifted into the base cell. A map for an image keeps every photon; this one query
// can gather only those within r of the camera ray (or of its ground point), so only they are
// kept, and the memory reported is what the full map would take (photon record + BVH share).
#include <cstdint>

#include "strategy_path_tracer.h"

namespace sky::ref::strategy {

struct PhotonEmitter {
  enum class Kind { Periodic, Disc, Focused };
  Kind kind = Kind::Disc;
  // Periodic: uniform over the square [0, W)^2 of the plane z = z_top (the slab's top).
  double period = 0, z_top = 0;
  // Disc / Focused: a disc of radius `radius` perpendicular to the sun, centred on the line
  // through `centre` along the sun, `distance` before it (outside the medium). Disc: uniform.
  // Focused: density proportional to (1 + s^2 / D^2)^(-3/2) at distance s from the centre
  // (D = focus_m): most photons land near the scene, none of the disc is left out.
  Vec3 centre;
  double radius = 1, distance = 1, focus_m = 1;
};

struct PhotonMapOptions {
  long photons_per_pass = 100000;
  int passes = 8;
  double radius_m = 100;
  bool progressive = false;
  double alpha = 2.0 / 3.0;
  std::uint64_t seed = 1;
  int threads = 0;
  double max_seconds = 0;  // > 0: stop after the pass that passes this CPU time (>= 2 passes)
  double rr_threshold = 0.1;
};

struct PhotonMapEstimate {
  Estimate estimate;           // samples = photons traced in total
  int passes = 0;
  double final_radius_m = 0;
  size_t stored_photons = 0;   // per pass (last pass), ghosts included, of the full map
  size_t memory_bytes = 0;     // the largest pass's full map (records + BVH)
};

PhotonMapEstimate photonMapRadiance(const RenderProblem& problem, const PhotonEmitter& emitter,
                                    const FreeFlightSampler& flight, const PhotonMapOptions& options);

}  // namespace sky::ref::strategy
