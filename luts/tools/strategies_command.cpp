// sky-ref strategies: every participating-media strategy of the reference on the comparison
// scenes (luts/reference/strategy_scenes.h), at growing budgets: CSV rows (scene, quantity,
// strategy, budget, CPU time, estimate, standard error, error against the truth, memory, ...),
// the efficiency 1 / (relative MSE x time) of each strategy at its largest budget, the storage
// comparison of the cloud column, and a log-log plot of error against time per scene
// (tests/bench/plot_strategies.gp). Progress on stderr. docs/strategies.md holds the results.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "args.h"
#include "commands.h"
#include "common_flags.h"
#include "reference/cloud_scene.h"
#include "reference/strategy_runner.h"
#include "reference/strategy_storage.h"
#include "sky/model/embedded_file.h"
#include "sky/model/json_text.h"
#include "sky/model/output_file.h"
#include "sky/scene.h"

namespace sky::ref {
// demo/scenes/clouds.json and tests/bench/plot_strategies.gp (luts/CMakeLists.txt).
std::span<const sky::model::EmbeddedFile> embeddedStrategyFiles();
}  // namespace sky::ref

namespace sky::ref::tools {

namespace {

using namespace sky::ref::strategy;

const std::vector<std::string> kScenes{"slab", "earth-ground", "earth-orbit", "cloud", "grid", "points"};

// A comma-separated list of names, each one of `allowed`, no empty item (the parser's list rule).
std::vector<std::string> splitList(const std::string& flag, const std::string& text,
                                   const std::vector<std::string>& allowed) {
  std::string names;
  for (const auto& a : allowed) names += (names.empty() ? "" : "|") + a;
  const std::string rule = flag + " must be a comma-separated list of " + names + " without empty items";
  std::vector<std::string> out;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.empty()) throw UsageError(rule + " (got '" + model::printableKey(text) + "')");
    if (std::find(allowed.begin(), allowed.end(), item) == allowed.end())
      throw UsageError(rule + " (got unknown name '" + model::printableKey(item) + "')");
    out.push_back(item);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

// gnuplot gets the paths inside single quotes (plotScene).
void refuseQuote(const std::string& flag, const std::string& path) {
  if (path.find('\'') != std::string::npos) throw UsageError(flag + " " + path + ": must not contain a quote (gnuplot reads it)");
}

// gnuplot writes the PNG into the output's locked temporary (sky/model/output_file.h), which is
// then renamed onto DIR/strategies_SCENE.png. The script (tests/bench/plot_strategies.gp,
// compiled in) goes to gnuplot's standard input, read as the file /dev/stdin (as "-" gnuplot
// would read it line by line, interactively, and refuse its multi-line blocks).
void plotScene(const std::string& csv, const std::string& scene, const std::string& png) {
  sky::model::OutputFile out("--plot-dir", png);
  refuseQuote("--plot-dir", out.tempPath());
  const std::string vars = "csv='" + csv + "'; scene='" + scene + "'; png='" + out.tempPath() + "'";
  const std::string_view script = *sky::model::findEmbedded(embeddedStrategyFiles(), "tests/bench/plot_strategies.gp");
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("--plot-dir: pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("--plot-dir: fork failed");
  if (pid == 0) {
    ::dup2(fds[0], STDIN_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    const char* argv[] = {SKY_REF_GNUPLOT, "-e", vars.c_str(), "/dev/stdin", nullptr};
    ::execvp(argv[0], const_cast<char* const*>(argv));
    std::fprintf(stderr, "sky-ref strategies: cannot run %s (Debian: apt-get install gnuplot-nox)\n", SKY_REF_GNUPLOT);
    ::_exit(127);
  }
  ::close(fds[0]);
  // A gnuplot that exits early must give a failed write, not a SIGPIPE that ends sky-ref.
  const auto previous_sigpipe = std::signal(SIGPIPE, SIG_IGN);
  bool written = true;
  for (size_t done = 0; done < script.size();) {
    const ssize_t n = ::write(fds[1], script.data() + done, script.size() - done);
    if (n <= 0) {
      written = false;  // gnuplot exited early; its status says why
      break;
    }
    done += static_cast<size_t>(n);
  }
  ::close(fds[1]);
  std::signal(SIGPIPE, previous_sigpipe);
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !written)
    throw std::runtime_error("--plot-dir: gnuplot failed for " + png);
  out.commit();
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
  // Appends by rewriting the whole file through sky/model/output_file.h (never a half line).
  void store(const StrategyScene& s, long paths) const {
    std::string text;
    {
      std::ifstream f(path);
      std::stringstream all;
      all << f.rdbuf();
      text = all.str();
    }
    if (!text.empty() && text.back() != '\n') text += '\n';
    char v[64];
    std::snprintf(v, sizeof v, "%.17g\t%.17g", s.truth, s.truth_se);
    text += s.name + '\t' + std::to_string(paths) + '\t' + v + '\t' + s.description + '\t' + s.truth_source + '\n';
    sky::model::writeOutputFile("--truth-cache", path, text);
  }
};

}  // namespace

int runStrategiesCommand(int argc, char** argv) {
  ArgParser p("sky-ref strategies",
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
  std::string scene_list;
  for (const auto& s : kScenes) scene_list += (scene_list.empty() ? "" : ",") + s;
  p.addText("--scenes", "LIST", "comma-separated scenes: " + scene_list, "all");
  p.addText("--strategies", "LIST", "comma-separated strategy names (see docs/strategies.md; T-NAME: transmittance only)",
            "all");
  p.addInteger("--levels", "N", 1, 8, "budget levels, [1, 8]", "4 (--quick: 2)");
  p.addNumber("--max-seconds", "S", {0.1, 1e5}, "CPU seconds per run before a strategy stops climbing, [0.1, 1e5]", "60");
  p.addInteger("--truth-paths", "N", 1000, 1000000000LL, "paths of the cloud / grid / points truths, [1000, 1e9]",
               "2000000 (--quick: 100000)");
  p.addText("--cloud-scene", "FILE", "scene file whose clouds the cloud scenes use", "demo/scenes/clouds.json, compiled in");
  p.addText("--truth-cache", "FILE.tsv",
            "reuse the cloud / grid / points truths kept there (same scene and --truth-paths), add the ones computed");
  p.addToggle("--quick", "small noise volumes, coarse column and orders grids, 2 levels: a smoke run");
  p.addToggle("--no-transmittance", "skip the transmittance strategies");
  p.addInteger("--seed", "S", 0, 9000000000000000LL, "random seed, [0, 9e15]", "1");
  p.addInteger("--threads", "N", 1, 256, "worker threads, [1, 256]", "all cores");
  p.addOutput("--out", "FILE.csv", {".csv"}, "rows (stdout if absent or -)", true);
  p.addOutput("--efficiency", "FILE.csv", {".csv"}, "each strategy's row at its largest budget with its efficiency");
  p.addOutput("--storage", "FILE.csv", {".csv"}, "storage comparison of the cloud column (grid, points, procedural)");
  p.addText("--plot-dir", "DIR", "write DIR/strategies_SCENE.png (needs --out FILE.csv and gnuplot)");
  p.addToggle("--quiet", "no progress lines on stderr");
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
  so.levels = static_cast<int>(p.integer("--levels", quick ? 2 : 4));
  so.max_seconds = p.number("--max-seconds", 60);
  so.transmittance = !p.has("--no-transmittance");
  so.seed = static_cast<std::uint64_t>(p.integer("--seed", 1));
  so.threads = static_cast<int>(p.integer("--threads", 0));
  so.progress = !p.has("--quiet");
  const long truth_paths = static_cast<long>(p.integer("--truth-paths", quick ? 100000 : 2000000));
  std::vector<std::pair<std::string, std::string>> derived;
  if (p.has("--truth-cache")) derived.emplace_back("--truth-cache", p.text("--truth-cache"));
  if (p.has("--plot-dir")) {
    const std::string out = p.text("--out");
    if (out.empty() || out == "-") throw UsageError("--plot-dir needs --out FILE.csv (gnuplot reads the rows from that file)");
    refuseQuote("--out", std::filesystem::absolute(out).string());
    const std::filesystem::path dir = p.text("--plot-dir");
    if (!std::filesystem::is_directory(dir)) throw UsageError("--plot-dir " + dir.string() + ": not a directory");
    for (const std::string& s : scenes) derived.emplace_back("--plot-dir", (dir / ("strategies_" + s + ".png")).string());
  }
  p.checkOutputs(derived);  // before minutes of truths and sweeps
  auto wants = [&](const std::string& s) { return std::find(scenes.begin(), scenes.end(), s) != scenes.end(); };

  // The cloud scenes from the scene file.
  CloudSceneSpec cs;
  const bool cloudy = wants("cloud") || wants("grid") || wants("points") || p.has("--storage");
  if (cloudy) {
    // A given file must be readable as --cloud-scene (the scene reader would name it --scene);
    // then the reader's messages name the file and the field. Without the flag: the demo's
    // clouds.json as compiled in.
    const std::string file = p.has("--cloud-scene") ? p.text("--cloud-scene") : "demo/scenes/clouds.json (compiled in)";
    sky::Scene scene;
    if (p.has("--cloud-scene")) {
      sky::model::readInputFile("--cloud-scene", file);
      scene = sky::loadSceneFile(file);
    } else {
      scene = sky::sceneFromJson(std::string(*sky::model::findEmbedded(embeddedStrategyFiles(), "demo/scenes/clouds.json")), file);
    }
    try {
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
  writeOutput("--out", p.text("--out"), csv);
  const std::vector<StrategyRow> last = finalRows(rows);
  if (p.has("--efficiency")) {
    std::string e = strategyCsvHeader() + "\n";
    for (const StrategyRow& r : last) e += strategyCsvLine(r) + "\n";
    writeOutput("--efficiency", p.text("--efficiency"), e);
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
    writeOutput("--storage", p.text("--storage"), t);
  }
  if (p.has("--plot-dir"))
    for (const StrategyScene& s : list)
      plotScene(std::filesystem::absolute(p.text("--out")).string(), s.name,
                (std::filesystem::path(p.text("--plot-dir")) / ("strategies_" + s.name + ".png")).string());
  return 0;
}

}  // namespace sky::ref::tools
