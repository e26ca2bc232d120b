#include "sky/model/channel_colour.h"

#include "sky/model/csv_rows.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "sky/model/nelder_mead.h"
#include "sky/model/colour_difference.h"
#include "sky/model/resources.h"
#include "sky/model/units.h"

namespace sky::model {

namespace {

// Weight of channel c (0: 680, 1: 550, 2: 440 nm) in the piecewise-linear spectrum at l.
double channelWeight(int c, double l) {
  const double w0 = kChannelWavelengthsNm[2], w1 = kChannelWavelengthsNm[1], w2 = kChannelWavelengthsNm[0];
  double blue = 0, green = 0, red = 0;
  if (l <= w0) {
    blue = 1;
  } else if (l <= w1) {
    const double a = (l - w0) / (w1 - w0);
    blue = 1 - a;
    green = a;
  } else if (l <= w2) {
    const double a = (l - w1) / (w2 - w1);
    green = 1 - a;
    red = a;
  } else {
    red = 1;
  }
  return c == 0 ? red : c == 1 ? green : blue;
}

// Solves the symmetric 3x3 system a x = b by Cramer's rule (a is a Gram matrix of positive
// samples, well conditioned for sky spectra; a singular one is an error, not a silent zero).
std::array<double, 3> solve3(const double a[3][3], const std::array<double, 3>& b) {
  auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if (!(std::abs(d) > 0)) throw std::runtime_error("fitChannelToXyz: singular normal equations");
  std::array<double, 3> x{};
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = c == k ? b[static_cast<size_t>(r)] : a[r][c];
    x[static_cast<size_t>(k)] = det(m) / d;
  }
  return x;
}

double parseCell(const std::string& s, const std::string& where) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": cannot parse number '" + s + "'");
  }
}

}  // namespace

Xyz applyChannelMatrix(const ChannelMatrix& m, const std::array<double, 3>& c) {
  double v[3];
  for (int r = 0; r < 3; ++r) v[r] = m.m[r][0] * c[0] + m.m[r][1] * c[1] + m.m[r][2] * c[2];
  return {v[0], v[1], v[2]};
}

ChannelMatrix piecewiseLinearChannelToXyz() {
  // Column c is the XYZ of the spectrum whose channel-c sample is 1 and the others 0 (the
  // reconstruction is linear in the samples); integrated on the CIE table's own 5 nm grid.
  std::vector<double> wl;
  for (double l = 360.0; l <= 830.0; l += 5.0) wl.push_back(l);
  ChannelMatrix out;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> basis(wl.size());
    for (size_t i = 0; i < wl.size(); ++i) basis[i] = channelWeight(c, wl[i]);
    const Xyz xyz = spectralRadianceToXyz(wl, basis);
    out.m[0][c] = xyz.x;
    out.m[1][c] = xyz.y;
    out.m[2][c] = xyz.z;
  }
  return out;
}

std::vector<ColourSample> parseColourReference(const std::string& text, const std::string& what) {
  static const char* kColumns[] = {"set", "kind", "altitude", "sun_zenith", "view_zenith", "view_azimuth",
                                   "X",   "Y",    "Z",        "L680",       "L550",        "L440"};
  std::vector<ColourSample> out;
  bool header = false;
  for (const CsvRow& row : csvRows(text)) {
    const std::vector<std::string>& cells = row.cells;
    const std::string where = what + " line " + std::to_string(row.line_no);
    if (cells.size() != 12) throw std::runtime_error(where + ": expected 12 columns");
    if (!header) {
      for (size_t k = 0; k < 12; ++k)
        if (cells[k] != kColumns[k]) throw std::runtime_error(where + ": header column " + cells[k] + " should be " + kColumns[k]);
      header = true;
      continue;
    }
    ColourSample s;
    s.set = cells[0];
    s.kind = cells[1];
    if ((s.set != "fit" && s.set != "eval" && s.set != "altitude" && s.set != "spot") ||
        (s.kind != "sky" && s.kind != "white"))
      throw std::runtime_error(where + ": set must be fit|eval|altitude|spot and kind sky|white");
    double v[10];
    for (size_t k = 0; k < 10; ++k) v[k] = parseCell(cells[k + 2], where);
    s.altitude_m = v[0];
    s.sun_zenith_deg = v[1];
    s.view_zenith_deg = v[2];
    s.view_azimuth_deg = v[3];
    s.xyz = {v[4], v[5], v[6]};
    s.channels = {v[7], v[8], v[9]};
    out.push_back(s);
  }
  if (out.empty()) throw std::runtime_error(what + ": no rows");
  return out;
}


ChannelMatrix fitChannelToXyz(const std::vector<ColourSample>& samples) {
  // Normal equations of each row k of M: (sum w c c^T) m_k = sum w c XYZ_k, w = 1 / Y^2.
  double a[3][3] = {};
  std::array<std::array<double, 3>, 3> b{};
  size_t used = 0;
  for (const ColourSample& s : samples) {
    if (!(s.xyz.y > 0)) continue;  // a black view carries no relative error
    const double w = 1.0 / (s.xyz.y * s.xyz.y);
    const double target[3] = {s.xyz.x, s.xyz.y, s.xyz.z};
    for (size_t i = 0; i < 3; ++i) {
      for (size_t j = 0; j < 3; ++j) a[i][j] += w * s.channels[i] * s.channels[j];
      for (size_t k = 0; k < 3; ++k) b[k][i] += w * s.channels[i] * target[k];
    }
    ++used;
  }
  if (used < 3) throw std::runtime_error("fitChannelToXyz: fewer than 3 samples with Y > 0");
  ChannelMatrix m;
  for (size_t k = 0; k < 3; ++k) {
    const std::array<double, 3> row = solve3(a, b[k]);
    for (size_t c = 0; c < 3; ++c) m.m[k][c] = row[c];
  }
  return m;
}

namespace {

// The exposure white of each scene (sun zenith, camera altitude): its brightest sky view's Y.
std::map<std::pair<double, double>, double> sceneWhites(const std::vector<ColourSample>& samples) {
  std::map<std::pair<double, double>, double> white_y;
  for (const ColourSample& s : samples) {
    if (s.kind != "sky") continue;
    double& w = white_y[{s.sun_zenith_deg, s.altitude_m}];
    w = std::max(w, s.xyz.y);
  }
  return white_y;
}

// The white luminance a sample is scored against: its scene's, or a lit white surface's own.
double whiteFor(const ColourSample& s, const std::map<std::pair<double, double>, double>& white_y) {
  return s.kind == "white" ? s.xyz.y : white_y.at({s.sun_zenith_deg, s.altitude_m});
}

// ciede2000Norm with the scene whites given (a fit evaluates it thousands of times on one set).
double ciede2000NormWithWhites(const ChannelMatrix& m, const std::vector<ColourSample>& samples,
                               const std::map<std::pair<double, double>, double>& white_y, double p) {
  if (!(p >= 1)) throw std::invalid_argument("ciede2000Norm: p must be >= 1");
  double sum = 0;
  size_t n = 0;
  for (const ColourSample& s : samples) {
    if (!(s.xyz.y > 0)) continue;
    sum += std::pow(viewError(m, s, whiteFor(s, white_y)).ciede2000, p);
    ++n;
  }
  if (n == 0) throw std::runtime_error("ciede2000Norm: no samples with Y > 0");
  return std::pow(sum / static_cast<double>(n), 1.0 / p);
}

}  // namespace

double ciede2000Norm(const ChannelMatrix& m, const std::vector<ColourSample>& samples, double p) {
  return ciede2000NormWithWhites(m, samples, sceneWhites(samples), p);
}

ChannelMatrix fitChannelToCiede2000(const std::vector<ColourSample>& samples, double p) {
  const ChannelMatrix start = fitChannelToXyz(samples);
  // Variables in units of each row's largest entry, so that one simplex step (5%) and one
  // tolerance suit the rows X, Y, Z alike: m_rc = start_rc + x_3r+c max_c' |start_rc'|.
  double scale[3];
  for (int r = 0; r < 3; ++r)
    scale[r] = std::max({std::abs(start.m[r][0]), std::abs(start.m[r][1]), std::abs(start.m[r][2])});
  auto matrixOf = [&](const std::vector<double>& x) {
    ChannelMatrix m = start;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.m[r][c] += x[static_cast<size_t>(3 * r + c)] * scale[r];
    return m;
  };
  const auto white_y = sceneWhites(samples);
  NelderMeadOptions o;
  o.x_tolerance = 1e-7;  // 1e-7 of a row's scale: far below what moves a CIEDE2000 digit
  o.f_tolerance = 1e-9;
  const NelderMeadResult r = minimiseNelderMead(
      [&](const std::vector<double>& x) { return ciede2000NormWithWhites(matrixOf(x), samples, white_y, p); },
      std::vector<double>(9, 0.0), o);
  if (!r.converged)
    throw std::runtime_error("fitChannelToCiede2000: Nelder-Mead did not converge in " +
                             std::to_string(r.evaluations) + " evaluations");
  return matrixOf(r.x);
}

std::vector<ColourSample> fitSamples(const std::vector<ColourSample>& all) {
  std::vector<ColourSample> fit;
  for (const ColourSample& s : all)
    if (s.set == "fit" && s.kind == "sky") fit.push_back(s);
  return fit;
}

ChannelMatrixTable fitChannelMatrixTable(const std::vector<ColourSample>& fit, ColourFitObjective objective,
                                         bool per_altitude) {
  // (altitude, sun zenith) -> samples; ordered, so the table comes out altitude-major ascending.
  std::map<std::pair<double, double>, std::vector<ColourSample>> groups;
  for (const ColourSample& s : fit) groups[{per_altitude ? s.altitude_m : 0.0, s.sun_zenith_deg}].push_back(s);
  if (groups.empty()) throw std::runtime_error("fitChannelMatrixTable: no samples");
  ChannelMatrixTable out;
  for (const auto& [key, samples] : groups) {
    if (out.altitude_m.empty() || key.first != out.altitude_m.back()) out.altitude_m.push_back(key.first);
    if (out.altitude_m.size() == 1) out.sun_zenith_deg.push_back(key.second);
  }
  // A full grid: every altitude holds the first altitude's sun angles (the map's order is the
  // table's, altitude-major).
  bool grid = groups.size() == out.altitude_m.size() * out.sun_zenith_deg.size();
  size_t i = 0;
  for (auto g = groups.begin(); grid && g != groups.end(); ++g, ++i)
    grid = g->first == std::pair{out.altitude_m[i / out.sun_zenith_deg.size()], out.sun_zenith_deg[i % out.sun_zenith_deg.size()]};
  if (!grid) throw std::runtime_error("fitChannelMatrixTable: the fit set must hold every sun zenith at every altitude");
  for (const auto& [key, samples] : groups)
    out.matrix.push_back(objective == ColourFitObjective::kCiede2000
                             ? fitChannelToCiede2000(samples, kEngineCiede2000Norm)
                             : fitChannelToXyz(samples));
  return out;
}

namespace {

// Where x falls in the ascending axis: the lower index and the weight of the next, held beyond
// the ends (NaN: the first entry).
std::pair<size_t, double> axisWeight(const std::vector<double>& axis, double x) {
  if (axis.size() == 1 || !(x > axis.front())) return {0, 0.0};
  if (x >= axis.back()) return {axis.size() - 1, 0.0};
  const size_t k = static_cast<size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin()) - 1;
  return {k, (x - axis[k]) / (axis[k + 1] - axis[k])};
}

}  // namespace

ChannelMatrix channelMatrixAt(const ChannelMatrixTable& m, double sun_zenith_deg, double altitude_m) {
  if (m.altitude_m.empty() || m.sun_zenith_deg.empty() ||
      m.matrix.size() != m.altitude_m.size() * m.sun_zenith_deg.size())
    throw std::logic_error("channelMatrixAt: empty or mismatched table");
  const auto [a, ta] = axisWeight(m.altitude_m, altitude_m);
  const auto [z, tz] = axisWeight(m.sun_zenith_deg, sun_zenith_deg);
  const size_t a1 = std::min(a + 1, m.altitude_m.size() - 1), z1 = std::min(z + 1, m.sun_zenith_deg.size() - 1);
  ChannelMatrix out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double lo = (1 - tz) * m.at(a, z).m[r][c] + tz * m.at(a, z1).m[r][c];
      const double hi = (1 - tz) * m.at(a1, z).m[r][c] + tz * m.at(a1, z1).m[r][c];
      out.m[r][c] = (1 - ta) * lo + ta * hi;
    }
  }
  return out;
}

std::string formatChannelMatrixTable(const ChannelMatrixTable& m, const std::string& header) {
  std::ostringstream o;
  std::istringstream h(header);
  std::string line;
  while (std::getline(h, line)) o << "# " << line << "\n";
  o.precision(17);
  o << "altitude,sun_zenith,row,L680,L550,L440\n";
  const char* names[3] = {"X", "Y", "Z"};
  for (size_t a = 0; a < m.altitude_m.size(); ++a) {
    for (size_t k = 0; k < m.sun_zenith_deg.size(); ++k) {
      const ChannelMatrix& e = m.at(a, k);
      for (int r = 0; r < 3; ++r)
        o << m.altitude_m[a] << "," << m.sun_zenith_deg[k] << "," << names[r] << "," << e.m[r][0] << "," << e.m[r][1]
          << "," << e.m[r][2] << "\n";
    }
  }
  return o.str();
}

ChannelMatrixTable parseChannelMatrixTable(const std::string& text, const std::string& what) {
  static const char* kRows[3] = {"X", "Y", "Z"};
  static const char* kHeader[6] = {"altitude", "sun_zenith", "row", "L680", "L550", "L440"};
  ChannelMatrixTable out;
  std::vector<std::pair<double, double>> keys;  // (altitude, sun zenith) of each matrix, in file order
  bool header = false;
  int row = 0;  // the next of X, Y, Z
  for (const CsvRow& line : csvRows(text)) {
    const std::vector<std::string>& cells = line.cells;
    const std::string where = what + " line " + std::to_string(line.line_no);
    if (cells.size() != 6) throw std::runtime_error(where + ": expected 6 columns");
    if (!header) {
      for (size_t k = 0; k < 6; ++k)
        if (cells[k] != kHeader[k])
          throw std::runtime_error(where + ": expected the header altitude,sun_zenith,row,L680,L550,L440");
      header = true;
      continue;
    }
    const std::pair<double, double> key = {parseCell(cells[0], where), parseCell(cells[1], where)};
    if (cells[2] != kRows[row]) throw std::runtime_error(where + ": expected the row '" + kRows[row] + "'");
    if (row == 0) {
      if (!keys.empty() && !(key > keys.back()))
        throw std::runtime_error(where + ": matrices must be in ascending altitude, then sun_zenith");
      keys.push_back(key);
      out.matrix.emplace_back();
    } else if (key != keys.back()) {
      throw std::runtime_error(where + ": the rows X, Y, Z of one matrix must have one altitude and sun_zenith");
    }
    for (int c = 0; c < 3; ++c) out.matrix.back().m[row][c] = parseCell(cells[static_cast<size_t>(c) + 3], where);
    row = (row + 1) % 3;
  }
  if (!header || keys.empty() || row != 0)
    throw std::runtime_error(what + ": expected a header and, per altitude and sun zenith, the rows X, Y, Z");
  for (const auto& [alt, sun] : keys) {
    if (out.altitude_m.empty() || alt != out.altitude_m.back()) out.altitude_m.push_back(alt);
    if (out.altitude_m.size() == 1) out.sun_zenith_deg.push_back(sun);
  }
  // A full grid: every altitude holds the first altitude's sun angles, in order.
  bool grid = keys.size() == out.altitude_m.size() * out.sun_zenith_deg.size();
  for (size_t i = 0; grid && i < keys.size(); ++i)
    grid = keys[i] == std::pair{out.altitude_m[i / out.sun_zenith_deg.size()], out.sun_zenith_deg[i % out.sun_zenith_deg.size()]};
  if (!grid) throw std::runtime_error(what + ": every altitude must hold the same sun_zenith angles");
  return out;
}

const ChannelMatrixTable& engineChannelToXyz() {
  static const ChannelMatrixTable m =
      parseChannelMatrixTable(readDataTable("sky_colour_matrix.csv"), "sky_colour_matrix.csv");
  return m;
}

Quantiles quantiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
  };
  return {at(0.5), at(0.95), v.back()};
}

ViewError viewError(const ChannelMatrix& m, const ColourSample& s, double white_y) {
  const Xyz c = applyChannelMatrix(m, s.channels);
  const Xyz white = d65White(white_y);
  return {(c.y - s.xyz.y) / s.xyz.y, ciede2000(xyzToLab(s.xyz, white), xyzToLab(c, white))};
}

namespace {

// The error of converting each sample with matrixFor(sample) (one matrix, or its sun's).
template <class MatrixFor>
ConversionError pooledError(const MatrixFor& matrixFor, const std::vector<ColourSample>& samples) {
  const auto white_y = sceneWhites(samples);
  std::vector<double> lum, de;
  double sum = 0;
  for (const ColourSample& s : samples) {
    if (!(s.xyz.y > 0)) continue;
    const ViewError v = viewError(matrixFor(s), s, whiteFor(s, white_y));
    lum.push_back(std::abs(v.luminance));
    sum += v.luminance;
    de.push_back(v.ciede2000);
  }
  ConversionError e;
  e.count = lum.size();
  e.luminance = quantiles(lum);
  e.luminance_mean = lum.empty() ? 0 : sum / static_cast<double>(lum.size());
  e.ciede2000 = quantiles(de);
  return e;
}

}  // namespace

ConversionError conversionError(const ChannelMatrix& m, const std::vector<ColourSample>& samples) {
  return pooledError([&](const ColourSample&) -> const ChannelMatrix& { return m; }, samples);
}

ConversionError conversionError(const ChannelMatrixTable& m, const std::vector<ColourSample>& samples) {
  return pooledError([&](const ColourSample& s) { return channelMatrixAt(m, s.sun_zenith_deg, s.altitude_m); }, samples);
}

}  // namespace sky::model
