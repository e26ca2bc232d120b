// sky-ref irradiance: direct (sun disc) and diffuse (sky) irradiance on a horizontal plane.
#include <cstdio>
#include <sstream>
#include <string>

#include "commands.h"
#include "common_flags.h"
#include "reference/scattering_orders.h"

namespace sky::ref::tools {

std::unique_ptr<ArgParser> makeIrradianceFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref irradiance",
              "[--preset NAME | --atmosphere FILE] --altitude M --sun-zenith DEG [--wavelengths LIST] "
              "[--orders N|all] [--out FILE]",
              "Irradiance on a horizontal plane in W m^-2 nm^-1: direct = the sun disc through the\n"
              "atmosphere (exact transmittance, averaged over the disc, times the cosine), diffuse =\n"
              "the sky radiance (all included orders, --method orders) times the cosine integrated over\n"
              "the upper hemisphere (16 x 24 Gauss-Legendre directions). Prints CSV\n"
              "wavelength_nm,direct,diffuse.");
  addAtmosphereFlags(*p);
  p->addNumber("--altitude", "M", {0, 1e9}, "altitude above the ground in m, [0, 1e9]", "0");
  p->addNumber("--sun-zenith", "DEG", {0, 180}, "sun zenith angle in degrees, [0, 180]");
  p->addChoice("--method", {"orders"}, "estimator (the path tracer has no irradiance mode)", "orders");
  addOrdersFlags(*p);
  p->addOutput("--out", "FILE", {}, "write the CSV to FILE (through a temporary file renamed into place; - for stdout)",
              true);
  return p;
}

int runIrradianceCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeIrradianceFlags();
  ArgParser& p = *parser;
  if (!p.parse(argc, argv)) return 0;
  p.checkOutputs();
  if (!p.has("--sun-zenith")) throw UsageError("--sun-zenith is required (degrees, [0, 180])");
  const double h = p.number("--altitude", 0);
  const double sz = p.number("--sun-zenith", 0);
  const Atmosphere atm = atmosphereFromFlags(p);
  const ScatteringOrdersSolver solver(atm, ordersFromFlags(p));
  const SkyIrradiance e = solver.irradiance(h, degrees(sz));
  std::ostringstream csv;
  csv.precision(10);
  csv << "wavelength_nm,direct,diffuse\n";
  for (size_t w = 0; w < e.direct.size(); ++w)
    csv << atm.wavelengths_nm[w] << "," << e.direct[w] << "," << e.diffuse[w] << "\n";
  writeOutput("--out", p.text("--out"), csv.str());
  return 0;
}

}  // namespace sky::ref::tools
