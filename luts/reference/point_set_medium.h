#pragma once
// A point-set medium (the theory's "point sets" storage): the density is a sum of particles
// with smooth, compactly supported kernels,
//   rho(x) = sum_i m_i W(|x - c_i| / h_i) / h_i^3,
//   W(q) = 21 / (2 pi) (1 - q)^4 (1 + 4 q) for q <= 1 (Wendland C2, integral over R^3 = 1),
// sigma_t = sigma_scale rho. A SphereBvh over the supports finds the particles around a point
// (evaluation) and along a ray (majorants). Its native majorant along a ray is the sweep of the
// particles' chords: particle i adds its kernel's largest value on the ray,
// m_i W(d_i / h_i) / h_i^3 with d_i its centre's distance from the line, over its chord; the sum
// is piecewise constant and bounds rho on the ray. Box bounds (for the generic grid and the
// kd-tree) sum m_i W(dist(c_i, box) / h_i) / h_i^3 over the particles reaching the box.
//
// fitPointSet builds one from any density on a box: particles on a lattice of spacing s, support
// h = kappa s, masses m_i = f(c_i) s^3 (the SPH interpolant of f); particles whose mass is 0 are
// dropped (empty space costs nothing). Its errors: the kernel smooths f over h (second order in
// h), and the lattice sum of W reproduces a constant only to 0.95% RMS at kappa = 2 (7.9% at
// 1.5, 0.09% at 3; measured). Correcting the masses at the lattice points makes it worse (they
// are where the lattice sum peaks: a constant comes out 3.4% low), so there is no correction.
#include <functional>
#include <memory>

#include "phase.h"
#include "sphere_bvh.h"
#include "strategy_medium.h"

namespace sky::ref::strategy {

struct Particle {
  Vec3 c;
  double h = 1;  // support radius, m
  double m = 0;  // mass: integral of the particle's density, m^3
};

double wendlandC2(double q);  // W(q) above (0 for q >= 1)

struct PointSetSpec {
  std::vector<Particle> particles;
  double sigma_scale = 1;  // sigma_t = sigma_scale rho, m^-1
  double albedo = 1;
  PhaseFunction phase;
};

std::shared_ptr<const Medium> makePointSetMedium(const PointSetSpec& spec);

struct PointSetFit {
  double spacing_m = 50;
  double kappa = 2;  // support radius / spacing
  int threads = 0;
};
// f: density (dimensionless) at a point of `box`.
std::vector<Particle> fitPointSet(const std::function<double(const Vec3&)>& f, const Box& box, const PointSetFit& fit);
// rho of a particle set at x, brute force over all particles (tests).
double pointSetDensityBruteForce(const std::vector<Particle>& particles, const Vec3& x);

}  // namespace sky::ref::strategy
