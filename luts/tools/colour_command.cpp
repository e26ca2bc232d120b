// sky-ref colour: the colour reference of the sky. Sky radiance by successive orders at 48
// wavelengths (360, 370, ..., 830 nm: the CIE 1931 range, on the 10 nm grid of the Bruneton 2017
// tables, so no spectrum is extrapolated), integrated against the CIE 1931 2-degree functions to
// XYZ, together with the same solve's samples at the engine's channel wavelengths (680, 550,
// 440 nm, all on the grid). The table it writes (tests/data/sky_colour_reference.csv) is what the
// engine's channel-to-colour conversion is fitted to and judged against (sky/model/channel_colour.h).
//
// Disjoint sets of views (column `set`):
//   eval: cameras 0, 1 and 10 km, sun zenith 0, 30, 60, 80, 90, 96; the pixel centres of a
//         16 x 17 equirect image, columns 0-7 (azimuth 11.25 ... 168.75; the other half mirrors
//         them), rows 0-10 (zenith 5.3 ... 84.7, the horizon at 90, the ground at 100.6 and 111.2);
//   fit:  sun zenith 15, 45, 70, 82.5, 85, 87.5, 91.5, 93, 95, 97, 98, cameras 0, 1, 2, 3, 5, 7,
//         10, 20, 50 km; directions between the eval's (azimuth 0, 22.5 ... 180, zenith 0, 21.2,
//         42.4, 63.5, 74.1, 84.7, 90, 105.9, 116.5);
//   altitude: the eval's sun angles and directions from cameras at 4 and 30 km (between the
//         fit's altitudes);
//   spot: the zenith and the horizon opposite the sun from the ground at the eval sun angles.
// kind `sky` is a view's radiance; kind `white` is a white Lambertian horizontal surface at the
// camera, (E_direct + E_diffuse) / pi, the spectrum of lit ground (view columns 0).
#include <atomic>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "reference/parallel.h"
#include "reference/scattering_orders.h"
#include "sky/model/atmosphere_file.h"
#include "sky/model/channel_colour.h"
#include "sky/model/color.h"
#include "sky/model/json_text.h"

namespace sky::ref::tools {

namespace {

struct ColourQuery {
  const char* set;
  const char* kind;
  double altitude, sun_zenith_deg, view_zenith_deg, view_azimuth_deg;
};

std::vector<ColourQuery> colourQueries(bool quick) {
  std::vector<ColourQuery> out;
  auto add = [&](const char* set, const std::vector<double>& suns, const std::vector<double>& cameras,
                 const std::vector<double>& azimuths, const std::vector<double>& zeniths) {
    for (double sz : suns) {
      for (double h : cameras) {
        out.push_back({set, "white", h, sz, 0, 0});
        for (double vz : zeniths)
          for (double az : azimuths) out.push_back({set, "sky", h, sz, vz, az});
      }
    }
  };
  // eval: the pixel centres of a 16 x 17 equirect image (sky-render's mapping: column i at
  // azimuth 360 (i + 0.5) / 16, row j at zenith 180 (j + 0.5) / 17), columns 0-7 (the sky is
  // symmetric about the sun's vertical plane: columns 8-15 mirror them), rows 0-10: the sky, the
  // horizon (row 8 is 90 deg exactly) and two rows of ground.
  std::vector<double> eval_az, eval_zen, fit_az, fit_zen;
  for (int i = 0; i < 8; ++i) eval_az.push_back(22.5 * (i + 0.5));
  for (int i = 0; i <= 8; ++i) fit_az.push_back(22.5 * i);
  for (int j = 0; j <= 10; ++j) eval_zen.push_back(180.0 * (j + 0.5) / 17.0);
  // fit: directions between them (the zenith, rows' edges, the horizon's grazing views, ground).
  for (int j : {0, 2, 4, 6, 7, 8}) fit_zen.push_back(180.0 * j / 17.0);
  fit_zen.insert(fit_zen.end(), {90.0, 180.0 * 10 / 17.0, 180.0 * 11 / 17.0});
  const std::vector<double> eval_cameras = {0.0, 1000.0, 10000.0};
  if (quick) {
    add("eval", {0, 90}, eval_cameras, {90, 270}, {90, 100});
    add("fit", {45, 93}, eval_cameras, {0, 180}, {0, 95});
    return out;
  }
  const std::vector<double> eval_suns = {0, 30, 60, 80, 90, 96};
  add("eval", eval_suns, eval_cameras, eval_az, eval_zen);
  // fit: sun angles dense through twilight and camera altitudes dense near the ground (the
  // aerosol's scale height is 1.2 km), where the right matrix changes fastest.
  add("fit", {15, 45, 70, 82.5, 85, 87.5, 91.5, 93, 95, 97, 98},
      {0.0, 1000.0, 2000.0, 3000.0, 5000.0, 7000.0, 10000.0, 20000.0, 50000.0}, fit_az, fit_zen);
  // altitude: the eval views from cameras between the fit's altitudes (4 and 30 km), where the
  // engine's matrix is interpolated in the camera altitude.
  add("altitude", eval_suns, {4000.0, 30000.0}, eval_az, eval_zen);
  // spot: the zenith and the horizon opposite the sun from the ground (the views quoted by the
  // issue that asked for this table), at the eval sun angles.
  for (double sz : {0.0, 30.0, 60.0, 80.0, 90.0, 96.0}) {
    out.push_back({"spot", "sky", 0, sz, 0, 0});
    out.push_back({"spot", "sky", 0, sz, 90, 180});
  }
  return out;
}

// The matrix file: the engine's fit and where it came from.
std::string matrixFile(const std::vector<model::ColourSample>& rows, const std::string& source) {
  const std::vector<model::ColourSample> fit = model::fitSamples(rows);
  const model::ChannelMatrixTable m = model::fitChannelMatrixTable(fit, model::ColourFitObjective::kCiede2000, true);
  std::ostringstream h;
  h << "The engine's conversion of channel radiance (W m^-2 sr^-1 nm^-1 at 680, 550, 440 nm) to CIE 1931\n"
    << "XYZ in cd m^-2: XYZ = M(sun zenith, camera altitude) (L680, L550, L440), one matrix per camera altitude (m)\n"
    << "and sun zenith angle at the camera (deg), bilinear between them and held beyond the ends\n"
    << "(sky/model/channel_colour.h). Each minimises the RMS CIEDE2000 (CIELAB relative to the scene's brightest\n"
    << "view) of that scene's sky views in the fit set of the colour reference, by Nelder-Mead from the least\n"
    << "squares fit sum |M L - XYZ|^2 / Y^2 (" << fit.size() << " views in all; " << source << ").\n"
    << "Written by: sky-ref colour --table tests/data/sky_colour_reference.csv --matrix luts/data/sky_colour_matrix.csv";
  return model::formatChannelMatrixTable(m, h.str());
}

}  // namespace

std::unique_ptr<ArgParser> makeColourFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref colour", "[--preset NAME] [--quick] [--orders N|all] [--out FILE] [--spectra FILE] "
              "[--matrix FILE] [--table FILE]",
              "The colour reference: sky radiance by successive orders at 360, 370, ..., 830 nm,\n"
              "converted through the CIE 1931 2-degree functions to XYZ (cd m^-2, Y = luminance), and\n"
              "the same solve's radiance at the engine's channel wavelengths 680, 550, 440 nm, for a\n"
              "fixed set of views (eval: sun zenith 0/30/60/80/90/96, camera 0/1/10 km, 8 azimuths x\n"
              "11 zeniths incl. the horizon and the ground; fit: other sun angles and directions) and a\n"
              "white Lambertian surface per sun and camera. Prints CSV\n"
              "set,kind,altitude,sun_zenith,view_zenith,view_azimuth,X,Y,Z,L680,L550,L440.\n"
              "--quick: 2 azimuths, 2 zeniths, 2 sun angles per set (a smoke test).");
  p->addText("--preset", "NAME", "atmosphere preset: earth, clear-sky-2016, hazy-earth, mars", "earth");
  p->addToggle("--quick", "a small query set (smoke test)");
  addOrdersFlags(*p);
  p->addOutput("--out", "FILE", {}, "write the CSV to FILE (through a temporary file renamed into place; - for stdout)",
              true);
  p->addOutput("--spectra", "FILE", {}, "also write every row's 48 radiance samples (CSV, one row per query)", true);
  p->addOutput("--matrix", "FILE", {}, "write the channel-to-XYZ matrices fitted to the table's fit set, one per camera "
              "altitude and sun zenith (luts/data/sky_colour_matrix.csv, sky/model/channel_colour.h)", true);
  p->addText("--table", "FILE", "fit --matrix to this reference table (a previous --out) instead of solving");
  return p;
}

int runColourCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeColourFlags();
  ArgParser& p = *parser;
  if (!p.parse(argc, argv)) return 0;
  p.checkOutputs();
  if (p.has("--table")) {
    for (const char* f : {"--out", "--spectra", "--quick", "--preset", "--orders"})
      if (p.has(f)) throw UsageError(std::string(f) + " cannot be combined with --table (nothing is solved)");
    if (!p.has("--matrix")) throw UsageError("--table needs --matrix (the fit is all it does)");
    const std::string path = p.text("--table");
    std::vector<model::ColourSample> rows;
    try {
      rows = model::parseColourReference(model::readInputFile("--table", path), "--table " + path);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());  // a malformed table is bad input
    }
    writeOutput("--matrix", p.text("--matrix"), matrixFile(rows, path));
    return 0;
  }
  std::vector<double> wl;
  for (int i = 0; i <= 47; ++i) wl.push_back(360.0 + 10.0 * i);
  const size_t i680 = 32, i550 = 19, i440 = 8;  // 360 + 10 i
  Atmosphere atm;
  try {
    atm = loadPreset(p.text("--preset", "earth"), wl);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--preset: ") + e.what());
  }
  const OrdersOptions oo = ordersFromFlags(p);
  const ScatteringOrdersSolver solver(atm, oo);
  const std::vector<ColourQuery> queries = colourQueries(p.has("--quick"));
  std::vector<std::vector<double>> spectra(queries.size());
  std::atomic<size_t> done{0};
  parallelFor(queries.size(), oo.threads, [&](size_t i) {
    const ColourQuery& q = queries[i];
    if (std::string(q.kind) == "white") {
      const SkyIrradiance e = solver.irradiance(q.altitude, degrees(q.sun_zenith_deg));
      std::vector<double> L(wl.size());
      for (size_t w = 0; w < wl.size(); ++w) L[w] = (e.direct[w] + e.diffuse[w]) / 3.14159265358979323846;
      spectra[i] = L;
    } else {
      spectra[i] = solver.radiance({q.altitude, degrees(q.sun_zenith_deg), degrees(q.view_zenith_deg),
                                    degrees(q.view_azimuth_deg)}).radiance;
    }
    const size_t n = ++done;
    if (oo.progress && n % 500 == 0) std::fprintf(stderr, "[colour] %zu / %zu queries\n", n, queries.size());
  });
  std::ostringstream csv;
  csv.precision(9);
  csv << "# sky colour reference: sky-ref colour --preset " << p.text("--preset", "earth")
      << (p.has("--quick") ? " --quick" : "") << "; successive orders 1.." << solver.report().orders
      << " (estimated residual " << solver.report().residual_estimate << "), 48 wavelengths 360..830 nm step 10;\n"
      << "# X,Y,Z: CIE 1931 2-degree, trapezoid over the 48 samples, 683 lm/W (cd m^-2); L680,L550,L440:\n"
      << "# spectral radiance W m^-2 sr^-1 nm^-1 at the channel wavelengths (no direct sun disc).\n";
  csv << "set,kind,altitude,sun_zenith,view_zenith,view_azimuth,X,Y,Z,L680,L550,L440\n";
  for (size_t i = 0; i < queries.size(); ++i) {
    const ColourQuery& q = queries[i];
    const model::Xyz xyz = model::spectralRadianceToXyz(wl, spectra[i]);
    csv << q.set << "," << q.kind << "," << q.altitude << "," << q.sun_zenith_deg << "," << q.view_zenith_deg << ","
        << q.view_azimuth_deg << "," << xyz.x << "," << xyz.y << "," << xyz.z << "," << spectra[i][i680] << ","
        << spectra[i][i550] << "," << spectra[i][i440] << "\n";
  }
  std::fprintf(stderr, "sky-ref colour: %zu rows; orders 1..%d; precompute %.1f s\n", queries.size(),
               solver.report().orders, solver.report().precompute_seconds);
  if (p.has("--spectra")) {
    std::ostringstream full;
    full.precision(9);
    full << "set,kind,altitude,sun_zenith,view_zenith,view_azimuth";
    for (double l : wl) full << ",L" << l;
    full << "\n";
    for (size_t i = 0; i < queries.size(); ++i) {
      const ColourQuery& q = queries[i];
      full << q.set << "," << q.kind << "," << q.altitude << "," << q.sun_zenith_deg << "," << q.view_zenith_deg << ","
           << q.view_azimuth_deg;
      for (double v : spectra[i]) full << "," << v;
      full << "\n";
    }
    writeOutput("--spectra", p.text("--spectra"), full.str());
  }
  if (p.has("--matrix")) {
    const auto rows = model::parseColourReference(csv.str(), "the colour reference");
    writeOutput("--matrix", p.text("--matrix"), matrixFile(rows, "this run's table"));
  }
  writeOutput("--out", p.text("--out"), csv.str());
  return 0;
}

}  // namespace sky::ref::tools
