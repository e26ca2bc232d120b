#include "strategy_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sky::ref::strategy {

namespace {

bool selected(const SweepOptions& o, const std::string& name) {
  return o.only.empty() || std::find(o.only.begin(), o.only.end(), name) != o.only.end();
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double pow4(int k) { return std::pow(4.0, k); }
long times4k(long n, int k) { return n << (2 * k); }

void progressLine(const StrategyRow& r) {
  std::fprintf(stderr, "[strategies] %-12s %-13s %-26s L%d %9ld %-8s %.6e +- %.1e (%+.2f%%) %7.2f s%s\n", r.scene.c_str(),
               r.quantity.c_str(), r.strategy.c_str(), r.level, r.budget, r.budget_unit.c_str(), r.estimate, r.std_error,
               r.truth != 0 ? 100 * r.error() / r.truth : 0.0, r.cpu_seconds, r.stopped_early ? " (cut)" : "");
}

}  // namespace

struct StrategyFactory::Impl {
  const StrategyScene& scene;
  int threads;
  std::map<std::string, std::shared_ptr<const MajorantSource>> built;
  std::map<std::string, double> seconds;
  std::string kdtree_note;
};

StrategyFactory::StrategyFactory(const StrategyScene& scene, int threads) : impl_(new Impl{scene, threads, {}, {}, {}}) {}
StrategyFactory::~StrategyFactory() = default;

std::shared_ptr<const MajorantSource> StrategyFactory::majorant(const std::string& name) {
  auto it = impl_->built.find(name);
  if (it != impl_->built.end()) return it->second;
  const auto& m = impl_->scene.problem.medium;
  const double c0 = processCpuSeconds();
  std::shared_ptr<const MajorantSource> src;
  if (name == "global") {
    src = std::make_shared<GlobalMajorant>(m);
  } else if (name == "grid") {
    src = std::make_shared<MinMaxGridMajorant>(m, impl_->scene.grid_cells, impl_->threads);
  } else if (name == "kdtree") {
    KdTreeOptions ko = impl_->scene.kdtree;
    ko.threads = impl_->threads;
    auto kd = std::make_shared<KdTreeMajorant>(m, ko);
    std::ostringstream n;
    n << kd->nodeCount() << " nodes, depth " << kd->depth();
    impl_->kdtree_note = n.str();
    src = kd;
  } else if (name == "native") {
    src = m->nativeMajorant();
  } else {
    throw std::invalid_argument("unknown majorant structure '" + name + "'");
  }
  impl_->seconds[name] = processCpuSeconds() - c0;
  impl_->built[name] = src;
  return src;
}

double StrategyFactory::setupSeconds(const std::string& name) const {
  const auto it = impl_->seconds.find(name);
  return it == impl_->seconds.end() ? 0.0 : it->second;
}

std::string StrategyFactory::kdtreeNote() const { return impl_->kdtree_note; }

MarchOptions StrategyFactory::march(bool adaptive, int k) const {
  MarchOptions m;
  m.adaptive = adaptive;
  m.step_m = impl_->scene.march_step_m * std::pow(2.0, -0.5 * k);
  m.tolerance = impl_->scene.march_tolerance / pow4(k);
  m.min_step_m = 1e-4 * impl_->scene.march_step_m;
  return m;
}

std::vector<std::string> pathTracedStrategyNames() {
  return {"uniform",    "analytic",     "march-fixed",  "march-adaptive",        "delta-global",
          "delta-grid", "delta-kdtree", "delta-native", "delta-kdtree-residual", "delta-kdtree-tracklength"};
}

StrategyFactory::PathStrategy StrategyFactory::path(const std::string& name, int level) {
  const QuadratureOptions q;
  PathStrategy p;
  if (name == "uniform" || name == "analytic") {
    p.flight = name == "uniform" ? makeUniformFlight(q) : makeAnalyticFlight(q);
    p.shadow = makeExactTransmittance(q);
  } else if (name == "march-fixed" || name == "march-adaptive") {
    const MarchOptions m = march(name == "march-adaptive", level);
    p.flight = makeMarchFlight(m);
    p.shadow = makeMarchTransmittance(m);
    p.unbiased = false;
    p.knob = m.adaptive ? "tolerance " + fmt(m.tolerance) : "step " + fmt(m.step_m) + " m";
  } else if (name.rfind("delta-", 0) == 0) {
    std::string src = name.substr(6), nee = "ratio";
    for (const char* suffix : {"-residual", "-tracklength"})
      if (src.size() > std::string(suffix).size() && src.compare(src.size() - std::string(suffix).size(), std::string::npos, suffix) == 0) {
        nee = std::string(suffix).substr(1);
        src = src.substr(0, src.size() - nee.size() - 1);
      }
    auto m = majorant(src);
    p.majorant = src;
    p.flight = makeDeltaFlight(m);
    p.shadow = nee == "tracklength" ? makeTrackLengthTransmittance(m) : makeRatioTransmittance(m, nee == "residual");
    if (src == "kdtree") p.knob = kdtreeNote();
  } else {
    throw std::invalid_argument("unknown path-traced strategy '" + name + "'");
  }
  return p;
}

double StrategyRow::rmse() const {
  // A deterministic result (or a Monte Carlo run whose samples all agreed) is off by its error.
  if (!(std_error > 0)) return std::abs(error());
  if (unbiased) return std_error;  // the tests check the mean within 3 sigma of the truth
  const double e2 = error() * error();
  const double bias2 = std::max(0.0, e2 - std_error * std_error - truth_se * truth_se);
  return std::sqrt(std_error * std_error + bias2);
}

double StrategyRow::efficiency() const {
  const double rel = truth != 0 ? rmse() / std::abs(truth) : rmse();
  if (!(cpu_seconds > 0)) return 0;
  return rel > 0 ? 1 / (rel * rel * cpu_seconds) : std::numeric_limits<double>::infinity();
}

std::vector<std::string> radianceStrategyNames() {
  return {"uniform",      "analytic",     "march-fixed",  "march-adaptive",          "delta-global",
          "delta-grid",   "delta-kdtree", "delta-native", "delta-kdtree-residual",   "delta-kdtree-tracklength",
          "photon-map",   "photon-map-small", "photon-map-progressive", "orders"};
}

std::vector<std::string> transmittanceStrategyNames() {
  std::vector<std::string> n{"march-fixed", "march-adaptive"};
  for (const char* kind : {"track-length-", "ratio-", "residual-ratio-"})
    for (const char* s : {"global", "grid", "kdtree", "native"}) n.push_back(std::string(kind) + s);
  return n;
}

void runStrategies(const StrategyScene& scene, const SweepOptions& o, const std::function<void(const StrategyRow&)>& emit) {
  if (o.levels < 1 || o.levels > 8) throw std::invalid_argument("strategies: levels must be in [1, 8]");
  if (!(o.max_seconds > 0)) throw std::invalid_argument("strategies: max_seconds must be > 0");
  if (!(scene.truth != 0)) throw std::invalid_argument("strategies: scene " + scene.name + " has no truth");
  StrategyFactory st(scene, o.threads);
  const RenderProblem& pb = scene.problem;
  auto base = [&](const std::string& quantity, const std::string& name, bool unbiased, int level) {
    StrategyRow r;
    r.scene = scene.name;
    r.quantity = quantity;
    r.strategy = name;
    r.unbiased = unbiased;
    r.level = level;
    r.truth = scene.truth;
    r.truth_se = scene.truth_se;
    return r;
  };
  auto fill = [&](StrategyRow& r, const Estimate& e) {
    r.estimate = e.value;
    r.std_error = e.std_error;
    r.cpu_seconds = e.cpu_seconds;
    r.wall_seconds = e.wall_seconds;
    r.evaluations = e.stats.evaluations;
    r.tentative = e.stats.tentative;
    r.stopped_early = e.stopped_early;
    r.budget = e.samples;
  };
  // Runs levels 0.. of one strategy; `one(level, row)` measures a row. Stops past max_seconds.
  auto sweep = [&](const std::function<void(int, StrategyRow&)>& one, const std::string& quantity,
                   const std::string& name, bool unbiased) {
    for (int k = 0; k < o.levels; ++k) {
      StrategyRow r = base(quantity, name, unbiased, k);
      one(k, r);
      if (o.progress) progressLine(r);
      emit(r);
      if (r.stopped_early || r.cpu_seconds * 4 > 1.5 * o.max_seconds) break;
    }
  };
  RunOptions ro;
  ro.threads = o.threads;
  ro.max_seconds = o.max_seconds;
  for (const std::string& name : pathTracedStrategyNames()) {
    if (!selected(o, name)) continue;
    const bool unbiased = st.path(name, 0).unbiased;
    sweep(
        [&](int k, StrategyRow& r) {
          const StrategyFactory::PathStrategy p = st.path(name, k);
          r.knob = p.knob;
          r.setup_seconds = p.majorant.empty() ? 0.0 : st.setupSeconds(p.majorant);
          RunOptions run = ro;
          run.samples = times4k(scene.base_samples, k);
          run.seed = o.seed + static_cast<std::uint64_t>(k) * 1000003;
          fill(r, pathTrace(pb, *p.flight, *p.shadow, run));
          r.budget_unit = "paths";
          r.memory_bytes = p.flight->memoryBytes();
        },
        "radiance", name, unbiased);
  }
  // Photon maps: photons tracked by delta tracking on the kd-tree.
  auto photonMap = [&](const std::string& name, double radius, bool progressive) {
    if (!selected(o, name)) return;
    sweep(
        [&](int k, StrategyRow& r) {
          auto flight = makeDeltaFlight(st.majorant("kdtree"));
          r.setup_seconds = st.setupSeconds("kdtree");
          PhotonMapOptions pm;
          pm.radius_m = radius;
          pm.progressive = progressive;
          pm.photons_per_pass = progressive ? scene.base_photons : times4k(scene.base_photons, k);
          pm.passes = progressive ? static_cast<int>(8 * pow4(k)) : 8;
          pm.seed = o.seed + 77 + static_cast<std::uint64_t>(k) * 1000003;
          pm.threads = o.threads;
          pm.max_seconds = o.max_seconds;
          RenderProblem all = pb;
          all.max_orders = -1;
          const PhotonMapEstimate e = photonMapRadiance(all, scene.emitter, *flight, pm);
          fill(r, e.estimate);
          r.budget_unit = "photons";
          r.memory_bytes = e.memory_bytes;
          r.knob = "r " + fmt(radius) + (progressive ? " -> " + fmt(e.final_radius_m) : "") + " m, " +
                   std::to_string(e.passes) + " passes, " + std::to_string(e.stored_photons) + " stored/pass";
        },
        "radiance", name, false);
  };
  photonMap("photon-map", scene.photon_radius_m, false);
  photonMap("photon-map-small", scene.photon_radius_m / 4, false);
  photonMap("photon-map-progressive", scene.photon_radius_m, true);
  // The radiosity-like solver: successive orders on grids coarser than the truth's.
  if (scene.atmosphere && selected(o, "orders")) {
    const GridResolution grids[4] = {{8, 16, 6, 7}, {12, 24, 9, 10}, {16, 32, 12, 13}, {24, 48, 18, 19}};
    sweep(
        [&](int k, StrategyRow& r) {
          OrdersOptions oo;
          oo.grid = grids[std::min(k, 3)];
          oo.threads = o.threads;
          const double c0 = processCpuSeconds();
          const auto w0 = std::chrono::steady_clock::now();
          const ScatteringOrdersSolver solver(*scene.atmosphere, oo);
          r.estimate = solver.radiance(scene.query).radiance[0];
          r.cpu_seconds = processCpuSeconds() - c0;
          r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
          const size_t nodes = static_cast<size_t>(oo.grid.n_r) * oo.grid.n_mu_s * 2 * oo.grid.n_mu_half * oo.grid.n_phi;
          r.budget = static_cast<long>(nodes);
          r.budget_unit = "nodes";
          // I_prev, I_next, I_total per scattering component (2) and L_n: 7 doubles per node.
          r.memory_bytes = 7 * sizeof(double) * nodes;
          r.knob = "grid " + std::to_string(oo.grid.n_r) + "x" + std::to_string(oo.grid.n_mu_s) + "x" +
                   std::to_string(2 * oo.grid.n_mu_half) + "x" + std::to_string(oo.grid.n_phi) + ", " +
                   std::to_string(solver.report().orders) + " orders";
        },
        "radiance", "orders", false);
  }
  if (!o.transmittance) return;
  // The transmittance of the scene's shadow ray: truth by exact quadrature.
  RenderProblem shadow = pb;
  shadow.camera = scene.shadow_ray;
  const RayExtent e = pb.medium->extent(shadow.camera);
  if (e.empty || e.hits_surface || !(e.t_out > e.t_in)) return;
  TrackStats tst;
  const double T_truth = std::exp(-opticalDepth(*pb.medium, shadow.camera, e.t_in, e.t_out, tst, {1e-10, 1e-12, 700}));
  if (!(T_truth > 1e-12)) return;
  auto tbase = [&](const std::string& name, bool unbiased, int k) {
    StrategyRow r = base("transmittance", name, unbiased, k);
    r.truth = T_truth;
    r.truth_se = 1e-9 * T_truth;
    return r;
  };
  for (bool adaptive : {false, true}) {
    const std::string name = adaptive ? "march-adaptive" : "march-fixed";
    if (!selected(o, "T-" + name) && !selected(o, name)) continue;
    for (int k = 0; k < o.levels; ++k) {
      StrategyRow r = tbase(name, false, k);
      const MarchOptions m = st.march(adaptive, k);
      r.knob = adaptive ? "tolerance " + fmt(m.tolerance) : "step " + fmt(m.step_m) + " m";
      TrackStats s;
      Rng rng(o.seed, 0);
      const auto est = makeMarchTransmittance(m);
      const double c0 = processCpuSeconds();
      r.estimate = est->estimate(*pb.medium, shadow.camera, e.t_in, e.t_out, rng, s);
      r.cpu_seconds = processCpuSeconds() - c0;
      r.evaluations = s.evaluations;
      r.budget = s.evaluations;
      r.budget_unit = "evaluations";
      if (o.progress) progressLine(r);
      emit(r);
    }
  }
  for (const char* kind : {"track-length-", "ratio-", "residual-ratio-"})
    for (const char* src_c : {"global", "grid", "kdtree", "native"}) {
      const std::string src = src_c, name = std::string(kind) + src;
      if (!selected(o, "T-" + name) && !selected(o, name)) continue;
      for (int k = 0; k < o.levels; ++k) {
        StrategyRow r = tbase(name, true, k);
        auto m = st.majorant(src);
        r.setup_seconds = st.setupSeconds(src);
        const auto est = std::string(kind) == "track-length-" ? makeTrackLengthTransmittance(m)
                                                              : makeRatioTransmittance(m, std::string(kind) == "residual-ratio-");
        RunOptions run = ro;
        run.samples = times4k(scene.base_samples, k);
        run.seed = o.seed + 5 + static_cast<std::uint64_t>(k) * 1000003;
        fill(r, transmittanceAlongCamera(shadow, *est, run));
        r.budget_unit = "samples";
        r.memory_bytes = m->memoryBytes();
        if (o.progress) progressLine(r);
        emit(r);
        if (r.stopped_early || r.cpu_seconds * 4 > 1.5 * o.max_seconds) break;
      }
    }
}

std::string strategyCsvHeader() {
  return "scene,quantity,strategy,unbiased,level,budget,budget_unit,cpu_s,wall_s,setup_s,estimate,std_error,truth,"
         "truth_se,error,rel_error,rmse,rel_rmse,efficiency,memory_bytes,evaluations,tentative,stopped_early,knob";
}

std::string strategyCsvLine(const StrategyRow& r) {
  std::ostringstream s;
  s.precision(9);
  const double rel = r.truth != 0 ? r.error() / r.truth : 0.0;
  const double rel_rmse = r.truth != 0 ? r.rmse() / std::abs(r.truth) : r.rmse();
  s << r.scene << ',' << r.quantity << ',' << r.strategy << ',' << (r.unbiased ? 1 : 0) << ',' << r.level << ','
    << r.budget << ',' << r.budget_unit << ',' << r.cpu_seconds << ',' << r.wall_seconds << ',' << r.setup_seconds << ','
    << r.estimate << ',' << r.std_error << ',' << r.truth << ',' << r.truth_se << ',' << r.error() << ',' << rel << ','
    << r.rmse() << ',' << rel_rmse << ',' << r.efficiency() << ',' << r.memory_bytes << ',' << r.evaluations << ','
    << r.tentative << ',' << (r.stopped_early ? 1 : 0) << ",\"" << r.knob << '"';
  return s.str();
}

std::vector<StrategyRow> finalRows(const std::vector<StrategyRow>& rows) {
  std::map<std::string, StrategyRow> last;
  std::vector<std::string> order;
  for (const StrategyRow& r : rows) {
    const std::string key = r.scene + "|" + r.quantity + "|" + r.strategy;
    if (!last.count(key)) order.push_back(key);
    if (!last.count(key) || r.level >= last[key].level) last[key] = r;
  }
  std::vector<StrategyRow> out;
  for (const std::string& k : order) out.push_back(last[k]);
  return out;
}

}  // namespace sky::ref::strategy
