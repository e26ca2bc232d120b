#include "strategy_tracking.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "envelope_segment.h"

namespace sky::ref::strategy {

namespace {

constexpr double kSlack = 1e-9;       // relative: bounds and densities are computed differently
constexpr double kRoulette = 0.05;    // ratio tracking: roulette below this transmittance

void checkUpper(double sigma, double hi, TrackStats& st) {
  if (sigma > hi * (1 + kSlack) + 1e-300) {
    ++st.violations;
    st.worst_ratio = std::max(st.worst_ratio, sigma / std::max(hi, 1e-300));
  }
}

// Walks the segments of one channel over [ta, cap) in windows (the source's window, doubling
// each time), calling window_body(segs) with each window's segments; window_body returns true to
// stop. Returns whether it stopped.
template <class WindowBody>
bool forEachWindow(const MajorantSource& src, int channel, const Ray& ray, double ta, double cap,
                   std::vector<Segment>& segs, WindowBody&& window_body) {
  double a = ta, w = src.window();
  while (a < cap) {
    const double b = std::isfinite(w) ? std::min(cap, a + w) : cap;
    src.segments(ray, a, b, channel, segs);
    if (window_body(segs)) return true;
    a = b;
    w *= 2;
  }
  return false;
}

// The tentative collisions of one channel's majorant process over [ta, cap), calling
// event(seg, t) at each; event returns true to stop. Returns the t where it stopped, or +inf.
template <class Event>
double walkMajorant(const MajorantSource& src, int channel, const Ray& ray, double ta, double cap, Rng& rng,
                    std::vector<Segment>& segs, Event&& event) {
  double t_stop = kInf;
  forEachWindow(src, channel, ray, ta, cap, segs, [&](const std::vector<Segment>& window) {
    for (const Segment& s : window) {
      t_stop = majorantProcess(
          s.t0, s.t1, s.c_hi, [&](double t) { return s.hi(t); }, rng, [&](double t) { return event(s, t); });
      if (t_stop < kInf) return true;
    }
    return false;
  });
  return t_stop;
}

double deltaChannel(const MajorantSource& src, int c, const Ray& ray, double ta, double cap, Rng& rng,
                    TrackStats& st, std::vector<Segment>& segs) {
  return walkMajorant(src, c, ray, ta, cap, rng, segs, [&](const Segment& s, double t) {
    if (s.exact) return true;
    ++st.tentative;
    ++st.evaluations;
    const double sigma = src.channelSigmaT(ray.at(t), c);
    const double hi = s.hi(t);
    checkUpper(sigma, hi, st);
    return rng.uniform() * hi < sigma;
  });
}

class UniformFlight final : public FreeFlightSampler {
 public:
  explicit UniformFlight(const QuadratureOptions& q) : q_(q) {}
  std::string name() const override { return "uniform"; }
  bool unbiased() const override { return true; }
  Flight sample(const Medium& m, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    Flight f;
    const double tau = opticalDepth(m, ray, ta, tb, st, q_);
    const double p_collide = tau > q_.tau_stop ? 1.0 : -std::expm1(-tau);
    if (!(rng.uniform() < p_collide)) return f;  // escape: weight T / P(escape) = 1
    f.collided = true;
    f.t = ta + rng.uniform() * (tb - ta);
    const double tau_t = opticalDepth(m, ray, ta, f.t, st, q_);
    const double sigma = m.sigmaT(ray.at(f.t));
    ++st.evaluations;
    f.weight = tau_t > q_.tau_stop ? 0.0 : std::exp(-tau_t) * sigma * (tb - ta) / p_collide;
    return f;
  }

 private:
  QuadratureOptions q_;
};

class AnalyticFlight final : public FreeFlightSampler {
 public:
  explicit AnalyticFlight(const QuadratureOptions& q) : q_(q) {}
  std::string name() const override { return "analytic"; }
  bool unbiased() const override { return true; }
  Flight sample(const Medium& m, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    Flight f;
    const double t = invertOpticalDepth(m, ray, ta, tb, -std::log1p(-rng.uniform()), st, q_);
    if (t < tb) {
      f.collided = true;
      f.t = t;
    }
    return f;
  }

 private:
  QuadratureOptions q_;
};

class MarchFlight final : public FreeFlightSampler {
 public:
  explicit MarchFlight(const MarchOptions& o) : o_(o) {}
  std::string name() const override { return o_.adaptive ? "march-adaptive" : "march-fixed"; }
  bool unbiased() const override { return false; }
  Flight sample(const Medium& m, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    Flight f;
    double t_hit = kInf;
    marchOpticalDepth(m, ray, ta, tb, -std::log1p(-rng.uniform()), o_, st, t_hit);
    if (t_hit < tb) {
      f.collided = true;
      f.t = t_hit;
    }
    return f;
  }

 private:
  MarchOptions o_;
};

class DeltaFlight final : public FreeFlightSampler {
 public:
  explicit DeltaFlight(std::shared_ptr<const MajorantSource> s) : src_(std::move(s)) {}
  std::string name() const override { return "delta-" + src_->name(); }
  bool unbiased() const override { return true; }
  size_t memoryBytes() const override { return src_->memoryBytes(); }
  Flight sample(const Medium&, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    thread_local std::vector<Segment> segs;
    Flight f;
    double cap = tb;
    for (int c = 0; c < src_->channels(); ++c) {
      const double t = deltaChannel(*src_, c, ray, ta, cap, rng, st, segs);
      if (t < cap) {
        cap = t;
        f.collided = true;
        f.t = t;
      }
    }
    return f;
  }

 private:
  std::shared_ptr<const MajorantSource> src_;
};

class ExactTransmittance final : public TransmittanceEstimator {
 public:
  explicit ExactTransmittance(const QuadratureOptions& q) : q_(q) {}
  std::string name() const override { return "exact"; }
  bool unbiased() const override { return true; }
  double estimate(const Medium& m, const Ray& ray, double ta, double tb, Rng&, TrackStats& st) const override {
    const double tau = opticalDepth(m, ray, ta, tb, st, q_);
    return tau > q_.tau_stop ? 0.0 : std::exp(-tau);
  }

 private:
  QuadratureOptions q_;
};

class MarchTransmittance final : public TransmittanceEstimator {
 public:
  explicit MarchTransmittance(const MarchOptions& o) : o_(o) {}
  std::string name() const override { return o_.adaptive ? "march-adaptive" : "march-fixed"; }
  bool unbiased() const override { return false; }
  double estimate(const Medium& m, const Ray& ray, double ta, double tb, Rng&, TrackStats& st) const override {
    double t_hit = kInf;
    return std::exp(-marchOpticalDepth(m, ray, ta, tb, kInf, o_, st, t_hit));
  }

 private:
  MarchOptions o_;
};

class TrackLengthTransmittance final : public TransmittanceEstimator {
 public:
  explicit TrackLengthTransmittance(std::shared_ptr<const MajorantSource> s) : src_(std::move(s)) {}
  std::string name() const override { return "track-length-" + src_->name(); }
  bool unbiased() const override { return true; }
  size_t memoryBytes() const override { return src_->memoryBytes(); }
  double estimate(const Medium&, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    thread_local std::vector<Segment> segs;
    for (int c = 0; c < src_->channels(); ++c)
      if (deltaChannel(*src_, c, ray, ta, tb, rng, st, segs) < tb) return 0.0;
    return 1.0;
  }

 private:
  std::shared_ptr<const MajorantSource> src_;
};

class RatioTransmittance final : public TransmittanceEstimator {
 public:
  RatioTransmittance(std::shared_ptr<const MajorantSource> s, bool residual) : src_(std::move(s)), residual_(residual) {}
  std::string name() const override { return (residual_ ? "residual-ratio-" : "ratio-") + src_->name(); }
  bool unbiased() const override { return true; }
  size_t memoryBytes() const override { return src_->memoryBytes(); }
  double estimate(const Medium&, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const override {
    thread_local std::vector<Segment> segs;
    double T = 1;
    for (int c = 0; c < src_->channels() && T > 0; ++c) {
      bool killed = false;  // by the roulette
      forEachWindow(*src_, c, ray, ta, tb, segs, [&](const std::vector<Segment>& window) {
        for (const Segment& s : window) {
          const double len = s.t1 - s.t0;
          if (s.exact) {
            T *= std::exp(-envelopeIntegral(s.hi0, s.c_hi, len));
            continue;
          }
          // Control part exactly; the residual sigma - lo tracked against sigma_r.
          const bool constant = s.c_hi == 0 && s.c_lo == 0;
          const double lo0 = residual_ ? s.lo0 : 0.0;
          if (residual_) T *= std::exp(-envelopeIntegral(s.lo0, s.c_lo, len));
          const double r0 = constant ? s.hi0 - lo0 : s.hi0;
          if (!(r0 > 0)) continue;
          majorantProcess(
              s.t0, s.t1, constant ? 0.0 : s.c_hi, [&](double t) { return constant ? r0 : s.hi(t); }, rng,
              [&](double t) {
                ++st.tentative;
                ++st.evaluations;
                const double sigma = src_->channelSigmaT(ray.at(t), c);
                const double hi = s.hi(t), lo = residual_ ? s.lo(t) : 0.0;
                checkUpper(sigma, hi, st);
                if (residual_ && sigma < lo * (1 - kSlack) - 1e-300) ++st.violations;
                const double r = constant ? r0 : hi;
                T *= 1 - (sigma - lo) / r;
                if (T < kRoulette) {
                  // Survive with probability T / kRoulette carrying kRoulette: the mean is unchanged.
                  if (!(rng.uniform() * kRoulette < T)) {
                    killed = true;
                    return true;
                  }
                  T = kRoulette;
                }
                return false;
              });
          if (killed) return true;
        }
        return !(T > 0);
      });
      if (killed) return 0.0;
    }
    return T;
  }

 private:
  std::shared_ptr<const MajorantSource> src_;
  bool residual_;
};

}  // namespace

double marchOpticalDepth(const Medium& m, const Ray& ray, double ta, double tb, double target,
                         const MarchOptions& opt, TrackStats& st, double& t_hit) {
  t_hit = kInf;
  thread_local std::vector<std::pair<double, double>> pieces;
  m.supportIntervals(ray, ta, tb, pieces);
  double tau = 0;
  for (const auto& [a, b] : pieces) {
    double t = a, h = std::min(opt.step_m, opt.max_step_m);
    while (t < b) {
      double step = std::min(h, b - t), d_tau = 0;
      if (!opt.adaptive) {
        d_tau = m.sigmaT(ray.at(t + 0.5 * step)) * step;
        ++st.evaluations;
      } else {
        for (;;) {
          // Step doubling: one midpoint step M1 against two half steps M2 (error of M2 ~ (M2 - M1) / 3).
          const double m1 = m.sigmaT(ray.at(t + 0.5 * step)) * step;
          const double m2 = (m.sigmaT(ray.at(t + 0.25 * step)) + m.sigmaT(ray.at(t + 0.75 * step))) * 0.5 * step;
          st.evaluations += 3;
          const double err = std::abs(m2 - m1) / 3;
          if (err <= opt.tolerance || step <= opt.min_step_m) {
            d_tau = m2;
            const double grow = err > 0 ? 0.9 * std::cbrt(opt.tolerance / err) : 2.0;
            h = std::clamp(step * std::clamp(grow, 0.5, 2.0), opt.min_step_m, opt.max_step_m);
            break;
          }
          step = std::max(opt.min_step_m, 0.5 * step);
        }
      }
      if (tau + d_tau >= target) {
        // sigma taken constant within the step.
        t_hit = t + step * (d_tau > 0 ? (target - tau) / d_tau : 0.0);
        return target;
      }
      tau += d_tau;
      t += step;
    }
  }
  return tau;
}

std::unique_ptr<FreeFlightSampler> makeUniformFlight(const QuadratureOptions& q) {
  return std::make_unique<UniformFlight>(q);
}
std::unique_ptr<FreeFlightSampler> makeAnalyticFlight(const QuadratureOptions& q) {
  return std::make_unique<AnalyticFlight>(q);
}
std::unique_ptr<FreeFlightSampler> makeMarchFlight(const MarchOptions& o) { return std::make_unique<MarchFlight>(o); }
std::unique_ptr<FreeFlightSampler> makeDeltaFlight(std::shared_ptr<const MajorantSource> s) {
  return std::make_unique<DeltaFlight>(std::move(s));
}
std::unique_ptr<TransmittanceEstimator> makeExactTransmittance(const QuadratureOptions& q) {
  return std::make_unique<ExactTransmittance>(q);
}
std::unique_ptr<TransmittanceEstimator> makeMarchTransmittance(const MarchOptions& o) {
  return std::make_unique<MarchTransmittance>(o);
}
std::unique_ptr<TransmittanceEstimator> makeTrackLengthTransmittance(std::shared_ptr<const MajorantSource> s) {
  return std::make_unique<TrackLengthTransmittance>(std::move(s));
}
std::unique_ptr<TransmittanceEstimator> makeRatioTransmittance(std::shared_ptr<const MajorantSource> s,
                                                               bool residual) {
  return std::make_unique<RatioTransmittance>(std::move(s), residual);
}

}  // namespace sky::ref::strategy
