#include "extreme_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "reference_queries.h"
#include "sky/model/atmosphere_file.h"
#include "sky/model/resources.h"

namespace sky::test {
namespace {

const std::vector<std::string> kPresets = {"earth", "hazy-earth", "mars"};

// The earth preset's aerosol ("mie": Cornette-Shanks g 0.8, single-scattering albedo 0.9).
nlohmann::json& earthAerosol(nlohmann::json& j) {
  for (nlohmann::json& c : j["components"]) {
    if (c["name"] == "mie") return c;
  }
  throw std::logic_error("the earth preset has no 'mie' component");
}

// Every altitude of the earth preset scaled by `s` (top, scale heights, layer breakpoints) and
// every coefficient by 1 / s, so each optical depth stays the same: the same atmosphere made
// thinner, not emptier.
void scaleThickness(nlohmann::json& j, double s) {
  const double bottom = j["bottom_radius_m"].get<double>();
  j["top_radius_m"] = bottom + s * (j["top_radius_m"].get<double>() - bottom);
  for (nlohmann::json& c : j["components"]) {
    nlohmann::json& d = c["density"];
    if (d["type"] == "exponential") d["scale_height_m"] = s * d["scale_height_m"].get<double>();
    if (d["type"] == "layers") {
      for (nlohmann::json& a : d["altitude_m"]) a = s * a.get<double>();
    }
    for (const char* field : {"sigma_s", "sigma_a", "extinction"}) {
      if (!c.contains(field)) continue;
      nlohmann::json& v = c[field];
      if (v.is_number()) {
        v = v.get<double>() / s;
      } else {
        v["scale"] = v.value("scale", 1.0) / s;
      }
    }
  }
}

// Gates: the relative error measured on 2026-12-25 (`sky-bench --extremes`, docs/atmosphere.md),
// llvmpipe, EGL and OSMesa measured the same, times 1.25: the multiple-scattering and irradiance
// LUTs' sqrt altitude axis, 4 explicit orders, the Mie source from the Mie table
// (shaders/atmosphere/ms_directions.glsl), the sky-view LUT folded to azimuth 0-180 deg at 96 x
// 144 texels and 40 steps (lut_mapping.glsl), the entry point from the impact parameter and the
// per-pixel march dense at the ground end, against the orders reference with its geometric
// ground-irradiance interpolation.
ExtremeGate measured(double median, double p95, double max) { return {1.25 * median, 1.25 * p95, 1.25 * max}; }

}  // namespace

const std::vector<ExtremeTableCase>& extremeTable() {
  using V = ExtremeViews;
  const std::string shadow =
      "no point the camera sees is sunlit: the reference is at most 3.8e-14 (2e-13 of the noon sky's brightest "
      "value, zero to rounding), so a relative error says nothing (the GPU's is a few thousand % of that zero)";
  const std::string unreferenced =
      "the orders reference refuses it: the lobe of |g| = 0.9999 (~1e-4 rad) is narrower than its direction grid "
      "integrates (sky-ref says so); finite only";
  static const std::vector<ExtremeTableCase> table = {
      {"sun at the horizon (90)", "earth", 0, 90, V::Equirect, "", measured(0.00192, 0.00381, 0.0243)},
      {"sun 96 (civil twilight)", "earth", 0, 96, V::Equirect, "", measured(0.0018, 0.0044, 0.00909)},
      {"sun 102 (nautical twilight)", "earth", 0, 102, V::Equirect, "", measured(0.0204, 0.0287, 0.0579)},
      {"sun 108 (astronomical twilight)", "earth", 0, 108, V::Equirect, "", measured(0.0133, 0.104, 0.288)},
      {"sun at the zenith (0)", "earth", 0, 0, V::Equirect, "", measured(0.00199, 0.00233, 0.00448)},
      {"sun at the nadir (180)", "earth", 0, 180, V::Equirect, shadow, {}},
      {"camera 1 mm above the ground", "earth", 1e-3, 60, V::Equirect, "", measured(0.000852, 0.00186, 0.00849)},
      {"camera at the atmosphere's top (60 km)", "earth", 60e3, 60, V::Equirect, "", measured(0.00197, 0.00377, 0.0128)},
      {"camera 100 km", "earth", 100e3, 30, V::Equirect, "", measured(0.000612, 0.00121, 0.00157)},
      {"camera 400 km", "earth", 400e3, 60, V::Equirect, "", measured(0.00112, 0.00173, 0.00186)},
      {"camera 36000 km", "earth", 36000e3, 45, V::Equirect, "", measured(0.0011, 0.0033, 0.00598)},
      {"view exactly at the horizon, sun 60", "earth", 0, 60, V::Horizon, "", measured(0.00223, 0.00351, 0.00421)},
      {"view exactly at the horizon, sun 96", "earth", 0, 96, V::Horizon, "", measured(0.00553, 0.0125, 0.013)},
      {"view exactly at the horizon, camera 1 mm, sun 60", "earth", 1e-3, 60, V::Horizon, "", measured(0.00213, 0.00359, 0.00484)},
      {"view exactly at the zenith, sun 60", "earth", 0, 60, V::Zenith, "", measured(0.0015, 0.0015, 0.00162)},
      {"view exactly at the zenith, sun 100", "earth", 0, 100, V::Zenith, "", measured(0.00485, 0.00485, 0.0161)},
      {"hazy-earth preset", "hazy-earth", 0, 60, V::Equirect, "", measured(0.0139, 0.0498, 0.0755)},
      {"mars preset", "mars", 0, 60, V::Equirect, "", measured(0.00113, 0.0239, 0.0495)},
      {"aerosol albedo 1 (no absorption)", "earth-aerosol-albedo-1", 0, 60, V::Equirect, "", measured(0.000849, 0.00198, 0.00878)},
      {"aerosol g +0.9999", "earth-aerosol-g+0.9999", 0, 60, V::Equirect, unreferenced, {}},
      {"aerosol g -0.9999", "earth-aerosol-g-0.9999", 0, 60, V::Equirect, unreferenced, {}},
      {"atmosphere 0.1% thick (top 60 m)", "earth-0.1%-thick", 0, 60, V::Equirect,
       "refused by the atmosphere's validation (thickness below 100 m): the outcome is its message", {}},
  };
  return table;
}

std::string extremePresetName(const std::string& key) {
  return std::find(kPresets.begin(), kPresets.end(), key) != kPresets.end() ? key : "";
}

nlohmann::json extremeAtmosphereJson(const std::string& key) {
  if (!extremePresetName(key).empty()) return nlohmann::json::parse(model::readPresetText(key));
  nlohmann::json j = nlohmann::json::parse(model::readPresetText("earth"));
  j["name"] = key;
  if (key == "earth-aerosol-albedo-1") {
    earthAerosol(j)["single_scattering_albedo"] = 1.0;  // sigma_a = 0
  } else if (key == "earth-aerosol-g+0.9999") {
    earthAerosol(j)["phase"]["g"] = 0.9999;  // model::limits::kAsymmetry.hi
  } else if (key == "earth-aerosol-g-0.9999") {
    earthAerosol(j)["phase"]["g"] = -0.9999;  // kAsymmetry.lo
  } else if (key == "earth-0.1%-thick") {
    scaleThickness(j, 1e-3);  // top 60 m, scale heights 8 m and 1.2 m, ozone 10-25-40 m
  } else {
    throw std::invalid_argument("extreme table: unknown atmosphere '" + key + "'");
  }
  return j;
}

std::vector<ReferenceQuery> extremeCaseQueries(const ExtremeTableCase& c) {
  std::vector<ReferenceQuery> q;
  switch (c.views) {
    case ExtremeViews::Equirect:
      for (int j = 0; j < kExtremesH; ++j) {
        for (int i = 0; i < kExtremesW / 2; ++i) {
          q.push_back({c.altitude_m, c.sun_zenith_deg, 180.0 * (j + 0.5) / kExtremesH, 360.0 * (i + 0.5) / kExtremesW});
        }
      }
      break;
    case ExtremeViews::Horizon:
      for (double heading : kHorizonHeadingsDeg) q.push_back({c.altitude_m, c.sun_zenith_deg, 90.0, heading});
      break;
    case ExtremeViews::Zenith: q.push_back({c.altitude_m, c.sun_zenith_deg, 0.0, 0.0}); break;
  }
  return q;
}

std::string extremeCacheName(const std::string& key) {
  std::string slug = "extreme-table-";
  for (char ch : key) slug += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  return slug;
}

// The index of an earth equirect case in sky_extremes_test's kExtremeCases (the same grid, so
// its reference rows come from that test's cache file), or -1.
static int sharedWithSkyExtremes(const ExtremeTableCase& c) {
  if (c.atmosphere != "earth" || c.views != ExtremeViews::Equirect) return -1;
  for (size_t k = 0; k < kExtremeCases.size(); ++k) {
    if (kExtremeCases[k].altitude_m == c.altitude_m && kExtremeCases[k].sun_zenith_deg == c.sun_zenith_deg) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

std::vector<ReferenceQuery> extremeAtmosphereQueries(const std::vector<ExtremeTableCase>& cases,
                                                     const std::string& key) {
  std::vector<ReferenceQuery> q;
  for (const ExtremeTableCase& c : cases) {
    if (c.atmosphere != key || sharedWithSkyExtremes(c) >= 0) continue;
    const std::vector<ReferenceQuery> part = extremeCaseQueries(c);
    q.insert(q.end(), part.begin(), part.end());
  }
  return q;
}

std::vector<std::string> extremeAtmosphereKeys(const std::vector<ExtremeTableCase>& cases) {
  std::vector<std::string> keys;
  for (const ExtremeTableCase& c : cases) {
    if (std::find(keys.begin(), keys.end(), c.atmosphere) == keys.end()) keys.push_back(c.atmosphere);
  }
  return keys;
}

ExtremeReference extremeTableReference(const std::vector<ExtremeTableCase>& cases,
                                       const std::vector<std::string>& only, bool cached_only) {
  const std::vector<double> wl = {680.0, 550.0, 440.0};  // sky/model/units.h: the channels
  ExtremeReference out;
  out.radiance.resize(cases.size());
  out.refusals.resize(cases.size());
  out.uncached.assign(cases.size(), false);
  out.unreferenced.resize(cases.size());
  std::map<std::string, std::vector<size_t>> by_atmosphere;
  for (size_t k = 0; k < cases.size(); ++k) by_atmosphere[cases[k].atmosphere].push_back(k);
  for (const auto& [key, members] : by_atmosphere) {
    ref::Atmosphere atm;
    try {
      atm = model::atmosphereFromJson(extremeAtmosphereJson(key), wl);
    } catch (const std::invalid_argument& e) {
      for (size_t k : members) out.refusals[k] = e.what();
      continue;
    }
    if (!only.empty() && std::find(only.begin(), only.end(), key) == only.end()) continue;
    const std::vector<ReferenceQuery> queries = extremeAtmosphereQueries(cases, key);
    const bool shares = std::any_of(members.begin(), members.end(),
                                    [&](size_t k) { return sharedWithSkyExtremes(cases[k]) >= 0; });
    if (cached_only && (!referenceCached(atm, queries, extremeCacheName(key)) ||
                        (shares && !referenceCached(atm, extremesQueries(), "sky-extremes-earth")))) {
      for (size_t k : members) out.uncached[k] = true;
      continue;
    }
    std::vector<std::vector<double>> rows;
    try {
      rows = referenceRadiance(atm, queries, extremeCacheName(key));
    } catch (const std::invalid_argument& e) {  // the solver refuses the atmosphere (its message)
      for (size_t k : members) out.unreferenced[k] = e.what();
      continue;
    }
    std::vector<std::vector<double>> shared;
    const size_t per_case = static_cast<size_t>(kExtremesH * (kExtremesW / 2));
    size_t next = 0;
    for (size_t k : members) {
      if (const int s = sharedWithSkyExtremes(cases[k]); s >= 0) {
        if (shared.empty()) shared = referenceRadiance(atm, extremesQueries(), "sky-extremes-earth");
        const auto from = shared.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(s) * per_case);
        out.radiance[k].assign(from, from + static_cast<std::ptrdiff_t>(per_case));
        continue;
      }
      const size_t n = extremeCaseQueries(cases[k]).size();
      out.radiance[k].assign(rows.begin() + static_cast<std::ptrdiff_t>(next),
                             rows.begin() + static_cast<std::ptrdiff_t>(next + n));
      next += n;
    }
  }
  return out;
}

ExtremeErrorStats extremeErrorStats(std::vector<double> rel) {
  ExtremeErrorStats s;
  s.count = rel.size();
  if (rel.empty()) return s;
  std::sort(rel.begin(), rel.end());
  s.median = rel[rel.size() / 2];
  s.p95 = rel[static_cast<size_t>(0.95 * static_cast<double>(rel.size() - 1))];
  s.max = rel.back();
  return s;
}

}  // namespace sky::test
