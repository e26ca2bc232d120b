#include "sky/model/spectral_tables.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "sky/model/resources.h"

namespace sky::model {
namespace {

struct Table {
  std::string source;
  std::map<std::string, SampledSpectrum> columns;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

double parseNumber(const std::string& s, const std::string& where) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": cannot parse number '" + s + "'");
  }
}

std::istringstream openTable(const std::string& file) { return std::istringstream(readDataTable(file)); }

void appendSource(std::string& source, const std::string& line) {
  if (!source.empty()) source += '\n';
  source += line;
}

// CSV with '#' source lines, one header line "lambda_nm,col1,...", then rows.
Table parseCsvTable(const std::string& name, const std::string& file) {
  std::istringstream in = openTable(file);
  Table t;
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      appendSource(t.source, line);
      continue;
    }
    if (header.empty()) {
      header = splitCsv(line);
      continue;
    }
    const auto cells = splitCsv(line);
    if (cells.size() != header.size()) throw std::runtime_error(file + ": ragged row '" + line + "'");
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(parseNumber(c, file));
    rows.push_back(row);
  }
  for (size_t j = 1; j < header.size(); ++j) {
    SampledSpectrum s{name, header[j], {}, {}};
    for (const auto& row : rows) {
      s.wavelengths_nm.push_back(row[0]);
      s.values.push_back(row[j]);
    }
    t.columns[header[j]] = s;
  }
  return t;
}

// ASTM G-173: '#' lines, then whitespace-separated wavelength, ETR, global tilt, direct.
Table parseAstm(const std::string& file) {
  std::istringstream in = openTable(file);
  Table t;
  const char* names[] = {"etr", "global_tilt", "direct_circumsolar"};
  for (const char* n : names) t.columns[n] = SampledSpectrum{"astm_g173", n, {}, {}};
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      appendSource(t.source, line);
      continue;
    }
    std::istringstream ss(line);
    double l = 0, v[3] = {0, 0, 0};
    if (!(ss >> l >> v[0] >> v[1] >> v[2])) throw std::runtime_error(file + ": bad row '" + line + "'");
    for (int k = 0; k < 3; ++k) {
      t.columns[names[k]].wavelengths_nm.push_back(l);
      t.columns[names[k]].values.push_back(v[k]);
    }
  }
  return t;
}

// clear-sky-models inputs: '#' lines and "name = v0 v1 ..." rows, each on its own uniform grid
// (stated in the file's comments and in clear-sky-models' spectrum.h / atmosphere.cc).
Table parseClearSky(const std::string& file) {
  std::istringstream in = openTable(file);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      appendSource(t.source, line);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw std::runtime_error(file + ": bad row '" + line + "'");
    std::string key = line.substr(0, eq);
    key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
    std::istringstream ss(line.substr(eq + 1));
    SampledSpectrum s{"clear_sky_2016", key, {}, {}};
    double v = 0;
    while (ss >> v) s.values.push_back(v);
    double start = 360, step = 10;
    if (key == "solar_W_m2_nm") step = (830.0 - 360.0) / 40.0;  // bin starts 360 + 11.75 i
    for (size_t i = 0; i < s.values.size(); ++i)
      s.wavelengths_nm.push_back(start + step * static_cast<double>(i));
    t.columns[key] = s;
  }
  return t;
}

const std::map<std::string, Table>& allTables() {
  static std::once_flag once;
  static std::map<std::string, Table> tables;
  std::call_once(once, [] {
    tables["bruneton2017"] =
        parseCsvTable("bruneton2017", "bruneton2017_atmosphere_spectral_inputs.csv");
    tables["cie1931"] = parseCsvTable("cie1931", "cie1931_2deg_cmf_5nm.csv");
    tables["astm_g173"] = parseAstm("astm_g173.txt");
    tables["clear_sky_2016"] = parseClearSky("clear_sky_models_atmosphere_inputs.txt");
  });
  return tables;
}

const Table& table(const std::string& name) {
  const auto& all = allTables();
  const auto it = all.find(name);
  if (it == all.end()) {
    std::string names;
    for (const auto& [k, v] : all) names += (names.empty() ? "" : ", ") + k;
    throw std::invalid_argument("unknown table '" + name + "' (allowed: " + names + ")");
  }
  return it->second;
}

}  // namespace

const SampledSpectrum& tabulatedSpectrum(const std::string& table_name, const std::string& column) {
  const Table& t = table(table_name);
  const auto it = t.columns.find(column);
  if (it == t.columns.end()) {
    std::string names;
    for (const auto& [k, v] : t.columns) names += (names.empty() ? "" : ", ") + k;
    throw std::invalid_argument("table " + table_name + " has no column '" + column +
                                "' (allowed: " + names + ")");
  }
  return it->second;
}

std::vector<std::string> tableNames() {
  std::vector<std::string> out;
  for (const auto& [k, v] : allTables()) out.push_back(k);
  return out;
}

std::vector<std::string> tableColumns(const std::string& table_name) {
  std::vector<std::string> out;
  for (const auto& [k, v] : table(table_name).columns) out.push_back(k);
  return out;
}

const std::string& tableSource(const std::string& table_name) { return table(table_name).source; }

double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.size() == 1) return y[0];
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(it - x.begin(), 1)) - 1;
  i = std::min(i, x.size() - 2);
  const double u = (xq - x[i]) / (x[i + 1] - x[i]);
  return y[i] * (1 - u) + y[i + 1] * u;
}

std::vector<double> interpolateSpectrum(const SampledSpectrum& s,
                                        const std::vector<double>& wavelengths_nm,
                                        const std::string& what, double hold_lo_nm,
                                        double hold_hi_nm) {
  if (s.wavelengths_nm.empty()) throw std::invalid_argument(what + ": empty table");
  const double lo = s.wavelengths_nm.front(), hi = s.wavelengths_nm.back();
  const double allowed_lo = hold_lo_nm > 0 ? std::min(hold_lo_nm, lo) : lo;
  const double allowed_hi = hold_hi_nm > 0 ? std::max(hold_hi_nm, hi) : hi;
  std::vector<double> out;
  out.reserve(wavelengths_nm.size());
  for (double l : wavelengths_nm) {
    if (!(l >= allowed_lo && l <= allowed_hi)) {
      std::ostringstream msg;
      msg << what << ": wavelength " << l << " nm is outside the range of table " << s.table
          << " column " << s.column << " (allowed " << allowed_lo << ".." << allowed_hi << " nm)";
      throw std::invalid_argument(msg.str());
    }
    out.push_back(l <= lo ? s.values.front()
                  : l >= hi ? s.values.back()
                            : interpolateLinear(s.wavelengths_nm, s.values, l));
  }
  return out;
}

}  // namespace sky::model
