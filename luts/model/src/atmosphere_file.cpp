#include "sky/model/atmosphere_file.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

#include "sky/model/resources.h"
#include "sky/model/spectral_tables.h"

#include "fields.h"
#include "sky/model/json_text.h"

namespace sky::model {

using nlohmann::json;

namespace {

namespace fields = sky::model::fields;
using fields::Range;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

std::string num(double v) { return fields::numberText(v); }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

Range R(const Bounds& b) { return {b.lo, b.hi}; }
constexpr Range kAnyNumber{-DBL_MAX, DBL_MAX};

// "[0, 1] m^-1", or "any finite number" for kAnyNumber.
std::string rangeText(const Range& r, const char* unit) {
  if (r.lo == kAnyNumber.lo && r.hi == kAnyNumber.hi) return "any finite number";
  return r.text() + (unit[0] ? std::string(" ") + unit : std::string());
}

// An object whose keys are all in `allowed` (a misspelt key is an error, as in scene files).
const json& object(const json& j, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!j.is_object()) fail((path.empty() ? std::string("the atmosphere") : path) + " must be an object (got " + jsonValueText(j) + ")");
  for (const auto& [k, v] : j.items()) {
    (void)v;
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || k == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) fail("unknown field " + join(path.empty() ? "atmosphere" : path, printableKey(k)) + " (allowed: " + list + ")");
  }
  return j;
}

// A required or optional number; any finite double unless `r` is given (the physical bounds are
// checked on the resolved values by validateAtmosphere, so this only checks the JSON type).
double number(const json& j, const std::string& key, const std::string& path, const Range& r = kAnyNumber,
              const char* unit = "") {
  const std::string p = join(path, key);
  if (!j.contains(key)) fail(p + " is missing (a number in " + rangeText(r, unit) + ")");
  const json& v = j[key];
  if (!v.is_number()) fail(p + " must be a number in " + rangeText(r, unit) + " (got " + jsonValueText(v) + ")");
  const double x = v.get<double>();
  if (!r.contains(x)) fail(p + " must be in " + rangeText(r, unit) + " (got " + num(x) + ")");
  return x;
}

long long integer(const json& j, const std::string& key, const std::string& path, long long lo, long long hi) {
  const std::string p = join(path, key);
  if (!j.contains(key)) {
    fail(p + " is missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
  }
  return fields::readInteger(j[key], p, lo, hi);
}

std::string text(const json& j, const std::string& key, const std::string& path) {
  const std::string p = join(path, key);
  if (!j.contains(key)) fail(p + " is missing (a string)");
  if (!j[key].is_string()) fail(p + " must be a string (got " + jsonValueText(j[key]) + ")");
  return j[key].get<std::string>();
}

std::vector<double> numbers(const json& j, const std::string& key, const std::string& path, size_t max_size,
                            const Range& r = kAnyNumber, const char* unit = "") {
  const std::string p = join(path, key);
  if (!j.contains(key) || !j[key].is_array() || j[key].empty() || j[key].size() > max_size) {
    fail(p + " must be an array of 1 to " + std::to_string(max_size) + " numbers in " + rangeText(r, unit) + " (got " +
         (j.contains(key) ? jsonValueText(j[key]) : std::string("nothing")) + ")");
  }
  std::vector<double> out;
  for (size_t i = 0; i < j[key].size(); ++i) {
    const json& v = j[key][i];
    const std::string pi = p + "[" + std::to_string(i) + "]";
    if (!v.is_number()) fail(pi + " must be a number in " + rangeText(r, unit) + " (got " + jsonValueText(v) + ")");
    const double x = v.get<double>();
    if (!r.contains(x)) fail(pi + " must be in " + rangeText(r, unit) + " (got " + num(x) + ")");
    out.push_back(x);
  }
  return out;
}

void strictlyIncreasing(const std::vector<double>& v, const std::string& path) {
  for (size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) {
      fail(path + " must be strictly increasing (got " + num(v[i - 1]) + " then " + num(v[i]) + " at [" +
           std::to_string(i) + "])");
    }
  }
}

// SPECTRUM (see the header) sampled at `wl`. The values' physical bounds are checked by
// validateAtmosphere on the result; here the shapes, types and the parameters' own domains.
Spectrum parseSpectrum(const json& j, const std::vector<double>& wl, const std::string& field) {
  if (j.is_number()) return Spectrum(wl.size(), j.get<double>());
  if (!j.is_object()) {
    fail(field + " must be a number or an object with constant|power_law|table|values (got " + jsonValueText(j) + ")");
  }
  object(j, field, {"constant", "power_law", "table", "values", "scale"});
  int kinds = 0;
  for (const char* k : {"constant", "power_law", "table", "values"}) kinds += j.contains(k) ? 1 : 0;
  if (kinds != 1) fail(field + " needs exactly one of constant, power_law, table, values (got " + std::to_string(kinds) + ")");
  Spectrum s;
  if (j.contains("constant")) {
    s.assign(wl.size(), number(j, "constant", field));
  } else if (j.contains("power_law")) {
    const std::string f = field + ".power_law";
    const json& p = object(j["power_law"], f, {"at_reference", "reference_nm", "exponent"});
    const double v = number(p, "at_reference", f);
    const double l0 = number(p, "reference_nm", f, R(limits::kWavelengthNm), "nm");
    const double e = number(p, "exponent", f, R(limits::kPowerLawExponent));
    // sigma(l) = v (l / l0)^e: Rayleigh e = -4, an Angstrom law e = -alpha.
    for (double l : wl) s.push_back(v * std::pow(l / l0, e));
  } else if (j.contains("table")) {
    const std::string f = field + ".table";
    const json& t = object(j["table"], f, {"name", "column", "hold_nm"});
    const std::string name = text(t, "name", f), column = text(t, "column", f);
    double hold_lo = 0, hold_hi = 0;
    if (t.contains("hold_nm")) {
      const auto h = numbers(t, "hold_nm", f, 2, R(limits::kWavelengthNm), "nm");
      if (h.size() != 2 || !(h[0] < h[1])) fail(f + ".hold_nm must be [lo, hi] with lo < hi (got " + jsonValueText(t["hold_nm"]) + ")");
      hold_lo = h[0];
      hold_hi = h[1];
    }
    try {
      s = interpolateSpectrum(tabulatedSpectrum(name, column), wl, field, hold_lo, hold_hi);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      fail(what.rfind(field, 0) == 0 ? what : f + ": " + what);
    }
  } else {
    const std::string f = field + ".values";
    const json& v = object(j["values"], f, {"wavelengths_nm", "values"});
    SampledSpectrum table{"inline", field, numbers(v, "wavelengths_nm", f, limits::kMaxTableSamples, R(limits::kWavelengthNm), "nm"),
                          numbers(v, "values", f, limits::kMaxTableSamples)};
    if (table.wavelengths_nm.size() != table.values.size()) {
      fail(f + ".values must have as many entries as " + f + ".wavelengths_nm (" +
           std::to_string(table.wavelengths_nm.size()) + ", got " + std::to_string(table.values.size()) + ")");
    }
    strictlyIncreasing(table.wavelengths_nm, f + ".wavelengths_nm");
    s = interpolateSpectrum(table, wl, field);
  }
  if (j.contains("scale")) {
    const double k = number(j, "scale", field);
    for (double& v : s) v *= k;
  }
  return s;
}

DensityProfile parseDensity(const json& j, const std::string& field) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    fail(field + ".type must be exponential|constant|layers|grid (got " +
         (j.is_object() && j.contains("type") ? jsonValueText(j["type"]) : jsonValueText(j)) + ")");
  }
  const std::string type = j["type"].get<std::string>();
  DensityProfile p;
  if (type == "exponential") {
    object(j, field, {"type", "scale_height_m"});
    p.kind = DensityProfile::Kind::Exponential;
    p.scale_height_m = number(j, "scale_height_m", field, R(limits::kScaleHeightM), "m");
  } else if (type == "constant") {
    object(j, field, {"type"});
    p.kind = DensityProfile::Kind::Constant;
  } else if (type == "layers") {
    object(j, field, {"type", "altitude_m", "density"});
    p.kind = DensityProfile::Kind::Layers;
    p.layer_altitude_m = numbers(j, "altitude_m", field, limits::kMaxLayers, R(limits::kLayerAltitudeM), "m");
    p.layer_density = numbers(j, "density", field, limits::kMaxLayers, R(limits::kDensity));
  } else if (type == "grid") {
    object(j, field, {"type", "nx", "ny", "nz", "lo_m", "hi_m", "values"});
    p.kind = DensityProfile::Kind::Grid;
    auto g = std::make_shared<DensityGrid>();
    g->nx = static_cast<int>(integer(j, "nx", field, 1, limits::kMaxGridSide));
    g->ny = static_cast<int>(integer(j, "ny", field, 1, limits::kMaxGridSide));
    g->nz = static_cast<int>(integer(j, "nz", field, 1, limits::kMaxGridSide));
    const auto lo = numbers(j, "lo_m", field, 3, R(limits::kGridCornerM), "m");
    const auto hi = numbers(j, "hi_m", field, 3, R(limits::kGridCornerM), "m");
    if (lo.size() != 3) fail(field + ".lo_m must be [x, y, z] (got " + jsonValueText(j["lo_m"]) + ")");
    if (hi.size() != 3) fail(field + ".hi_m must be [x, y, z] (got " + jsonValueText(j["hi_m"]) + ")");
    g->lo = {lo[0], lo[1], lo[2]};
    g->hi = {hi[0], hi[1], hi[2]};
    const size_t n = static_cast<size_t>(g->nx) * static_cast<size_t>(g->ny) * static_cast<size_t>(g->nz);
    if (!j["values"].is_array() || j["values"].size() != n) {
      fail(field + ".values must be an array of nx*ny*nz = " + std::to_string(n) + " numbers (got " +
           (j["values"].is_array() ? std::to_string(j["values"].size()) + " entries" : jsonValueText(j["values"])) + ")");
    }
    g->values = numbers(j, "values", field, n, R(limits::kDensity));
    p.grid = g;
  } else {
    fail(field + ".type must be exponential|constant|layers|grid (got '" + printableKey(type) + "')");
  }
  return p;
}

PhaseFunction parsePhase(const json& j, const std::string& field) {
  PhaseFunction p;
  std::string allowed;
  using K = PhaseFunction::Kind;
  const K kinds[] = {K::Uniform, K::Rayleigh, K::HenyeyGreenstein, K::CornetteShanks, K::TwoLobeHG, K::JendersieDeon};
  for (K k : kinds) allowed += (allowed.empty() ? "" : "|") + phaseName(k);
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    fail(field + ".type must be " + allowed + " (got " +
         (j.is_object() && j.contains("type") ? jsonValueText(j["type"]) : jsonValueText(j)) + ")");
  }
  object(j, field, {"type", "g", "g_back", "weight", "diameter_um"});
  const std::string type = j["type"].get<std::string>();
  bool found = false;
  for (K k : kinds) {
    if (phaseName(k) == type) {
      p.kind = k;
      found = true;
    }
  }
  if (!found) fail(field + ".type must be " + allowed + " (got '" + printableKey(type) + "')");
  if (j.contains("g")) p.g = number(j, "g", field, R(limits::kAsymmetry));
  if (j.contains("g_back")) p.g_back = number(j, "g_back", field, R(limits::kAsymmetry));
  if (j.contains("weight")) p.weight = number(j, "weight", field, {0, 1});
  if (j.contains("diameter_um")) p.diameter_um = number(j, "diameter_um", field, {0, 50}, "um");
  return p;
}

// An inline table, wavelengths increasing (the reader requires it; the channel order 680, 550,
// 440 is not), each wavelength once.
json spectrumToJson(const Spectrum& s, const std::vector<double>& wl) {
  std::vector<std::pair<double, double>> samples;
  for (size_t i = 0; i < wl.size() && i < s.size(); ++i) samples.emplace_back(wl[i], s[i]);
  std::sort(samples.begin(), samples.end());
  std::vector<double> w, v;
  for (const auto& [l, x] : samples) {
    if (!w.empty() && w.back() == l) continue;
    w.push_back(l);
    v.push_back(x);
  }
  return json{{"values", {{"wavelengths_nm", w}, {"values", v}}}};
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

void checkSpectrum(const Spectrum& s, size_t n, const std::string& field, const Range& r, const char* unit,
                   const std::vector<double>& wl) {
  if (s.size() != n) fail(field + " needs one value per wavelength (" + std::to_string(n) + ", got " + std::to_string(s.size()) + ")");
  for (size_t i = 0; i < n; ++i) {
    if (!r.contains(s[i])) {
      fail(field + " must be in " + rangeText(r, unit) + " (got " + num(s[i]) + " at " + num(wl[i]) + " nm)");
    }
  }
}

void checkValue(double v, const std::string& field, const Range& r, const char* unit) {
  if (!r.contains(v)) fail(field + " must be in " + rangeText(r, unit) + " (got " + num(v) + ")");
}

void validateDensity(const DensityProfile& p, const std::string& field) {
  switch (p.kind) {
    case DensityProfile::Kind::Constant:
      return;
    case DensityProfile::Kind::Exponential:
      checkValue(p.scale_height_m, field + ".scale_height_m", R(limits::kScaleHeightM), "m");
      return;
    case DensityProfile::Kind::Layers: {
      const auto& a = p.layer_altitude_m;
      if (a.size() < 2 || a.size() > limits::kMaxLayers || a.size() != p.layer_density.size()) {
        fail(field + " layers need 2 to " + std::to_string(limits::kMaxLayers) +
             " points and as many densities as altitudes (got " + std::to_string(a.size()) + " altitudes, " +
             std::to_string(p.layer_density.size()) + " densities)");
      }
      for (size_t i = 0; i < a.size(); ++i) {
        checkValue(a[i], field + ".altitude_m[" + std::to_string(i) + "]", R(limits::kLayerAltitudeM), "m");
      }
      strictlyIncreasing(a, field + ".altitude_m");
      for (size_t i = 0; i < a.size(); ++i) {
        checkValue(p.layer_density[i], field + ".density[" + std::to_string(i) + "]", R(limits::kDensity), "");
      }
      return;
    }
    case DensityProfile::Kind::Grid: {
      if (!p.grid) fail(field + " is a grid profile without a grid");
      const DensityGrid& g = *p.grid;
      const int side = limits::kMaxGridSide;
      if (g.nx < 1 || g.ny < 1 || g.nz < 1 || g.nx > side || g.ny > side || g.nz > side) {
        fail(field + ".nx, ny, nz must be in [1, " + std::to_string(side) + "] (got " + std::to_string(g.nx) + ", " +
             std::to_string(g.ny) + ", " + std::to_string(g.nz) + ")");
      }
      if (g.values.size() != static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny) * static_cast<size_t>(g.nz)) {
        fail(field + ".values must have nx*ny*nz entries (got " + std::to_string(g.values.size()) + ")");
      }
      const double lo[3] = {g.lo.x, g.lo.y, g.lo.z}, hi[3] = {g.hi.x, g.hi.y, g.hi.z};
      for (int k = 0; k < 3; ++k) {
        checkValue(lo[k], field + ".lo_m[" + std::to_string(k) + "]", R(limits::kGridCornerM), "m");
        checkValue(hi[k], field + ".hi_m[" + std::to_string(k) + "]", R(limits::kGridCornerM), "m");
        if (!(hi[k] > lo[k])) {
          fail(field + ".hi_m[" + std::to_string(k) + "] must exceed lo_m[" + std::to_string(k) + "] (got " +
               num(hi[k]) + " <= " + num(lo[k]) + ")");
        }
      }
      for (size_t i = 0; i < g.values.size(); ++i) {
        checkValue(g.values[i], field + ".values[" + std::to_string(i) + "]", R(limits::kDensity), "");
      }
      return;
    }
  }
}

void validatePhaseLimits(const PhaseFunction& p, const std::string& field) {
  using K = PhaseFunction::Kind;
  if (p.kind == K::HenyeyGreenstein || p.kind == K::CornetteShanks || p.kind == K::TwoLobeHG) {
    checkValue(p.g, field + ".g", R(limits::kAsymmetry), "");
  }
  if (p.kind == K::TwoLobeHG) {
    checkValue(p.g_back, field + ".g_back", R(limits::kAsymmetry), "");
    checkValue(p.weight, field + ".weight", {0, 1}, "");
  }
  if (p.kind == K::JendersieDeon) checkValue(p.diameter_um, field + ".diameter_um", R(limits::kDropletDiameterUm), "um");
  try {
    validatePhase(p);
  } catch (const std::invalid_argument& e) {
    fail(field + ": " + e.what());
  }
}

}  // namespace

void validateWavelengths(const std::vector<double>& wl) {
  if (wl.empty() || wl.size() > limits::kMaxTableSamples) {
    fail("--wavelengths needs 1 to " + std::to_string(limits::kMaxTableSamples) + " wavelengths (got " +
         std::to_string(wl.size()) + ")");
  }
  for (double l : wl) {
    if (!R(limits::kWavelengthNm).contains(l)) {
      fail("--wavelengths must be in " + rangeText(R(limits::kWavelengthNm), "nm") + " (got " + num(l) + ")");
    }
  }
}

void validateAtmosphere(const Atmosphere& a) {
  validateWavelengths(a.wavelengths_nm);
  const size_t n = a.wavelengths_nm.size();
  const auto& wl = a.wavelengths_nm;
  checkValue(a.bottom_radius_m, "bottom_radius_m", R(limits::kBottomRadiusM), "m");
  if (!R(limits::kThicknessM).contains(a.top_radius_m - a.bottom_radius_m)) {
    fail("top_radius_m must lie " + rangeText(R(limits::kThicknessM), "m") + " above bottom_radius_m (" +
         num(a.bottom_radius_m) + " m) (got " + num(a.top_radius_m) + ", " + num(a.top_radius_m - a.bottom_radius_m) +
         " m above)");
  }
  checkValue(a.sun_angular_radius_rad, "sun_angular_radius_rad", R(limits::kSunAngularRadiusRad), "rad");
  checkSpectrum(a.solar_irradiance, n, "solar_irradiance", R(limits::kSolarIrradiance), "W m^-2 nm^-1", wl);
  checkSpectrum(a.ground_albedo, n, "ground_albedo", {0, 1}, "", wl);
  if (a.components.size() > limits::kMaxComponents) {
    fail("components must hold at most " + std::to_string(limits::kMaxComponents) + " entries (got " +
         std::to_string(a.components.size()) + ")");
  }
  for (size_t c = 0; c < a.components.size(); ++c) {
    const Component& comp = a.components[c];
    const std::string f = "components[" + std::to_string(c) + "]";
    checkSpectrum(comp.sigma_a, n, f + ".sigma_a", R(limits::kCoefficientPerM), "m^-1", wl);
    checkSpectrum(comp.sigma_s, n, f + ".sigma_s", R(limits::kCoefficientPerM), "m^-1", wl);
    checkSpectrum(comp.sigma_e, n, f + ".sigma_e", R(limits::kEmission), "W m^-3 sr^-1 nm^-1", wl);
    validateDensity(comp.density, f + ".density");
    validatePhaseLimits(comp.phase, f + ".phase");
  }
}

Atmosphere atmosphereFromJson(const json& j, const std::vector<double>& wl) {
  validateWavelengths(wl);
  object(j, "", {"name", "source", "bottom_radius_m", "top_radius_m", "sun_angular_radius_rad", "solar_irradiance",
                 "ground_albedo", "components"});
  Atmosphere a;
  a.wavelengths_nm = wl;
  a.name = j.contains("name") ? text(j, "name", "") : std::string("unnamed");
  if (j.contains("source")) text(j, "source", "");
  if (j.contains("bottom_radius_m")) a.bottom_radius_m = number(j, "bottom_radius_m", "", R(limits::kBottomRadiusM), "m");
  if (j.contains("top_radius_m")) a.top_radius_m = number(j, "top_radius_m", "");
  if (j.contains("sun_angular_radius_rad")) {
    a.sun_angular_radius_rad = number(j, "sun_angular_radius_rad", "", R(limits::kSunAngularRadiusRad), "rad");
  }
  if (!j.contains("solar_irradiance")) fail("solar_irradiance is missing (a SPECTRUM in W m^-2 nm^-1)");
  a.solar_irradiance = parseSpectrum(j["solar_irradiance"], wl, "solar_irradiance");
  a.ground_albedo = j.contains("ground_albedo") ? parseSpectrum(j["ground_albedo"], wl, "ground_albedo")
                                                : Spectrum(wl.size(), 0.0);
  if (!j.contains("components") || !j["components"].is_array()) {
    fail("components must be an array of components (got " +
         (j.contains("components") ? jsonValueText(j["components"]) : std::string("nothing")) + ")");
  }
  const json& components = j["components"];
  if (components.size() > limits::kMaxComponents) {
    fail("components must hold at most " + std::to_string(limits::kMaxComponents) + " entries (got " +
         std::to_string(components.size()) + ")");
  }
  for (size_t c = 0; c < components.size(); ++c) {
    const std::string f = "components[" + std::to_string(c) + "]";
    const json& cj = object(components[c], f, {"name", "sigma_s", "sigma_a", "sigma_e", "extinction",
                                               "single_scattering_albedo", "density", "phase"});
    Component comp;
    comp.name = cj.contains("name") ? text(cj, "name", f) : "component" + std::to_string(c);
    const bool by_extinction = cj.contains("extinction");
    if (by_extinction) {
      if (cj.contains("sigma_s") || cj.contains("sigma_a")) {
        fail(f + " gives extinction and sigma_s/sigma_a: give extinction + single_scattering_albedo or sigma_s/sigma_a");
      }
      if (!cj.contains("single_scattering_albedo")) fail(f + ".single_scattering_albedo is missing (with extinction)");
      const Spectrum ext = parseSpectrum(cj["extinction"], wl, f + ".extinction");
      checkSpectrum(ext, wl.size(), f + ".extinction", R(limits::kCoefficientPerM), "m^-1", wl);
      const Spectrum ssa = parseSpectrum(cj["single_scattering_albedo"], wl, f + ".single_scattering_albedo");
      checkSpectrum(ssa, wl.size(), f + ".single_scattering_albedo", {0, 1}, "", wl);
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
    if (!cj.contains("density")) fail(f + ".density is missing (exponential|constant|layers|grid)");
    comp.density = parseDensity(cj["density"], f + ".density");
    comp.phase = cj.contains("phase") ? parsePhase(cj["phase"], f + ".phase") : PhaseFunction{};
    a.components.push_back(comp);
  }
  validateAtmosphere(a);
  return a;
}

Atmosphere atmosphereFromJsonText(const std::string& text, const std::vector<double>& wl, const std::string& origin) {
  const json j = parseJsonText(text, origin);
  try {
    return atmosphereFromJson(j, wl);
  } catch (const std::invalid_argument& e) {
    // Wavelength errors name the flag that chose them; everything else is the file's.
    const std::string what = e.what();
    if (origin.empty() || what.rfind("--", 0) == 0) throw;
    fail(origin + ": " + what);
  }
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
  return atmosphereFromJsonText(readInputFile("atmosphere file", path), wl, path);
}

Atmosphere loadPreset(const std::string& name, const std::vector<double>& wl) {
  std::string text;
  try {
    text = readPresetText(name);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--preset: ") + e.what());
  }
  return atmosphereFromJsonText(text, wl, "preset " + name);
}

}  // namespace sky::model
