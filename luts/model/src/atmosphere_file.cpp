#include "sky/model/atmosphere_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sky/model/resources.h"
#include "sky/model/spectral_tables.h"

namespace sky::model {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + " " + what);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double getNumber(const json& j, const std::string& key, const std::string& field) {
  if (!j.contains(key)) fail(field + "." + key, "missing (a number is required)");
  if (!j[key].is_number()) fail(field + "." + key, "must be a number");
  return j[key].get<double>();
}

std::vector<double> getNumbers(const json& j, const std::string& key, const std::string& field) {
  if (!j.contains(key) || !j[key].is_array()) fail(field + "." + key, "missing (an array of numbers is required)");
  std::vector<double> out;
  for (const auto& v : j[key]) {
    if (!v.is_number()) fail(field + "." + key, "must contain only numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

// SPECTRUM (see the header) sampled at `wl`.
Spectrum parseSpectrum(const json& j, const std::vector<double>& wl, const std::string& field) {
  if (j.is_number()) return Spectrum(wl.size(), j.get<double>());
  if (!j.is_object()) fail(field, "must be a number or an object with constant|power_law|table|values");
  int kinds = 0;
  for (const char* k : {"constant", "power_law", "table", "values"}) kinds += j.contains(k) ? 1 : 0;
  if (kinds != 1) fail(field, "needs exactly one of constant, power_law, table, values");
  Spectrum s;
  if (j.contains("constant")) {
    s.assign(wl.size(), getNumber(j, "constant", field));
  } else if (j.contains("power_law")) {
    const json& p = j["power_law"];
    const std::string f = field + ".power_law";
    const double v = getNumber(p, "at_reference", f);
    const double l0 = getNumber(p, "reference_nm", f);
    const double e = getNumber(p, "exponent", f);
    if (!(l0 > 0)) fail(f + ".reference_nm", "must be > 0, got " + num(l0));
    // sigma(l) = v (l / l0)^e: Rayleigh e = -4, an Angstrom law e = -alpha.
    for (double l : wl) s.push_back(v * std::pow(l / l0, e));
  } else if (j.contains("table")) {
    const json& t = j["table"];
    const std::string f = field + ".table";
    if (!t.contains("name") || !t["name"].is_string()) fail(f + ".name", "missing (a table name)");
    if (!t.contains("column") || !t["column"].is_string()) fail(f + ".column", "missing (a column name)");
    double hold_lo = 0, hold_hi = 0;
    if (t.contains("hold_nm")) {
      const auto h = getNumbers(t, "hold_nm", f);
      if (h.size() != 2) fail(f + ".hold_nm", "must be [lo, hi]");
      hold_lo = h[0];
      hold_hi = h[1];
    }
    const SampledSpectrum& table = tabulatedSpectrum(t["name"].get<std::string>(),
                                                     t["column"].get<std::string>());
    s = interpolateSpectrum(table, wl, field, hold_lo, hold_hi);
  } else {
    const json& v = j["values"];
    const std::string f = field + ".values";
    SampledSpectrum table{"inline", field, getNumbers(v, "wavelengths_nm", f), getNumbers(v, "values", f)};
    if (table.wavelengths_nm.size() != table.values.size() || table.values.empty())
      fail(f, "wavelengths_nm and values must have the same non-zero length");
    for (size_t i = 1; i < table.wavelengths_nm.size(); ++i)
      if (!(table.wavelengths_nm[i] > table.wavelengths_nm[i - 1]))
        fail(f + ".wavelengths_nm", "must be strictly increasing");
    s = interpolateSpectrum(table, wl, field);
  }
  if (j.contains("scale")) {
    const double k = getNumber(j, "scale", field);
    for (double& v : s) v *= k;
  }
  return s;
}

DensityProfile parseDensity(const json& j, const std::string& field) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    fail(field + ".type", "missing (allowed: exponential, constant, layers, grid)");
  const std::string type = j["type"].get<std::string>();
  DensityProfile p;
  if (type == "exponential") {
    p.kind = DensityProfile::Kind::Exponential;
    p.scale_height_m = getNumber(j, "scale_height_m", field);
  } else if (type == "constant") {
    p.kind = DensityProfile::Kind::Constant;
  } else if (type == "layers") {
    p.kind = DensityProfile::Kind::Layers;
    p.layer_altitude_m = getNumbers(j, "altitude_m", field);
    p.layer_density = getNumbers(j, "density", field);
  } else if (type == "grid") {
    p.kind = DensityProfile::Kind::Grid;
    auto g = std::make_shared<DensityGrid>();
    g->nx = static_cast<int>(getNumber(j, "nx", field));
    g->ny = static_cast<int>(getNumber(j, "ny", field));
    g->nz = static_cast<int>(getNumber(j, "nz", field));
    const auto lo = getNumbers(j, "lo_m", field), hi = getNumbers(j, "hi_m", field);
    if (lo.size() != 3) fail(field + ".lo_m", "must be [x, y, z]");
    if (hi.size() != 3) fail(field + ".hi_m", "must be [x, y, z]");
    g->lo = {lo[0], lo[1], lo[2]};
    g->hi = {hi[0], hi[1], hi[2]};
    g->values = getNumbers(j, "values", field);
    p.grid = g;
  } else {
    fail(field + ".type", "unknown '" + type + "' (allowed: exponential, constant, layers, grid)");
  }
  return p;
}

PhaseFunction parsePhase(const json& j, const std::string& field) {
  PhaseFunction p;
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    fail(field + ".type", "missing (a phase function type)");
  const std::string type = j["type"].get<std::string>();
  using K = PhaseFunction::Kind;
  bool found = false;
  std::string allowed;
  for (K k : {K::Uniform, K::Rayleigh, K::HenyeyGreenstein, K::CornetteShanks, K::TwoLobeHG,
              K::JendersieDeon}) {
    allowed += (allowed.empty() ? "" : ", ") + phaseName(k);
    if (phaseName(k) == type) {
      p.kind = k;
      found = true;
    }
  }
  if (!found) fail(field + ".type", "unknown '" + type + "' (allowed: " + allowed + ")");
  if (j.contains("g")) p.g = getNumber(j, "g", field);
  if (j.contains("g_back")) p.g_back = getNumber(j, "g_back", field);
  if (j.contains("weight")) p.weight = getNumber(j, "weight", field);
  if (j.contains("diameter_um")) p.diameter_um = getNumber(j, "diameter_um", field);
  return p;
}

json spectrumToJson(const Spectrum& s, const std::vector<double>& wl) {
  return json{{"values", {{"wavelengths_nm", wl}, {"values", s}}}};
}

json densityToJson(const DensityProfile& p) {
  switch (p.kind) {
    case DensityProfile::Kind::Constant:
      return {{"type", "constant"}};
    case DensityProfile::Kind::Exponential:
      return {{"type", "exponential"}, {"scale_height_m", p.scale_height_m}};
    case DensityProfile::Kind::Layers:
      return {{"type", "layers"}, {"altitude_m", p.layer_altitude_m}, {"density", p.layer_density}};
    case DensityProfile::Kind::Grid:
      break;
  }
  const DensityGrid& g = *p.grid;
  return {{"type", "grid"}, {"nx", g.nx}, {"ny", g.ny}, {"nz", g.nz},
          {"lo_m", {g.lo.x, g.lo.y, g.lo.z}}, {"hi_m", {g.hi.x, g.hi.y, g.hi.z}},
          {"values", g.values}};
}

void checkSpectrum(const Spectrum& s, size_t n, const std::string& field, double lo, double hi,
                   const std::vector<double>& wl) {
  if (s.size() != n) fail(field, "needs one value per wavelength (" + std::to_string(n) + ")");
  for (size_t i = 0; i < n; ++i)
    if (!(s[i] >= lo && s[i] <= hi))
      fail(field, "must be in [" + num(lo) + ", " + (std::isinf(hi) ? std::string("inf") : num(hi)) +
                      "], got " + num(s[i]) + " at " + num(wl[i]) + " nm");
}

void validateDensity(const DensityProfile& p, const std::string& field) {
  switch (p.kind) {
    case DensityProfile::Kind::Constant:
      return;
    case DensityProfile::Kind::Exponential:
      if (!(p.scale_height_m > 0 && std::isfinite(p.scale_height_m)))
        fail(field + ".scale_height_m", "must be > 0, got " + num(p.scale_height_m));
      return;
    case DensityProfile::Kind::Layers: {
      const auto& a = p.layer_altitude_m;
      if (a.size() < 2 || a.size() != p.layer_density.size())
        fail(field, "layers need >= 2 points and as many densities as altitudes");
      for (size_t i = 1; i < a.size(); ++i)
        if (!(a[i] > a[i - 1])) fail(field + ".altitude_m", "must be strictly increasing");
      for (double d : p.layer_density)
        if (!(d >= 0 && std::isfinite(d))) fail(field + ".density", "must be >= 0, got " + num(d));
      return;
    }
    case DensityProfile::Kind::Grid: {
      if (!p.grid) fail(field, "grid profile without a grid");
      const DensityGrid& g = *p.grid;
      if (g.nx < 1 || g.ny < 1 || g.nz < 1) fail(field, "nx, ny, nz must be >= 1");
      if (g.values.size() != static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny) * static_cast<size_t>(g.nz))
        fail(field + ".values", "must have nx*ny*nz entries");
      if (!(g.hi.x > g.lo.x && g.hi.y > g.lo.y && g.hi.z > g.lo.z)) fail(field, "hi_m must exceed lo_m on every axis");
      for (double v : g.values)
        if (!(v >= 0 && std::isfinite(v))) fail(field + ".values", "must be >= 0, got " + num(v));
      return;
    }
  }
}

}  // namespace

void validateWavelengths(const std::vector<double>& wl) {
  if (wl.empty()) fail("--wavelengths", "at least one wavelength is required");
  for (double l : wl)
    if (!(l > 0 && std::isfinite(l))) fail("--wavelengths", "must be > 0 nm, got " + num(l));
}

void validateAtmosphere(const Atmosphere& a) {
  validateWavelengths(a.wavelengths_nm);
  const size_t n = a.wavelengths_nm.size();
  const double inf = INFINITY;
  if (!(a.bottom_radius_m > 0 && std::isfinite(a.bottom_radius_m)))
    fail("bottom_radius_m", "must be > 0, got " + num(a.bottom_radius_m));
  if (!(a.top_radius_m > a.bottom_radius_m && std::isfinite(a.top_radius_m)))
    fail("top_radius_m", "must be > bottom_radius_m (" + num(a.bottom_radius_m) + "), got " + num(a.top_radius_m));
  if (!(a.sun_angular_radius_rad > 0 && a.sun_angular_radius_rad <= 0.5))
    fail("sun_angular_radius_rad", "must be in (0, 0.5], got " + num(a.sun_angular_radius_rad));
  checkSpectrum(a.solar_irradiance, n, "solar_irradiance", 0, inf, a.wavelengths_nm);
  checkSpectrum(a.ground_albedo, n, "ground_albedo", 0, 1, a.wavelengths_nm);
  for (size_t c = 0; c < a.components.size(); ++c) {
    const Component& comp = a.components[c];
    const std::string f = "components[" + std::to_string(c) + "]";
    checkSpectrum(comp.sigma_a, n, f + ".sigma_a", 0, inf, a.wavelengths_nm);
    checkSpectrum(comp.sigma_s, n, f + ".sigma_s", 0, inf, a.wavelengths_nm);
    checkSpectrum(comp.sigma_e, n, f + ".sigma_e", 0, inf, a.wavelengths_nm);
    validateDensity(comp.density, f + ".density");
    try {
      validatePhase(comp.phase);
    } catch (const std::invalid_argument& e) {
      fail(f + ".phase", e.what());
    }
  }
}

Atmosphere atmosphereFromJson(const json& j, const std::vector<double>& wl) {
  validateWavelengths(wl);
  if (!j.is_object()) fail("atmosphere", "must be a JSON object");
  Atmosphere a;
  a.wavelengths_nm = wl;
  a.name = j.value("name", std::string("unnamed"));
  if (j.contains("bottom_radius_m")) a.bottom_radius_m = getNumber(j, "bottom_radius_m", "atmosphere");
  if (j.contains("top_radius_m")) a.top_radius_m = getNumber(j, "top_radius_m", "atmosphere");
  if (j.contains("sun_angular_radius_rad"))
    a.sun_angular_radius_rad = getNumber(j, "sun_angular_radius_rad", "atmosphere");
  if (!j.contains("solar_irradiance")) fail("solar_irradiance", "missing (a SPECTRUM)");
  a.solar_irradiance = parseSpectrum(j["solar_irradiance"], wl, "solar_irradiance");
  a.ground_albedo = j.contains("ground_albedo") ? parseSpectrum(j["ground_albedo"], wl, "ground_albedo")
                                                : Spectrum(wl.size(), 0.0);
  if (!j.contains("components") || !j["components"].is_array()) fail("components", "missing (an array)");
  for (size_t c = 0; c < j["components"].size(); ++c) {
    const json& cj = j["components"][c];
    const std::string f = "components[" + std::to_string(c) + "]";
    Component comp;
    comp.name = cj.value("name", "component" + std::to_string(c));
    const bool by_extinction = cj.contains("extinction");
    if (by_extinction) {
      if (cj.contains("sigma_s") || cj.contains("sigma_a"))
        fail(f, "give either extinction + single_scattering_albedo or sigma_s/sigma_a, not both");
      if (!cj.contains("single_scattering_albedo")) fail(f + ".single_scattering_albedo", "missing (with extinction)");
      const Spectrum ext = parseSpectrum(cj["extinction"], wl, f + ".extinction");
      const Spectrum ssa = parseSpectrum(cj["single_scattering_albedo"], wl, f + ".single_scattering_albedo");
      checkSpectrum(ssa, wl.size(), f + ".single_scattering_albedo", 0, 1, wl);
      // sigma_s = ssa sigma_t, sigma_a = (1 - ssa) sigma_t.
      for (size_t l = 0; l < wl.size(); ++l) {
        comp.sigma_s.push_back(ssa[l] * ext[l]);
        comp.sigma_a.push_back((1 - ssa[l]) * ext[l]);
      }
    } else {
      comp.sigma_s = cj.contains("sigma_s") ? parseSpectrum(cj["sigma_s"], wl, f + ".sigma_s") : Spectrum(wl.size(), 0.0);
      comp.sigma_a = cj.contains("sigma_a") ? parseSpectrum(cj["sigma_a"], wl, f + ".sigma_a") : Spectrum(wl.size(), 0.0);
    }
    comp.sigma_e = cj.contains("sigma_e") ? parseSpectrum(cj["sigma_e"], wl, f + ".sigma_e") : Spectrum(wl.size(), 0.0);
    if (!cj.contains("density")) fail(f + ".density", "missing");
    comp.density = parseDensity(cj["density"], f + ".density");
    comp.phase = cj.contains("phase") ? parsePhase(cj["phase"], f + ".phase") : PhaseFunction{};
    a.components.push_back(comp);
  }
  validateAtmosphere(a);
  return a;
}

json atmosphereToJson(const Atmosphere& a) {
  const auto& wl = a.wavelengths_nm;
  json j;
  j["name"] = a.name;
  j["source"] = "written by sky-ref from atmosphere '" + a.name + "', spectra resolved at its wavelengths";
  j["bottom_radius_m"] = a.bottom_radius_m;
  j["top_radius_m"] = a.top_radius_m;
  j["sun_angular_radius_rad"] = a.sun_angular_radius_rad;
  j["solar_irradiance"] = spectrumToJson(a.solar_irradiance, wl);
  j["ground_albedo"] = spectrumToJson(a.ground_albedo, wl);
  j["components"] = json::array();
  for (const Component& c : a.components) {
    json cj;
    cj["name"] = c.name;
    cj["sigma_s"] = spectrumToJson(c.sigma_s, wl);
    cj["sigma_a"] = spectrumToJson(c.sigma_a, wl);
    cj["sigma_e"] = spectrumToJson(c.sigma_e, wl);
    cj["density"] = densityToJson(c.density);
    cj["phase"] = {{"type", phaseName(c.phase.kind)}, {"g", c.phase.g}, {"g_back", c.phase.g_back},
                   {"weight", c.phase.weight}, {"diameter_um", c.phase.diameter_um}};
    j["components"].push_back(cj);
  }
  return j;
}

Atmosphere loadAtmosphereFile(const std::string& path, const std::vector<double>& wl) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--atmosphere: cannot open '" + path + "'");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw std::invalid_argument("--atmosphere: '" + path + "' is not valid JSON: " + e.what());
  }
  return atmosphereFromJson(j, wl);
}

Atmosphere loadPreset(const std::string& name, const std::vector<double>& wl) {
  std::string text;
  try {
    text = readPresetText(name);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--preset: ") + e.what());
  }
  return atmosphereFromJson(json::parse(text), wl);
}

}  // namespace sky::model
