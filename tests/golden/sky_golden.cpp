// sky-golden: the golden-image suite's tool (tests/golden/golden.json).
//   check        renders cases and compares them with their goldens (exit 1 when one differs,
//                the difference image, heat map and side-by-side written under --artifacts)
//   update       re-renders cases, prints how far each moved from its old golden, checks each
//                against the CPU reference and its acceptance bound, and only then writes the
//                goldens and their manifest entries
//   mutations    perturbs one physical input at a time by its test amount and fails unless the
//                comparison flags every perturbed render
//   sensitivity  the smallest perturbation each case detects (bisection in log amount)
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden_compare.h"
#include "golden_mutation.h"
#include "golden_reference.h"
#include "golden_render.h"
#include "golden_set.h"
#include "sky/context.h"
#include "sky/model/output_file.h"

namespace sky::golden {
namespace {

struct Options {
  std::string set_dir, backend = "egl", artifacts = "golden-failures", out;
  std::vector<std::string> scenes;
  int steps = 10;
};

std::vector<const GoldenCase*> selected(const GoldenSet& set, const Options& o) {
  std::vector<const GoldenCase*> out;
  if (o.scenes.empty()) {
    for (const GoldenCase& c : set.cases) out.push_back(&c);
  } else {
    for (const std::string& n : o.scenes) out.push_back(&set.find(n));
  }
  return out;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string describe(const Comparison& c) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu of %zu pixels above threshold (%zu above hard max), max rel %.3g at (%d, %d), rel RMSE %.3g",
                c.above_threshold, c.pixels, c.above_hard_max, c.max_relative, c.worst_x, c.worst_y,
                c.rmse_relative);
  return buf;
}

// --- manifest ---------------------------------------------------------------------------------

std::string manifestPath(const GoldenSet& set) { return set.dir + "/manifest.json"; }

nlohmann::json readManifest(const GoldenSet& set) {
  std::ifstream in(manifestPath(set));
  if (!in) return {{"about", "Per backend and scene: when each golden was accepted, at which commit, its storage scale and its error against the CPU reference at that moment (sky-golden update writes it; tests/golden/golden_reference.h defines the metrics)."},
                   {"backends", nlohmann::json::object()}};
  return nlohmann::json::parse(in);
}

// Complete or not at all (sky/model/output_file.h).
void writeManifest(const GoldenSet& set, const nlohmann::json& m) {
  model::writeOutputFile("manifest", manifestPath(set), m.dump(2) + "\n");
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string gitCommit(const std::string& dir) {
  const std::string cmd = "git -C '" + dir + "' rev-parse --short HEAD 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return "unknown";
  char buf[64] = {0};
  if (!std::fgets(buf, sizeof buf, p.get())) return "unknown";
  std::string s(buf);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

// The case's acceptance bound (golden.json "accept"): each named metric of the reference error
// must be at or below its bound. Returns the violations, empty when accepted.
std::string acceptanceViolations(const GoldenCase& c, const nlohmann::json& error) {
  std::string out;
  for (const auto& [metric, bound] : c.accept.items()) {
    if (metric == "reason") continue;
    if (!error.contains(metric)) {
      out += " " + metric + " missing from the reference error;";
    } else if (error[metric].get<double>() > bound.get<double>()) {
      out += " " + metric + " " + std::to_string(error[metric].get<double>()) + " > " +
             std::to_string(bound.get<double>()) + ";";
    }
  }
  return out;
}

// --- commands ----------------------------------------------------------------------------------

int check(const GoldenSet& set, const Options& o, Context& ctx) {
  const nlohmann::json manifest = readManifest(set);
  int failures = 0;
  for (const GoldenCase* c : selected(set, o)) {
    const std::string exr = goldenPath(set, o.backend, c->name, ".exr");
    if (!std::filesystem::exists(exr)) {
      std::cout << c->name << ": FAIL, no golden " << exr << " (sky-golden update --backend " << o.backend
                << " --scene " << c->name << ")\n";
      ++failures;
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const GoldenFrame f = renderGolden(ctx, *c);
    const double render_s = seconds(t0);
    const GoldenImage g = readGolden(exr);
    const Comparison cmp = compareToGolden(f.radiance, g, c->tolerance);
    std::cout << c->name << ": " << (cmp.pass ? "pass" : "FAIL") << ", " << describe(cmp) << "; render "
              << render_s << " s\n";
    const auto entry = manifest["backends"][o.backend].find(c->name);
    if (entry != manifest["backends"][o.backend].end() && entry->contains("reference")) {
      std::cout << "  accepted " << (*entry)["accepted_utc"].get<std::string>() << " at "
                << (*entry)["commit"].get<std::string>() << ", reference " << (*entry)["reference"].dump() << "\n";
    }
    if (!cmp.pass) {
      ++failures;
      std::cout << "  tolerance: threshold " << c->tolerance.threshold << ", fraction " << c->tolerance.fraction
                << ", hard max " << c->tolerance.hard_max << " (" << c->tolerance.reason << ")\n  wrote "
                << writeFailureArtifacts(o.artifacts + "/" + o.backend, c->name, f.tonemapped,
                                         goldenPath(set, o.backend, c->name, ".png"), f.radiance, g)
                << "\n";
    }
  }
  return failures ? 1 : 0;
}

int update(const GoldenSet& set, const Options& o, Context& ctx) {
  nlohmann::json manifest = readManifest(set);
  const std::string commit = gitCommit(set.dir);
  int refused = 0;
  prefillSkyReference(selected(set, o));
  for (const GoldenCase* c : selected(set, o)) {
    const auto t0 = std::chrono::steady_clock::now();
    const GoldenFrame f = renderGolden(ctx, *c);
    const double render_s = seconds(t0);
    const std::string exr = goldenPath(set, o.backend, c->name, ".exr");
    std::string moved = "new";
    if (std::filesystem::exists(exr)) {
      const GoldenImage old = readGolden(exr);
      moved = "moved from the old golden: " + describe(compareToGolden(f.radiance, old, c->tolerance));
    }
    const auto t1 = std::chrono::steady_clock::now();
    const nlohmann::json error = referenceError(*c, f);
    const double reference_s = seconds(t1);
    std::cout << c->name << ": " << moved << "\n  reference (" << reference_s << " s): " << error.dump() << std::endl;
    const std::string violations = acceptanceViolations(*c, error);
    if (!violations.empty()) {
      std::cout << "  REFUSED, outside the acceptance bound:" << violations << " ("
                << c->accept.value("reason", std::string()) << ")\n";
      ++refused;
      continue;
    }
    const GoldenImage g = writeGolden(exr, goldenPath(set, o.backend, c->name, ".png"), f.radiance, f.tonemapped);
    manifest["backends"][o.backend][c->name] = {{"accepted_utc", utcNow()}, {"commit", commit},
                                                {"scale", g.scale}, {"render_s", render_s},
                                                {"reference", error}};
    writeManifest(set, manifest);
    std::cout << "  accepted: " << exr << std::endl;
  }
  return refused ? 1 : 0;
}

bool detects(Context& ctx, const GoldenCase& c, const GoldenImage& g, Perturbation p, double amount, Comparison* out) {
  const std::optional<Perturbed> m = perturb(c, p, amount);
  const GoldenFrame f = renderGolden(ctx, m->c, m->atmosphere ? &*m->atmosphere : nullptr);
  *out = compareToGolden(f.radiance, g, c.tolerance);
  return !out->pass;
}

int mutations(const GoldenSet& set, const Options& o, Context& ctx) {
  int missed = 0;
  for (const GoldenCase* c : selected(set, o)) {
    const GoldenImage g = readGolden(goldenPath(set, o.backend, c->name, ".exr"));
    for (const PerturbationInfo& p : perturbations()) {
      if (!perturb(*c, p.kind, p.test_amount)) continue;
      if (c->mutations_not_flagged.contains(p.name)) {
        std::cout << c->name << " " << p.name << ": not expected to be flagged ("
                  << c->mutations_not_flagged[p.name].get<std::string>() << ")" << std::endl;
        continue;
      }
      Comparison cmp;
      const bool flagged = detects(ctx, *c, g, p.kind, p.test_amount, &cmp);
      std::cout << c->name << " " << p.name << " " << p.test_amount << ": " << (flagged ? "flagged" : "MISSED")
                << ", " << describe(cmp) << std::endl;
      missed += flagged ? 0 : 1;
    }
  }
  std::cout << (missed ? std::to_string(missed) + " perturbations missed\n" : "every perturbation flagged\n");
  return missed ? 1 : 0;
}

int sensitivity(const GoldenSet& set, const Options& o, Context& ctx) {
  nlohmann::json table = nlohmann::json::array();
  std::cout << "| scene |";
  for (const PerturbationInfo& p : perturbations()) std::cout << " " << p.name << " |";
  std::cout << "\n|---|";
  for (size_t i = 0; i < perturbations().size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const GoldenCase* c : selected(set, o)) {
    const GoldenImage g = readGolden(goldenPath(set, o.backend, c->name, ".exr"));
    nlohmann::json row = {{"scene", c->name}};
    std::cout << "| " << c->name << " |";
    for (const PerturbationInfo& p : perturbations()) {
      std::string cell;
      Comparison cmp;
      if (!perturb(*c, p.kind, p.lo)) {
        cell = "n/a";
        row[p.name] = nullptr;
      } else if (p.lo == p.hi) {
        const bool d = detects(ctx, *c, g, p.kind, p.lo, &cmp);
        cell = d ? "flagged" : "missed";
        row[p.name] = d;
      } else if (!detects(ctx, *c, g, p.kind, p.hi, &cmp)) {
        cell = "> " + std::to_string(p.hi);
        row[p.name] = {{"above", p.hi}};
      } else {
        // Smallest detected amount, assuming detection grows with the amount: bisection in log.
        double lo = p.lo, hi = p.hi;
        if (detects(ctx, *c, g, p.kind, lo, &cmp)) hi = lo;
        for (int i = 0; i < o.steps && hi > lo; ++i) {
          const double mid = std::sqrt(lo * hi);
          (detects(ctx, *c, g, p.kind, mid, &cmp) ? hi : lo) = mid;
        }
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2g", hi);
        cell = buf;
        row[p.name] = {{"smallest_detected", hi}, {"largest_missed", lo == p.lo && hi == p.lo ? 0.0 : lo}};
      }
      std::cout << " " << cell << " |" << std::flush;
    }
    std::cout << "\n";
    table.push_back(row);
  }
  if (!o.out.empty()) {
    model::writeOutputFile("--out", o.out,
                           nlohmann::json{{"backend", o.backend}, {"commit", gitCommit(set.dir)}, {"utc", utcNow()},
                                          {"bisection_steps", o.steps}, {"rows", table}}
                                   .dump(2) +
                               "\n");
  }
  return 0;
}

}  // namespace
}  // namespace sky::golden

int main(int argc, char** argv) {
  using namespace sky::golden;
  CLI::App app{"sky-golden: the golden-image suite (tests/golden/golden.json)"};
  app.require_subcommand(1);
  Options o;
  const auto common = [&](CLI::App* sub) {
    sub->add_option("--set", o.set_dir, "the golden set's directory (tests/golden)")->required()->check(CLI::ExistingDirectory);
    sub->add_option("--backend", o.backend, "offscreen GL backend")->check(CLI::IsMember({"egl", "osmesa"}));
    sub->add_option("--scene", o.scenes, "only these cases (repeatable; default all)");
  };
  CLI::App* check_cmd = app.add_subcommand("check", "render and compare with the goldens");
  common(check_cmd);
  check_cmd->add_option("--artifacts", o.artifacts, "where failures' diff, heat map and side-by-side go");
  CLI::App* update_cmd = app.add_subcommand("update", "re-render, check against the reference, accept");
  common(update_cmd);
  CLI::App* mutations_cmd = app.add_subcommand("mutations", "prove each perturbation is flagged");
  common(mutations_cmd);
  CLI::App* sensitivity_cmd = app.add_subcommand("sensitivity", "smallest detected perturbation per case");
  common(sensitivity_cmd);
  sensitivity_cmd->add_option("--steps", o.steps, "bisection steps")->check(CLI::Range(1, 30));
  sensitivity_cmd->add_option("--out", o.out, "also write the table as JSON here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const GoldenSet set = loadGoldenSet(o.set_dir);
    if (!o.scenes.empty()) selected(set, o);  // unknown names fail before a context is made
    if (!o.out.empty()) sky::model::checkOutputPath("--out", o.out);  // before the hour-long search
    const std::unique_ptr<sky::Context> ctx = sky::createOffscreenContext(sky::parseBackend(o.backend));
    if (*check_cmd) return check(set, o, *ctx);
    if (*update_cmd) return update(set, o, *ctx);
    if (*mutations_cmd) return mutations(set, o, *ctx);
    return sensitivity(set, o, *ctx);
  } catch (const std::invalid_argument& e) {
    std::cerr << "sky-golden: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sky-golden: error: " << e.what() << "\n";
    return 1;
  }
}
