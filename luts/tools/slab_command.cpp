// sky-ref slab --tau T --albedo W --phase iso|rayleigh|hg|cs [--g G] --mu0 M [--samples N]
//              [--seed S] [--mu LIST] [--max-orders N] [--threads N] [--out FILE]
// Path-traced homogeneous slab (tau = inf: semi-infinite) lit by a collimated beam; prints CSV
// "quantity,value,std_error": reflectance, diffuse_transmittance, direct_transmittance (fractions
// of the incident flux mu0 F) and, for each mu in LIST, reflected_intensity(mu) and
// transmitted_intensity(mu) = I / (mu0 F) in sr^-1, azimuthally averaged.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "reference/slab_path_tracer.h"

namespace sky::ref::tools {
namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parseNumber(const std::string& flag, const std::string& text) {
  if (text == "inf" || text == "infinity") return std::numeric_limits<double>::infinity();
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty())
    throw UsageError(flag + " expects a number, got '" + text + "'");
  return v;
}

long parseCount(const std::string& flag, const std::string& text) {
  const double v = parseNumber(flag, text);
  if (!(v >= 1 && v <= 1e15 && v == std::floor(v)))
    throw UsageError(flag + " must be a whole number >= 1, got '" + text + "'");
  return static_cast<long>(v);
}

std::vector<double> parseList(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parseNumber(flag, item));
  if (out.empty()) throw UsageError(flag + " expects a comma-separated list");
  return out;
}

const char* kUsage =
    "usage: sky-ref slab --tau T --albedo W --phase iso|rayleigh|hg|cs [--g G] --mu0 M\n"
    "                    [--samples N] [--seed S] [--mu LIST] [--max-orders N] [--threads N]\n"
    "                    [--out FILE]\n"
    "  T >= 0 or inf (semi-infinite), W in [0,1], G in (-1,1) for hg/cs, M in (0,1],\n"
    "  LIST: comma-separated cosines in (0,1]. Output: CSV quantity,value,std_error.\n";

}  // namespace

int runSlabCommand(int argc, char** argv) {
  try {
    SlabProblem problem;
    SlabOptions options;
    options.samples = 1000000;
    std::string out_path, phase_name;
    bool have_tau = false, have_albedo = false, have_mu0 = false, have_g = false;
    double g = 0;
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--help" || flag == "-h") {
        std::cout << kUsage;
        return 0;
      }
      if (i + 1 >= argc) throw UsageError(flag + " needs a value");
      const std::string value = argv[++i];
      if (flag == "--tau") {
        problem.tau = parseNumber(flag, value);
        have_tau = true;
      } else if (flag == "--albedo") {
        problem.albedo = parseNumber(flag, value);
        have_albedo = true;
      } else if (flag == "--phase") {
        phase_name = value;
      } else if (flag == "--g") {
        g = parseNumber(flag, value);
        have_g = true;
      } else if (flag == "--mu0") {
        problem.mu0 = parseNumber(flag, value);
        have_mu0 = true;
      } else if (flag == "--samples") {
        options.samples = parseCount(flag, value);
      } else if (flag == "--seed") {
        const double s = parseNumber(flag, value);
        if (!(s >= 0 && s == std::floor(s) && s < 1.8e19))
          throw UsageError("--seed must be a whole number >= 0, got '" + value + "'");
        options.seed = static_cast<std::uint64_t>(std::stoull(value));
      } else if (flag == "--mu") {
        problem.mu_out = parseList(flag, value);
      } else if (flag == "--max-orders") {
        options.max_orders = static_cast<int>(parseCount(flag, value));
      } else if (flag == "--threads") {
        options.threads = static_cast<int>(parseCount(flag, value));
      } else if (flag == "--out") {
        out_path = value;
      } else {
        throw UsageError("unknown flag " + flag);
      }
    }
    if (!have_tau) throw UsageError("--tau is required");
    if (!have_albedo) throw UsageError("--albedo is required");
    if (!have_mu0) throw UsageError("--mu0 is required");
    if (phase_name.empty()) throw UsageError("--phase is required (iso|rayleigh|hg|cs)");
    if (!(problem.tau >= 0)) throw UsageError("--tau must be >= 0 (or inf)");
    if (!(problem.albedo >= 0 && problem.albedo <= 1))
      throw UsageError("--albedo must be in [0, 1]");
    if (!(problem.mu0 > 0 && problem.mu0 <= 1)) throw UsageError("--mu0 must be in (0, 1]");
    for (double m : problem.mu_out)
      if (!(m > 0 && m <= 1)) throw UsageError("--mu values must be in (0, 1]");
    if (phase_name == "iso") {
      problem.phase.kind = PhaseFunction::Kind::Uniform;
    } else if (phase_name == "rayleigh") {
      problem.phase.kind = PhaseFunction::Kind::Rayleigh;
    } else if (phase_name == "hg" || phase_name == "cs") {
      problem.phase.kind = phase_name == "hg" ? PhaseFunction::Kind::HenyeyGreenstein
                                              : PhaseFunction::Kind::CornetteShanks;
      if (!have_g) throw UsageError("--g is required for --phase " + phase_name);
      if (!(g > -1 && g < 1)) throw UsageError("--g must be in (-1, 1)");
      problem.phase.g = g;
    } else {
      throw UsageError("--phase must be one of iso|rayleigh|hg|cs, got '" + phase_name + "'");
    }
    options.progress = options.samples >= 2000000;

    const SlabEstimate e = pathTraceSlab(problem, options);
    std::ostringstream csv;
    csv.precision(9);
    csv << "quantity,value,std_error\n";
    csv << "reflectance," << e.reflectance << ',' << e.reflectance_se << '\n';
    csv << "diffuse_transmittance," << e.diffuse_transmittance << ','
        << e.diffuse_transmittance_se << '\n';
    csv << "direct_transmittance," << e.direct_transmittance << ',' << e.direct_transmittance_se
        << '\n';
    for (size_t k = 0; k < problem.mu_out.size(); ++k) {
      csv << "reflected_intensity(mu=" << problem.mu_out[k] << ")," << e.reflected_intensity[k]
          << ',' << e.reflected_intensity_se[k] << '\n';
      if (std::isfinite(problem.tau))
        csv << "transmitted_intensity(mu=" << problem.mu_out[k] << "),"
            << e.transmitted_intensity[k] << ',' << e.transmitted_intensity_se[k] << '\n';
    }
    csv << "paths," << e.paths << ",0\n";
    if (out_path.empty()) {
      std::cout << csv.str();
    } else {
      std::ofstream f(out_path);
      if (!f) throw std::runtime_error("cannot write " + out_path);
      f << csv.str();
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "sky-ref slab: " << e.what() << '\n' << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sky-ref slab: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace sky::ref::tools
