#pragma once
// The (r, mu_s, mu, phi) grid of the scattering-orders solver and its multilinear lookup.
//
// Parameterization (after Bruneton 2017, section 4, with nodes at the ends of every range so the
// angular integrals cover the sphere):
//  r:    uniform in rho = sqrt(r^2 - Rb^2) (0 at the ground, H = sqrt(Rt^2 - Rb^2) at the top):
//        dense near the ground where the aerosol lives.
//  mu:   split at the horizon mu_h(r) = -sqrt(1 - Rb^2/r^2) into a ground half (rays that hit the
//        ground) and a sky half, each with Kh nodes uniform in x = the mean of (a) the normalised
//        distance to the boundary the ray meets (Bruneton's: ground: (d - (r - Rb)) / (rho -
//        (r - Rb)), sky: (d - (Rt - r)) / (rho + H - (Rt - r))) and (b) the angle from the zenith
//        (nadir) over the angle to the horizon; x = 0 at mu = 1 (sky) or -1 (ground), 1 at the
//        horizon. (a) puts nodes densely at the horizon, where radiance changes fastest, (b)
//        keeps the zenith resolved (with (a) alone the first sky interval at the ground spans
//        51 deg and the orders >= 3 came out 2.5% low against the path tracer). The split
//        keeps the discontinuity between ground and sky between the halves; a point is
//        looked up at its own x in its own half at both neighbouring r levels, so the split
//        stays aligned between levels. Node index k: 0..Kh-1 ground (mu increasing), Kh..2Kh-1 sky.
//  mu_s: uniform in w, sun elevation e = (pi/2) w (a + (1 - a)|w|), a = 0.3 (64 nodes: 0.7 deg
//        at the horizon, 1.05 deg at -5 deg, 2.3 deg near the zenith). Twilight needs them (all
//        orders, sun 5 deg below the horizon): the zenith radiance at the ground with 48 nodes
//        is within 0.12% (550 nm) / 0.5% (440 nm) of 96 nodes, 32 nodes were 0.9% / 2.6% low;
//        from 100 km towards the sun 48 -> 64 -> 72 nodes move 440 nm by +0.17%, +0.09%),
//        from e_min = (geometric sunset at the top) - 20 deg
//        to 90 deg. Below e_min the radiance is clamped to its value there (the sun is then > 20
//        deg below the horizon of every point of the atmosphere, all orders are < 1e-5 of noon).
//  phi:  azimuth of the view direction about the vertical, from the sun's azimuth: P+1 nodes
//        uniform in [0, pi] (radiance is even in phi). Along a ray nu = cos(view, sun) is
//        constant and cos(phi) = (nu - mu mu_s) / (sqrt(1-mu^2) sqrt(1-mu_s^2)).
#include <cstddef>
#include <vector>

namespace sky::ref {

struct GridResolution {
  int n_r = 32;
  int n_mu_s = 64;
  int n_mu_half = 32;  // Kh: nodes per half of the mu range
  int n_phi = 25;      // P + 1
  double twilight_node_share = 0.68;  // share of the mu_s nodes from e_min to the knee
  double twilight_knee_deg = 3.0;     // sun elevation where the twilight piece ends
  double mu_distance_share = 0.7;     // weight of the distance coordinate in the mu nodes' x
};

class ScatteringGrid {
 public:
  ScatteringGrid(double bottom_radius, double top_radius, const GridResolution& res);

  size_t nR() const { return nr_; }
  size_t nMuS() const { return ns_; }
  size_t nMu() const { return 2 * kh_; }
  size_t nMuHalf() const { return kh_; }
  size_t nPhi() const { return np_; }
  size_t nodeCount() const { return nr_ * ns_ * 2 * kh_ * np_; }
  size_t node(size_t i, size_t j, size_t k, size_t l) const {
    return ((i * ns_ + j) * 2 * kh_ + k) * np_ + l;
  }

  double radius(size_t i) const { return r_[i]; }
  double muS(size_t j) const { return mu_s_[j]; }
  double phi(size_t l) const { return phi_[l]; }
  // mu of node k at radius r (any r in [Rb, Rt], not only the grid levels), and at level i.
  double mu(double r, size_t k) const;
  double muNode(size_t i, size_t k) const { return mu_node_[i * 2 * kh_ + k]; }
  // x of mu at r in the given half (ground = true), clamped to [0, 1].
  double xOf(double r, double mu, bool ground) const;
  double muOfX(double r, double x, bool ground) const;
  // Radius of the horizon split: mu_h(r).
  double horizonMu(double r) const;


  // Interpolation weights for a point (r, mu_s) and direction (mu, nu); `ground` says which half
  // the ray belongs to (it hits the ground). (r, mu) -> levels i0, i0+1 and mu nodes k0, k0+1;
  // (mu, mu_s, nu) -> mu_s nodes j0, j0+1 and phi nodes l0, l0+1 (u*: weight of the upper node).
  void lookupRadiusMu(double r, double mu, bool ground, size_t& i0, double& ur, size_t& k0,
                      double& ux) const;
  void lookupSunAzimuth(double mu, double mu_s, double nu, size_t& j0, double& us, size_t& l0,
                        double& up) const;
  // Linear interpolation weights in mu_s: value = (1 - u) v[j0] + u v[j0 + 1].
  void muSWeights(double mu_s, size_t& j0, double& u) const;

  double bottom() const { return rb_; }
  double top() const { return rt_; }

 private:
  double rb_, rt_, H_;
  size_t nr_, ns_, kh_, np_;
  double distance_share_;
  double e_min_ = 0, e_knee_ = 0, knee_ = 1, power_ = 1;  // the mu_s node map (see the header)
  std::vector<double> r_, mu_s_, phi_, mu_node_;
  std::vector<double> mus_table_, phi_table_;
  double elevationOfIndex(double f) const;  // sun elevation at fractional mu_s node f
  double muSCoordinate(double mu_s) const;  // fractional mu_s node index
  double phiCoordinate(double cos_phi) const;  // fractional phi node index
};

}  // namespace sky::ref
