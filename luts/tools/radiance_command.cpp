// sky-ref radiance: sky radiance (excluding the direct solar disc) in one direction, or for many
// queries from a CSV file reusing one precomputation.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "reference/path_tracer.h"
#include "reference/scattering_orders.h"
#include "sky/model/csv_rows.h"
#include "sky/model/json_text.h"

namespace sky::ref::tools {

namespace {

struct Query {
  double altitude, sun_zenith_deg, view_zenith_deg, view_azimuth_deg;
};

// The ranges of the query columns, as the flags': altitude, sun_zenith, view_zenith, view_azimuth.
const sky::cli::Bounds kQueryBounds[4] = {{0, 1e9}, {0, 180}, {0, 180}, {-360, 360}};

std::vector<Query> readQueries(const std::string& path) {
  std::vector<Query> out;
  std::vector<std::string> header;
  int col[4] = {-1, -1, -1, -1};
  const char* names[4] = {"altitude", "sun_zenith", "view_zenith", "view_azimuth"};
  for (const model::CsvRow& row : model::csvRows(model::readInputFile("--queries", path))) {
    const std::vector<std::string>& cells = row.cells;
    if (header.empty()) {
      header = cells;
      for (int k = 0; k < 4; ++k)
        for (size_t h = 0; h < header.size(); ++h)
          if (header[h] == names[k]) col[k] = static_cast<int>(h);
      for (int k = 0; k < 4; ++k)
        if (col[k] < 0)
          throw UsageError("--queries: header must name columns altitude,sun_zenith,view_zenith,view_azimuth");
      continue;
    }
    const std::string where = "--queries " + path + " line " + std::to_string(row.line_no) + ": ";
    if (cells.size() != header.size()) throw UsageError(where + "wrong number of columns");
    double v[4];
    for (int k = 0; k < 4; ++k) {
      v[k] = sky::cli::parseNumberText(where + names[k], cells[static_cast<size_t>(col[k])], kQueryBounds[k]);
    }
    out.push_back({v[0], v[1], v[2], v[3]});
  }
  if (out.empty()) throw UsageError("--queries: '" + path + "' has no query rows");
  return out;
}

}  // namespace

std::unique_ptr<ArgParser> makeRadianceFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref radiance",
              "[--preset NAME | --atmosphere FILE] --altitude M --sun-zenith DEG --view-zenith DEG "
              "--view-azimuth DEG [--wavelengths LIST] [--orders N|all] [--method orders|pathtrace] "
              "[--samples N] [--seed S] [--queries FILE.csv] [--out FILE]",
              "Sky radiance in W m^-2 sr^-1 nm^-1 at each wavelength, excluding the direct solar disc,\n"
              "and the transmittance of the view ray to the top of the atmosphere (0 if it hits the\n"
              "ground). Prints CSV wavelength_nm,radiance,std_error,transmittance; with --queries the\n"
              "four query columns come first. --method orders (default): successive orders of\n"
              "scattering, deterministic quadrature, so std_error is 0; the estimated convergence\n"
              "residual is printed on stderr. --method pathtrace: unbiased Monte Carlo, std_error is\n"
              "the standard error of the mean. Angles: the camera's frame, +Z up; view-azimuth is\n"
              "measured from the sun's azimuth (0 = towards the sun).");
  addAtmosphereFlags(*p);
  p->addNumber("--altitude", "M", kQueryBounds[0], "camera altitude above the ground in m, [0, 1e9] (may be above the top)",
              "0");
  p->addNumber("--sun-zenith", "DEG", kQueryBounds[1], "sun zenith angle in degrees, [0, 180]");
  p->addNumber("--view-zenith", "DEG", kQueryBounds[2], "view zenith angle in degrees, [0, 180]");
  p->addNumber("--view-azimuth", "DEG", kQueryBounds[3], "view azimuth from the sun's azimuth in degrees, [-360, 360]",
              "0");
  p->addText("--queries", "FILE.csv", "many queries: CSV with columns altitude,sun_zenith,view_zenith,view_azimuth");
  p->addChoice("--method", {"orders", "pathtrace"}, "estimator", "orders");
  p->addInteger("--samples", "N", 1, 1000000000000LL, "pathtrace: maximum samples per wavelength, [1, 1e12]", "100000");
  p->addInteger("--seed", "S", 0, 9000000000000000LL, "pathtrace: random seed, [0, 9e15]", "1");
  p->addNumber("--target-error", "E", {0, 1}, "pathtrace: stop once every relative standard error < E, [0, 1]", "0 (off)");
  addOrdersFlags(*p);
  p->addOutput("--out", "FILE", {}, "write the CSV to FILE (through a temporary file renamed into place; - for stdout)",
              true);
  return p;
}

int runRadianceCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeRadianceFlags();
  ArgParser& p = *parser;
  if (!p.parse(argc, argv)) return 0;
  p.checkOutputs();

  std::vector<Query> queries;
  const bool batch = p.has("--queries");
  if (batch) {
    for (const char* f : {"--altitude", "--sun-zenith", "--view-zenith", "--view-azimuth"})
      if (p.has(f)) throw UsageError(std::string(f) + " cannot be combined with --queries");
    queries = readQueries(p.text("--queries"));
  } else {
    if (!p.has("--sun-zenith")) throw UsageError("--sun-zenith is required (degrees, [0, 180])");
    if (!p.has("--view-zenith")) throw UsageError("--view-zenith is required (degrees, [0, 180])");
    queries.push_back({p.number("--altitude", 0), p.number("--sun-zenith", 0), p.number("--view-zenith", 0),
                       p.number("--view-azimuth", 0)});
  }
  const std::string method = p.text("--method", "orders");
  const Atmosphere atm = atmosphereFromFlags(p);
  const OrdersOptions oo = ordersFromFlags(p);

  PathTraceOptions po;
  po.samples = p.integer("--samples", 100000);
  po.seed = static_cast<unsigned long long>(p.integer("--seed", 1));
  po.target_rel_error = p.number("--target-error", 0);
  po.max_orders = oo.max_orders;
  po.threads = oo.threads;
  po.progress = oo.progress;
  if (method == "orders" && (p.has("--samples") || p.has("--seed") || p.has("--target-error")))
    throw UsageError("--samples, --seed and --target-error apply to --method pathtrace only");

  std::unique_ptr<ScatteringOrdersSolver> solver;
  if (method == "orders") solver = std::make_unique<ScatteringOrdersSolver>(atm, oo);

  std::ostringstream csv;
  csv.precision(10);
  if (batch) csv << "altitude,sun_zenith,view_zenith,view_azimuth,";
  csv << "wavelength_nm,radiance,std_error,transmittance\n";
  for (size_t qi = 0; qi < queries.size(); ++qi) {
    const Query& q = queries[qi];
    const ViewQuery vq{q.altitude, degrees(q.sun_zenith_deg), degrees(q.view_zenith_deg),
                       degrees(q.view_azimuth_deg)};
    std::vector<double> L, se, T;
    if (solver) {
      const SkyRadiance s = solver->radiance(vq);
      L = s.radiance;
      T = s.transmittance;
      se.assign(L.size(), 0.0);
    } else {
      const RadianceEstimate e = pathTraceRadiance(atm, vq, po);
      L = e.radiance;
      se = e.std_error;
      T = e.transmittance;
    }
    for (size_t w = 0; w < L.size(); ++w) {
      if (batch)
        csv << q.altitude << "," << q.sun_zenith_deg << "," << q.view_zenith_deg << "," << q.view_azimuth_deg << ",";
      csv << atm.wavelengths_nm[w] << "," << L[w] << "," << se[w] << "," << T[w] << "\n";
    }
    if (oo.progress && batch && (qi + 1) % 10 == 0)
      std::fprintf(stderr, "[radiance] %zu / %zu queries\n", qi + 1, queries.size());
  }
  if (solver) {  // always: the residual is part of the answer's error budget
    const OrdersReport& r = solver->report();
    std::fprintf(stderr,
                 "sky-ref radiance: orders 1..%d; std_error is 0 (deterministic quadrature); "
                 "estimated convergence residual %.3g (relative); precompute %.1f s\n",
                 r.orders, r.residual_estimate, r.precompute_seconds);
  }
  writeOutput("--out", p.text("--out"), csv.str());
  return 0;
}

}  // namespace sky::ref::tools
