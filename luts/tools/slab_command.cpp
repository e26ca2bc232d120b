// sky-ref slab --tau T --albedo W --phase iso|rayleigh|hg|cs [--g G] --mu0 M [--samples N]
//              [--seed S] [--mu LIST] [--max-orders N] [--threads N] [--out FILE]
// Path-traced homogeneous slab (tau = inf: semi-infinite) lit by a collimated beam; prints CSV
// "quantity,value,std_error": reflectance, diffuse_transmittance, direct_transmittance (fractions
// of the incident flux mu0 F) and, for each mu in LIST, reflected_intensity(mu) and
// transmitted_intensity(mu) = I / (mu0 F) in sr^-1, azimuthally averaged.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "reference/slab_path_tracer.h"

namespace sky::ref::tools {

std::unique_ptr<ArgParser> makeSlabFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref slab",
              "--tau T --albedo W --phase iso|rayleigh|hg|cs [--g G] --mu0 M [--samples N] [--seed S] [--mu LIST]\n"
              "       [--max-orders N] [--threads N] [--out FILE]",
              "Path-traced homogeneous slab (tau = inf: semi-infinite) lit by a collimated beam. Prints CSV\n"
              "quantity,value,std_error: reflectance, diffuse and direct transmittance (fractions of the\n"
              "incident flux mu0 F) and, for each mu of --mu, the azimuthally averaged reflected and\n"
              "transmitted intensities I / (mu0 F) in sr^-1.");
  p->addNumber("--tau", "T", {0, INFINITY}, "optical thickness, >= 0 or inf (semi-infinite)");
  p->addNumber("--albedo", "W", {0, 1}, "single-scattering albedo, [0, 1]");
  p->addChoice("--phase", {"iso", "rayleigh", "hg", "cs"}, "phase function");
  p->addNumber("--g", "G", {-0.999999, 0.999999}, "asymmetry for hg and cs, (-1, 1)");
  p->addNumber("--mu0", "M", {1e-6, 1}, "cosine of the incidence angle, (0, 1]");
  p->addInteger("--samples", "N", 1, 1000000000000000LL, "paths, [1, 1e15]", "1000000");
  p->addInteger("--seed", "S", 0, 9000000000000000LL, "random seed, [0, 9e15]", "1");
  p->addNumbers("--mu", "LIST", {1e-6, 1}, "comma-separated cosines of the outgoing directions, (0, 1]");
  p->addInteger("--max-orders", "N", 1, 1000000000, "scattering orders at most, [1, 1e9]", "no limit");
  p->addInteger("--threads", "N", 1, 256, "worker threads, [1, 256]", "all cores");
  p->addOutput("--out", "FILE", {}, "write the CSV to FILE (through a temporary file renamed into place; - for stdout)",
              true);
  return p;
}

int runSlabCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeSlabFlags();
  ArgParser& p = *parser;
  if (!p.parse(argc, argv)) return 0;
  for (const char* f : {"--tau", "--albedo", "--mu0", "--phase"}) {
    if (!p.has(f)) throw UsageError(std::string(f) + " is required (see --help)");
  }
  const std::string phase_name = p.text("--phase");
  if ((phase_name == "hg" || phase_name == "cs") && !p.has("--g")) {
    throw UsageError("--g is required for --phase " + phase_name + " (in (-1, 1))");
  }
  if (phase_name != "hg" && phase_name != "cs" && p.has("--g")) {
    throw UsageError("--g applies to --phase hg and cs only (got --phase " + phase_name + ")");
  }
  p.checkOutputs();

  SlabProblem problem;
  SlabOptions options;
  problem.tau = p.number("--tau", 0);
  problem.albedo = p.number("--albedo", 0);
  problem.mu0 = p.number("--mu0", 1);
  problem.mu_out = p.numbers("--mu", problem.mu_out);
  options.samples = p.integer("--samples", 1000000);
  options.seed = static_cast<std::uint64_t>(p.integer("--seed", static_cast<long long>(options.seed)));
  options.max_orders = static_cast<int>(p.integer("--max-orders", options.max_orders));
  options.threads = static_cast<int>(p.integer("--threads", options.threads));
  if (phase_name == "iso") {
    problem.phase.kind = PhaseFunction::Kind::Uniform;
  } else if (phase_name == "rayleigh") {
    problem.phase.kind = PhaseFunction::Kind::Rayleigh;
  } else {
    problem.phase.kind =
        phase_name == "hg" ? PhaseFunction::Kind::HenyeyGreenstein : PhaseFunction::Kind::CornetteShanks;
    problem.phase.g = p.number("--g", 0);
  }
  options.progress = options.samples >= 2000000;

  const SlabEstimate e = pathTraceSlab(problem, options);
  std::ostringstream csv;
  csv.precision(9);
  csv << "quantity,value,std_error\n";
  csv << "reflectance," << e.reflectance << ',' << e.reflectance_se << '\n';
  csv << "diffuse_transmittance," << e.diffuse_transmittance << ',' << e.diffuse_transmittance_se << '\n';
  csv << "direct_transmittance," << e.direct_transmittance << ',' << e.direct_transmittance_se << '\n';
  for (size_t k = 0; k < problem.mu_out.size(); ++k) {
    csv << "reflected_intensity(mu=" << problem.mu_out[k] << ")," << e.reflected_intensity[k] << ','
        << e.reflected_intensity_se[k] << '\n';
    if (std::isfinite(problem.tau))
      csv << "transmitted_intensity(mu=" << problem.mu_out[k] << ")," << e.transmitted_intensity[k] << ','
          << e.transmitted_intensity_se[k] << '\n';
  }
  csv << "paths," << e.paths << ",0\n";
  writeOutput("--out", p.text("--out"), csv.str());
  return 0;
}

}  // namespace sky::ref::tools
