// sky-ref strategies: every participating-media strategy of the reference on the comparison
// scenes (luts/reference/strategy_scenes.h), at growing budgets: CSV rows (scene, quantity,
// strategy, budget, CPU time, estimate, standard error, error against the truth, memory, ...),
// the efficiency 1 / (relative MSE x time) of each strategy at its largest budget, the storage
// comparison of the cloud column, and a log-log plot of error against time per scene
// (tests/bench/plot_strategies.gp). Progress on stderr. docs/strategies.md holds the results.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "reference/cloud_scene.h"
#include "reference/strategy_runner.h"
#include "reference/strategy_storage.h"

namespace sky::ref::tools {

namespace {

using namespace sky::ref::strategy;

const std::vector<std::string> kScenes{"slab", "earth-ground", "earth-orbit", "cloud", "grid", "points"};

std::vector<std::string> splitList(const std::string& flag, const std::string& text,
                                   const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (std::find(allowed.begin(), allowed.end(), item) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ",") + a;
      throw UsageError(flag + ": unknown name '" + item + "' (allowed: " + list + ")");
    }
    out.push_back(item);
  }
  if (out.empty()) throw UsageError(flag + " expects a comma-separated list");
  return out;
}

void checkDirectory(const std::string& flag, const std::string& path, bool is_file) {
  if (path.find('\'') != std::string::npos) throw UsageError(flag + " " + path + ": must not contain a quote");
  const std::filesystem::path p = std::filesystem::absolute(path);
  const std::filesystem::path dir = is_file ? p.parent_path() : p;
  if (!std::filesystem::is_directory(dir)) throw UsageError(flag + ": no directory '" + dir.string() + "'");
  if (::access(dir.c_str(), W_OK) != 0) throw UsageError(flag + ": directory '" + dir.string() + "' is not writable");
}

void plotScene(const std::string& csv, const std::string& scene, const std::string& png) {
  const std::string tmp = png + ".tmp" + std::to_string(::getpid()) + ".png";
  const std::string vars = "csv='" + csv + "'; scene='" + scene + "'; png='" + tmp + "'";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("--plot-dir: fork failed");
  if (pid == 0) {
    const char* argv[] = {SKY_REF_GNUPLOT, "-e", vars.c_str(), SKY_REF_PLOT_STRATEGIES, nullptr};
    ::execvp(argv[0], const_cast<char* const*>(argv));
    std::fprintf(stderr, "sky-ref strategies: cannot run %s (Debian: apt-get install gnuplot-nox)\n", SKY_REF_GNUPLOT);
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("--plot-dir: gnuplot failed for " + png);
  }
  std::filesystem::rename(tmp, png);
}

// The path-traced truths (minutes each) kept between runs: one tab-separated line per scene,
// scene, truth paths, truth, its SE, description, source; reused when all but the values match.
struct TruthCache {
  std::string path;
  bool lookup(StrategyScene& s, long paths) const {
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      std::string item;
      while (std::getline(ss, item, '\t')) c.push_back(item);
      if (c.size() != 6 || c[0] != s.name || c[1] != std::to_string(paths) || c[4] != s.description) continue;
      s.truth = std::stod(c[2]);
      s.truth_se = std::stod(c[3]);
      s.truth_source = c[5] + " (cached in " + path + ")";
      return true;
    }
    return false;
  }
  void store(const StrategyScene& s, long paths) const {
    std::ofstream f(path, std::ios::app);
    char v[64];
    std::snprintf(v, sizeof v, "%.17g\t%.17g", s.truth, s.truth_se);
    f << s.name << '\t' << paths << '\t' << v << '\t' << s.description << '\t' << s.truth_source << '\n';
    if (!f) throw std::runtime_error("--truth-cache: cannot append to " + path);
  }
};

}  // namespace

int runStrategiesCommand(int argc, char** argv) {
  ArgParser p("strategies",
              "[--scenes LIST] [--strategies LIST] [--levels N] [--max-seconds S] [--truth-paths N] "
              "[--cloud-scene FILE] [--truth-cache FILE] [--quick] [--no-transmittance] [--seed S] [--threads N] [--out FILE.csv] "
              "[--efficiency FILE.csv] [--storage FILE.csv] [--plot-dir DIR] [--quiet]",
              "Runs every participating-media strategy of the reference (free-flight sampling: uniform,\n"
              "analytic inversion, fixed and adaptive marching, delta tracking on a global majorant, a\n"
              "min-max grid, an adaptive kd-tree and the medium's native majorant; transmittance by ratio,\n"
              "residual ratio and track-length tracking; volumetric photon mapping with the beam radiance\n"
              "estimate, fixed and progressive; successive orders) on the comparison scenes (slab with a\n"
              "DISORT table value, earth from the ground and from orbit against the converged orders\n"
              "solver, the demo cloud against the reference cloud path tracer, and the same cloud's column\n"
              "as a grid and as a point set) at growing budgets (x4 per level). CSV: one row per run.\n"
              "Time is process CPU time (all threads). See docs/strategies.md.");
  std::string scene_list, strategy_list;
  for (const auto& s : kScenes) scene_list += (scene_list.empty() ? "" : ",") + s;
  p.option("--scenes", "LIST", "comma-separated scenes: " + scene_list, "all");
  p.option("--strategies", "LIST", "comma-separated strategy names (see docs/strategies.md; T-NAME: transmittance only)",
           "all");
  p.option("--levels", "N", "budget levels, [1, 8]", "4 (--quick: 2)");
  p.option("--max-seconds", "S", "CPU seconds per run before a strategy stops climbing, [0.1, 1e5]", "60");
  p.option("--truth-paths", "N", "paths of the cloud / grid / points truths, [1000, 1e9]", "2000000 (--quick: 100000)");
  p.option("--cloud-scene", "FILE", "scene file whose clouds the cloud scenes use", SKY_REF_DEMO_CLOUD_SCENE);
  p.option("--truth-cache", "FILE", "reuse the cloud / grid / points truths kept there (same scene and --truth-paths), "
           "append the ones computed");
  p.toggle("--quick", "small noise volumes, coarse column and orders grids, 2 levels: a smoke run");
  p.toggle("--no-transmittance", "skip the transmittance strategies");
  p.option("--seed", "S", "random seed, [0, 9e15]", "1");
  p.option("--threads", "N", "worker threads, [1, 256]", "all cores");
  p.option("--out", "FILE.csv", "rows (stdout if absent)");
  p.option("--efficiency", "FILE.csv", "each strategy's row at its largest budget with its efficiency");
  p.option("--storage", "FILE.csv", "storage comparison of the cloud column (grid, points, procedural)");
  p.option("--plot-dir", "DIR", "write DIR/strategies_SCENE.png (needs --out and gnuplot)");
  p.toggle("--quiet", "no progress lines on stderr");
  if (!p.parse(argc, argv)) return 0;

  const bool quick = p.has("--quick");
  const std::vector<std::string> scenes = p.has("--scenes") ? splitList("--scenes", p.text("--scenes"), kScenes) : kScenes;
  std::vector<std::string> allowed = radianceStrategyNames();
  for (const auto& t : transmittanceStrategyNames()) {
    if (std::find(allowed.begin(), allowed.end(), t) == allowed.end()) allowed.push_back(t);
    allowed.push_back("T-" + t);
  }
  SweepOptions so;
  if (p.has("--strategies")) so.only = splitList("--strategies", p.text("--strategies"), allowed);
  so.levels = static_cast<int>(p.integer("--levels", 1, 8, quick ? 2 : 4));
  so.max_seconds = p.number("--max-seconds", 0.1, 1e5, 60);
  so.transmittance = !p.has("--no-transmittance");
  so.seed = static_cast<std::uint64_t>(p.integer("--seed", 0, 9000000000000000L, 1));
  so.threads = static_cast<int>(p.integer("--threads", 1, 256, 0));
  so.progress = !p.has("--quiet");
  const long truth_paths = p.integer("--truth-paths", 1000, 1000000000L, quick ? 100000 : 2000000);
  for (const char* f : {"--out", "--efficiency", "--storage", "--truth-cache"})
    if (p.has(f)) checkDirectory(f, p.text(f), true);
  if (p.has("--plot-dir")) {
    if (!p.has("--out")) throw UsageError("--plot-dir needs --out (gnuplot reads the rows from that file)");
    checkDirectory("--plot-dir", p.text("--plot-dir"), false);
  }
  auto wants = [&](const std::string& s) { return std::find(scenes.begin(), scenes.end(), s) != scenes.end(); };

  // The cloud scenes from the scene file.
  CloudSceneSpec cs;
  const bool cloudy = wants("cloud") || wants("grid") || wants("points") || p.has("--storage");
  if (cloudy) {
    const std::string file = p.text("--cloud-scene", SKY_REF_DEMO_CLOUD_SCENE);
    sky::Scene scene;
    try {
      scene = sky::loadSceneFile(file);
      const Atmosphere atm = atmosphereFromScene(scene);
      cs.params = cloudParamsFromScene(scene, atm.bottom_radius_m);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--cloud-scene " + file + ": " + e.what());
    }
    cs.sun_zenith_deg = scene.sun.zenith_deg;
    cs.sun_azimuth_deg = scene.sun.azimuth_deg;
    cs.threads = so.threads;
    if (quick) {
      cs.volume_sizes = {32, 16, 32, 64};
      cs.grid_texel_m = 50;
      cs.point_spacing_m = 100;
    }
  }

  std::vector<StrategyScene> list;
  for (const std::string& name : scenes) {
    if (so.progress) std::fprintf(stderr, "[strategies] building scene %s\n", name.c_str());
    if (name == "slab") list.push_back(makeSlabScene());
    if (name == "earth-ground") list.push_back(makeEarthScene(false));
    if (name == "earth-orbit") list.push_back(makeEarthScene(true));
    const TruthCache cache{p.text("--truth-cache")};
    const bool cached = !cache.path.empty();
    if (name == "cloud") {
      list.push_back(makeCloudScene(cs));
      if (!cached || !cache.lookup(list.back(), truth_paths)) {
        computeCloudTruth(list.back(), cs, truth_paths, so.threads, so.progress);
        if (cached) cache.store(list.back(), truth_paths);
      }
    }
    if (name == "grid" || name == "points") {
      list.push_back(name == "grid" ? makeCloudGridScene(cs) : makeCloudPointsScene(cs));
      if (!cached || !cache.lookup(list.back(), truth_paths)) {
        computeSelfTruth(list.back(), truth_paths, so.threads, so.progress);
        if (cached) cache.store(list.back(), truth_paths);
      }
    }
  }
  std::vector<StrategyScene*> earth;
  for (StrategyScene& s : list)
    if (s.atmosphere) earth.push_back(&s);
  if (!earth.empty()) {
    if (so.progress) std::fprintf(stderr, "[strategies] earth truth: converged successive orders\n");
    OrdersOptions oo;
    oo.threads = so.threads;
    if (quick) oo.grid = {16, 32, 12, 13};
    computeOrdersTruth(earth, oo);
  }

  std::vector<StrategyRow> rows;
  for (const StrategyScene& s : list) {
    if (so.progress)
      std::fprintf(stderr, "[strategies] scene %s: %s\n[strategies]   truth %.9g +- %.2g (%s)\n", s.name.c_str(),
                   s.description.c_str(), s.truth, s.truth_se, s.truth_source.c_str());
    runStrategies(s, so, [&](const StrategyRow& r) { rows.push_back(r); });
  }
  std::string csv = strategyCsvHeader() + "\n";
  for (const StrategyRow& r : rows) csv += strategyCsvLine(r) + "\n";
  writeOutput(p.text("--out"), csv);
  const std::vector<StrategyRow> last = finalRows(rows);
  if (p.has("--efficiency")) {
    std::string e = strategyCsvHeader() + "\n";
    for (const StrategyRow& r : last) e += strategyCsvLine(r) + "\n";
    writeOutput(p.text("--efficiency"), e);
  }
  if (so.progress) {
    std::fprintf(stderr, "[strategies] efficiency 1 / (relative MSE x CPU s) at the largest budget:\n");
    for (const StrategyRow& r : last)
      std::fprintf(stderr, "[strategies]   %-12s %-13s %-26s %10.3g  (rmse %.2e rel, %.2f s)\n", r.scene.c_str(),
                   r.quantity.c_str(), r.strategy.c_str(), r.efficiency(),
                   r.truth != 0 ? r.rmse() / std::abs(r.truth) : r.rmse(), r.cpu_seconds);
  }
  if (p.has("--storage")) {
    const std::vector<StorageRow> sr = quick ? compareStorage(cs, {100, 50}, {200, 100}, 20000, 50, so.progress)
                                             : compareStorage(cs, {100, 50, 25}, {100, 50, 35}, 200000, 400, so.progress);
    std::string t = storageCsvHeader() + "\n";
    for (const StorageRow& r : sr) t += storageCsvLine(r) + "\n";
    writeOutput(p.text("--storage"), t);
  }
  if (p.has("--plot-dir"))
    for (const StrategyScene& s : list)
      plotScene(std::filesystem::absolute(p.text("--out")).string(), s.name,
                (std::filesystem::path(p.text("--plot-dir")) / ("strategies_" + s.name + ".png")).string());
  return 0;
}

}  // namespace sky::ref::tools
