#include "sky/model/channel_colour.h"

#include "sky/model/csv_rows.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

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
    if ((s.set != "fit" && s.set != "eval" && s.set != "spot") || (s.kind != "sky" && s.kind != "white"))
      throw std::runtime_error(where + ": set must be fit|eval|spot and kind sky|white");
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

std::vector<ColourSample> fitSamples(const std::vector<ColourSample>& all) {
  std::vector<ColourSample> fit;
  for (const ColourSample& s : all)
    if (s.set == "fit" && s.kind == "sky") fit.push_back(s);
  return fit;
}

SunChannelMatrices fitChannelToXyzPerSun(const std::vector<ColourSample>& fit) {
  std::map<double, std::vector<ColourSample>> by_sun;  // ordered: ascending sun zenith
  for (const ColourSample& s : fit) by_sun[s.sun_zenith_deg].push_back(s);
  if (by_sun.empty()) throw std::runtime_error("fitChannelToXyzPerSun: no samples");
  SunChannelMatrices out;
  for (const auto& [sun, samples] : by_sun) {
    out.sun_zenith_deg.push_back(sun);
    out.matrix.push_back(fitChannelToXyz(samples));
  }
  return out;
}

ChannelMatrix channelMatrixAt(const SunChannelMatrices& m, double sun_zenith_deg) {
  const std::vector<double>& z = m.sun_zenith_deg;
  if (z.empty() || z.size() != m.matrix.size()) throw std::logic_error("channelMatrixAt: empty or mismatched table");
  if (!(sun_zenith_deg > z.front())) return m.matrix.front();  // NaN too: the day's matrix
  if (sun_zenith_deg >= z.back()) return m.matrix.back();
  const size_t k = static_cast<size_t>(std::upper_bound(z.begin(), z.end(), sun_zenith_deg) - z.begin()) - 1;
  const double t = (sun_zenith_deg - z[k]) / (z[k + 1] - z[k]);
  ChannelMatrix out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.m[r][c] = (1 - t) * m.matrix[k].m[r][c] + t * m.matrix[k + 1].m[r][c];
  return out;
}

std::string formatSunChannelMatrices(const SunChannelMatrices& m, const std::string& header) {
  std::ostringstream o;
  std::istringstream h(header);
  std::string line;
  while (std::getline(h, line)) o << "# " << line << "\n";
  o.precision(17);
  o << "sun_zenith,row,L680,L550,L440\n";
  const char* names[3] = {"X", "Y", "Z"};
  for (size_t k = 0; k < m.matrix.size(); ++k) {
    for (int r = 0; r < 3; ++r) {
      const ChannelMatrix& a = m.matrix[k];
      o << m.sun_zenith_deg[k] << "," << names[r] << "," << a.m[r][0] << "," << a.m[r][1] << "," << a.m[r][2] << "\n";
    }
  }
  return o.str();
}

SunChannelMatrices parseSunChannelMatrices(const std::string& text, const std::string& what) {
  static const char* kRows[3] = {"X", "Y", "Z"};
  SunChannelMatrices out;
  bool header = false;
  int row = 0;  // the next of X, Y, Z
  for (const CsvRow& line : csvRows(text)) {
    const std::vector<std::string>& cells = line.cells;
    const std::string where = what + " line " + std::to_string(line.line_no);
    if (cells.size() != 5) throw std::runtime_error(where + ": expected 5 columns");
    if (!header) {
      if (cells[0] != "sun_zenith" || cells[1] != "row" || cells[2] != "L680" || cells[3] != "L550" || cells[4] != "L440")
        throw std::runtime_error(where + ": expected the header sun_zenith,row,L680,L550,L440");
      header = true;
      continue;
    }
    const double sun = parseCell(cells[0], where);
    if (cells[1] != kRows[row]) throw std::runtime_error(where + ": expected the row '" + kRows[row] + "'");
    if (row == 0) {
      if (!out.sun_zenith_deg.empty() && !(sun > out.sun_zenith_deg.back()))
        throw std::runtime_error(where + ": sun_zenith must increase from one matrix to the next");
      out.sun_zenith_deg.push_back(sun);
      out.matrix.emplace_back();
    } else if (sun != out.sun_zenith_deg.back()) {
      throw std::runtime_error(where + ": the rows X, Y, Z of one matrix must have one sun_zenith");
    }
    for (int c = 0; c < 3; ++c) out.matrix.back().m[row][c] = parseCell(cells[static_cast<size_t>(c) + 2], where);
    row = (row + 1) % 3;
  }
  if (!header || out.matrix.empty() || row != 0)
    throw std::runtime_error(what + ": expected a header and, per sun zenith, the rows X, Y, Z");
  return out;
}

const SunChannelMatrices& engineChannelToXyz() {
  static const SunChannelMatrices m =
      parseSunChannelMatrices(readDataTable("sky_colour_matrix.csv"), "sky_colour_matrix.csv");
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
  // The exposure white of each scene: the brightest sky view's Y.
  std::map<std::pair<double, double>, double> white_y;
  for (const ColourSample& s : samples) {
    if (s.kind != "sky") continue;
    double& w = white_y[{s.sun_zenith_deg, s.altitude_m}];
    w = std::max(w, s.xyz.y);
  }
  std::vector<double> lum, de;
  double sum = 0;
  for (const ColourSample& s : samples) {
    if (!(s.xyz.y > 0)) continue;
    // A lit white surface is exposed for itself (its own Y is the white).
    const double wy = s.kind == "white" ? s.xyz.y : white_y[{s.sun_zenith_deg, s.altitude_m}];
    const ViewError v = viewError(matrixFor(s), s, wy);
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

ConversionError conversionError(const SunChannelMatrices& m, const std::vector<ColourSample>& samples) {
  return pooledError([&](const ColourSample& s) { return channelMatrixAt(m, s.sun_zenith_deg); }, samples);
}

}  // namespace sky::model
