#pragma once
// Majorants along a ray, the shape the trackers walk (pbrt-v4: a medium's SampleRay returns a
// majorant iterator). A source cuts [ta, tb] into segments on which
//   sigma_lo(t) <= sigma_t,c(t) <= sigma_hi(t),  sigma(t) = s0 exp(-c (t - t0))  (c = 0: constant)
// for each of its channels c; the channels' sigma_t add up to the medium's (superposition: the
// first collision of the sum is the earliest of the channels' first collisions, and the
// transmittance is the product). One channel (the total) for every source except the
// atmosphere's native one, whose analytic envelopes are per component.
//
// Sources here: the global majorant (one constant over the whole medium) and the generic min-max
// grid (cells over Medium::structureBox, bounds from Medium::sigmaTBounds, walked by the 3D DDA of
// grid_dda.h).
// The adaptive kd-tree is in majorant_kdtree.h, the media's native sources with the media.
#include <memory>
#include <string>
#include <vector>

#include "envelope_segment.h"
#include "strategy_medium.h"

namespace sky::ref::strategy {

// sigma_lo(t) = lo0 exp(-c_lo (t - t0)) <= sigma_t,c(t) <= sigma_hi(t) = hi0 exp(-c_hi (t - t0)),
// m^-1; exact where sigma_t,c == sigma_hi == sigma_lo on the segment.
using Segment = EnvelopeSegment;

// Appends the constant segment sigma_lo = lo <= sigma_t <= sigma_hi = hi on [t0, t1], or
// extends the last one where it ends at t0 with the same constant bounds (fewer segments, the
// same majorant process): the walks of the min-max grid and the kd-tree.
void appendConstantSegment(std::vector<Segment>& out, double t0, double t1, double hi, double lo);

class MajorantSource {
 public:
  virtual ~MajorantSource() = default;
  virtual std::string name() const = 0;
  virtual int channels() const { return 1; }
  // sigma_t of channel c at p; the channels sum to the medium's sigma_t.
  virtual double channelSigmaT(const Vec3& p, int channel) const = 0;
  // The segments of channel c covering [ta, tb] (where none is given, sigma_t,c = 0), in order;
  // `out` is cleared first.
  virtual void segments(const Ray& ray, double ta, double tb, int channel, std::vector<Segment>& out) const = 0;
  // Trackers ask for at most this length of ray at a time (lazy walking of long rays).
  virtual double window() const { return kInf; }
  virtual size_t memoryBytes() const = 0;
};

// sigma_maj = Medium::globalSigmaTMax() everywhere, control 0.
class GlobalMajorant final : public MajorantSource {
 public:
  explicit GlobalMajorant(std::shared_ptr<const Medium> medium);
  std::string name() const override { return "global"; }
  double channelSigmaT(const Vec3& p, int) const override { return medium_->sigmaT(p); }
  void segments(const Ray& ray, double ta, double tb, int channel, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override { return sizeof(double); }
  double sigmaMaj() const { return sigma_maj_; }

 private:
  std::shared_ptr<const Medium> medium_;
  double sigma_maj_;
};

// n^3 cells (n = cells per axis of the longest side; the others in proportion) over
// Medium::structureBox with sigmaTBounds per cell; outside the box the global bound.
class MinMaxGridMajorant final : public MajorantSource {
 public:
  MinMaxGridMajorant(std::shared_ptr<const Medium> medium, int cells_longest_axis, int threads = 0);
  std::string name() const override { return "grid"; }
  double channelSigmaT(const Vec3& p, int) const override { return medium_->sigmaT(p); }
  void segments(const Ray& ray, double ta, double tb, int channel, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override { return 2 * sizeof(double) * hi_.size(); }
  int cells(int axis) const { return n_[axis]; }

 private:
  std::shared_ptr<const Medium> medium_;
  Box box_;
  int n_[3] = {1, 1, 1};
  double cell_[3] = {1, 1, 1};
  double global_;
  std::vector<double> hi_, lo_;
};

// Pieces of [ta, tb] outside `box` get the constant `sigma_out` (appended around the inside
// pieces produced by `inside`): the fallback of the windowed structures.
template <class Inside>
void segmentsWithFallback(const Box& box, const Ray& ray, double ta, double tb, double sigma_out,
                          std::vector<Segment>& out, Inside&& inside) {
  out.clear();
  double a = ta, b = tb;
  const bool hit = box.clip(ray, a, b);
  auto outside = [&](double u, double v) {
    if (v > u && sigma_out > 0) out.push_back(Segment::constant(u, v, sigma_out));
  };
  if (!hit) {
    outside(ta, tb);
    return;
  }
  outside(ta, a);
  inside(a, b);
  outside(b, tb);
}

}  // namespace sky::ref::strategy
