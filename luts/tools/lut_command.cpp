// sky-ref lut: bake a runtime LUT of the GPU pipeline at its texel centres (the parameterizations
// of shaders/atmosphere/lut_mapping.glsl, compiled in C++ through reference/lut_mapping.h) into a
// float EXR, one channel per wavelength; `sky-ref lut all` bakes every LUT of an atmosphere into a
// directory, sharing one orders-solver precomputation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "reference/irradiance_lut.h"
#include "reference/lut_file.h"
#include "reference/multiple_scattering_lut.h"
#include "reference/scattering_orders.h"
#include "reference/sky_view_lut.h"
#include "reference/transmittance_lut.h"

namespace sky::ref::tools {

namespace {

const std::vector<std::string> kNames = {"transmittance", "multiple_scattering", "irradiance", "sky_view"};

// Default sizes: the engine's default quality (sky/scene.h AtmosphereQuality).
struct LutSize {
  int width, height;
};
LutSize defaultSize(const std::string& name) {
  if (name == "transmittance") return {256, 64};
  if (name == "multiple_scattering") return {32, 32};
  if (name == "irradiance") return {64, 16};
  return {192, 108};
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

struct Job {
  const ArgParser& p;
  Atmosphere atm;
  std::unique_ptr<ScatteringOrdersSolver> solver;  // built on first need, shared by the bakes
  bool quiet = false;

  const ScatteringOrdersSolver& orders() {
    if (!solver) {
      OrdersOptions o = ordersFromFlags(p);
      solver = std::make_unique<ScatteringOrdersSolver>(atm, o);
      if (!quiet)
        std::fprintf(stderr, "sky-ref lut: orders solver: orders 1..%d, precompute %.1f s\n", solver->report().orders,
                     solver->report().precompute_seconds);
    }
    return *solver;
  }

  void bake(const std::string& name, const std::string& path) {
    LutSize size = defaultSize(name);
    size.width = static_cast<int>(p.integer("--width", size.width));
    size.height = static_cast<int>(p.integer("--height", size.height));
    if (name != "transmittance") orders();
    const auto t0 = std::chrono::steady_clock::now();
    LutAttributes attr = {{"lut", name}, {"atmosphere", atm.name}};
    std::vector<std::string> channels = wavelengthChannelNames(atm.wavelengths_nm);
    LutImage img;
    if (name == "transmittance") {
      img = bakeTransmittanceLut(atm, size.width, size.height);
      attr.push_back({"mapping", "transmittanceRMuFromUv"});
      attr.push_back({"units", "1 (transmittance to the top)"});
    } else if (name == "multiple_scattering") {
      ShQuadrature q;
      q.cosines_per_side = static_cast<int>(p.integer("--cosines", q.cosines_per_side));
      q.azimuths = static_cast<int>(p.integer("--azimuths", q.azimuths));
      img = bakeMultipleScatteringLut(orders(), size.width, q);
      channels = multipleScatteringChannelNames(atm.wavelengths_nm);
      attr.push_back({"mapping", "multipleScatteringHMuSFromUv; channels Ylm.<wavelength>: shBasis k = 0..9"});
      attr.push_back({"units", "sr^-1 nm^0 per unit solar irradiance: c_k = int L Y_k dw / E_sun"});
      attr.push_back({"quadrature", std::to_string(q.cosines_per_side) + " cosines per side of the horizon x " +
                                        std::to_string(q.azimuths) + " azimuths on [0, pi]"});
    } else if (name == "irradiance") {
      img = bakeIrradianceLut(orders(), size.width, size.height);
      attr.push_back({"mapping", "irradianceHMuSFromUv"});
      attr.push_back({"units", "W m^-2 nm^-1 (sky only, horizontal plane)"});
    } else {
      const double alt = p.number("--altitude", 100.0);
      const double sz = p.number("--sun-zenith", 60.0);
      img = bakeSkyViewLut(orders(), size.width, size.height, alt, degrees(sz));
      attr.push_back({"mapping", "skyViewZenithAzimuthFromUv"});
      attr.push_back({"units", "W m^-2 sr^-1 nm^-1 (in-scattering only: no sun disc, no ground)"});
      attr.push_back({"camera_altitude_m", fmt(alt)});
      attr.push_back({"sun_zenith_deg", fmt(sz)});
    }
    if (solver) {
      attr.push_back({"orders", std::to_string(solver->report().orders)});
      attr.push_back({"orders_residual_estimate", fmt(solver->report().residual_estimate)});
    }
    const double bake_s = secondsSince(t0);
    attr.push_back({"bake_seconds", fmt(bake_s)});
    writeLutExr(path, img, channels, attr);
    if (!quiet)
      std::fprintf(stderr, "sky-ref lut: %s %dx%d baked in %.1f s (excluding the solver precompute) -> %s\n",
                   name.c_str(), img.width, img.height, bake_s, path.c_str());
  }
};

}  // namespace

std::unique_ptr<ArgParser> makeLutFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref lut",
              "NAME [--preset NAME | --atmosphere FILE] [--wavelengths LIST] [--width W --height H]\n"
              "       [--altitude M --sun-zenith DEG (sky_view)] [--cosines N --azimuths N (multiple_scattering)]\n"
              "       [--orders N|all] [--threads N] [--quiet] --out FILE.exr\n"
              "   or: sky-ref lut all [flags as above, no --width/--height] --out-dir DIR",
              "Bakes a runtime LUT at the texel centres of the GPU pass (the mapping of\n"
              "shaders/atmosphere/lut_mapping.glsl, compiled as C++) into a float EXR with one channel\n"
              "per wavelength; scanline y is texel row y (the GL readback order). NAME:\n"
              "  transmittance        T(r, mu) to the top (exact quadrature), default 256x64\n"
              "  multiple_scattering  directional model: the 10 SH coefficients (degree <= 3) of the\n"
              "                       radiance of all orders arriving at (h, mu_s), per unit solar\n"
              "                       irradiance; channels Ylm.<wavelength>; default 32x32\n"
              "  irradiance           sky irradiance on a horizontal plane, W m^-2 nm^-1, direct sun\n"
              "                       excluded, default 64x16\n"
              "  sky_view             radiance (in-scattering + ground) towards a camera at --altitude, sun\n"
              "                       at --sun-zenith (no sun disc), azimuth 0-180 deg from the sun, default 96x144\n"
              "  all                  every LUT above at its default size into --out-dir, as\n"
              "                       DIR/<NAME>_lut.exr, sharing one orders precomputation\n"
              "All but transmittance use the converged successive-orders solver (--orders all).");
  addAtmosphereFlags(*p);
  p->addInteger("--width", "W", 1, 8192, "LUT width in texels, [1, 8192]", "the engine's default for NAME");
  p->addInteger("--height", "H", 1, 8192, "LUT height in texels, [1, 8192]", "the engine's default for NAME");
  p->addNumber("--altitude", "M", {0, 1e9}, "sky_view: camera altitude in m, inside the atmosphere", "100");
  p->addNumber("--sun-zenith", "DEG", {0, 180}, "sky_view: sun zenith angle in degrees, [0, 180]", "60");
  p->addInteger("--cosines", "N", 1, 256, "multiple_scattering: Gauss-Legendre cosines per side of the horizon, [1, 256]",
                "12");
  p->addInteger("--azimuths", "N", 1, 512, "multiple_scattering: Gauss-Legendre azimuths on [0, pi], [1, 512]", "16");
  addOrdersFlags(*p);
  p->addOutput("--out", "FILE.exr", {".exr"}, "output file (written to a temporary name, then renamed)");
  p->addText("--out-dir", "DIR", "all: output directory (created if missing)");
  return p;
}

int runLutCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeLutFlags();
  ArgParser& p = *parser;
  // NAME is the first word after `lut`; flags follow it.
  std::string name;
  if (argc >= 2 && std::string(argv[1]).rfind("-", 0) != 0) {
    name = argv[1];
    --argc;
    ++argv;
  }
  if (!p.parse(argc, argv)) return 0;
  if (name.empty()) throw UsageError("NAME is required: transmittance|multiple_scattering|irradiance|sky_view|all");
  const bool all = name == "all";
  bool known = all;
  for (const std::string& n : kNames) known = known || n == name;
  if (!known)
    throw UsageError("unknown LUT '" + name + "' (allowed: transmittance|multiple_scattering|irradiance|sky_view|all)");
  // Every flag is checked before the solver's precompute (up to a minute): the values by parse(),
  // their combinations and the outputs here.
  std::vector<std::pair<std::string, std::string>> outputs;
  std::filesystem::path dir;
  if (!all) {
    if (!p.has("--out")) throw UsageError("--out FILE.exr is required");
    if (p.has("--out-dir")) throw UsageError("--out-dir is for `lut all`; give --out FILE.exr");
  } else {
    if (!p.has("--out-dir")) throw UsageError("--out-dir DIR is required for `lut all`");
    if (p.has("--out") || p.has("--width") || p.has("--height"))
      throw UsageError("`lut all` bakes every LUT at its default size into --out-dir: no --out, --width, --height");
  }
  const std::vector<std::string> names = all ? kNames : std::vector<std::string>{name};
  for (const std::string& n : names) {
    const LutSize size{static_cast<int>(p.integer("--width", defaultSize(n).width)),
                       static_cast<int>(p.integer("--height", defaultSize(n).height))};
    if (n == "multiple_scattering" && size.width != size.height)
      throw UsageError("--width and --height must be equal for multiple_scattering (a square LUT; got " +
                       std::to_string(size.width) + " x " + std::to_string(size.height) + ")");
  }
  for (const char* f : {"--cosines", "--azimuths"}) {
    if (p.has(f) && !all && name != "multiple_scattering") throw UsageError(std::string(f) + " applies to multiple_scattering");
  }
  for (const char* f : {"--altitude", "--sun-zenith"}) {
    if (p.has(f) && !all && name != "sky_view") throw UsageError(std::string(f) + " applies to sky_view");
  }
  Job job{p, atmosphereFromFlags(p), nullptr, p.has("--quiet")};
  const double thickness = job.atm.top_radius_m - job.atm.bottom_radius_m;
  if (std::find(names.begin(), names.end(), "sky_view") != names.end() && !(p.number("--altitude", 100.0) < thickness))
    throw UsageError("--altitude must be in [0, " + fmt(thickness) +
                     ") m: the sky-view LUT needs a camera inside the atmosphere (got " + fmt(p.number("--altitude", 100.0)) +
                     ")");
  if (all) {
    dir = p.text("--out-dir");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw UsageError("--out-dir " + dir.string() + ": cannot create the directory (" + ec.message() + ")");
    for (const std::string& n : kNames) outputs.emplace_back("--out-dir", (dir / (n + "_lut.exr")).string());
  }
  p.checkOutputs(outputs);
  if (!all) {
    job.bake(name, p.text("--out"));
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& n : kNames) job.bake(n, (dir / (n + "_lut.exr")).string());
  if (!job.quiet) std::fprintf(stderr, "sky-ref lut all: %.1f s in total\n", secondsSince(t0));
  return 0;
}

}  // namespace sky::ref::tools
