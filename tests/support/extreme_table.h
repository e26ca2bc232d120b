#pragma once
// The extreme table: the stiff and degenerate cases of the sky (issue 11 part 4), defined once
// for the test that gates them (tests/gl/extreme_table_test.cpp, both GL backends) and for the
// benchmark that writes their table into docs/atmosphere.md (`sky-bench --extremes`).
//
// Each case is an atmosphere (a preset, or the earth preset with one field pushed to its limit),
// a camera altitude, a sun zenith angle and a set of views. This file is GL-free (the model and
// the reference only); the GPU side is extreme_table_run.h.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference_cache.h"
#include "reference_queries.h"  // kExtremesW, kExtremesH: the equirect grid

namespace sky::test {

// What a case looks at.
//   Equirect: the half grid of sky_extremes_test (equirect kExtremesW x kExtremesH, the first
//             kExtremesW / 2 columns: azimuth 5..175 deg from the sun, zenith 2.5..177.5 deg).
//   Horizon:  view zenith exactly 90 deg at headings kHorizonHeadingsDeg from the sun (the centre
//             pixel of an odd-sized perspective image, pitch 0).
//   Zenith:   view zenith exactly 0 deg (the centre pixel at pitch 90).
enum class ExtremeViews { Equirect, Horizon, Zenith };
inline const std::vector<double> kHorizonHeadingsDeg = {0.0, 45.0, 90.0, 135.0, 180.0};
// The perspective images of the Horizon / Zenith views: kPointViewSize^2 pixels, fov kPointViewFovDeg;
// the centre pixel's ray is the camera's axis.
inline constexpr int kPointViewSize = 5;
inline constexpr double kPointViewFovDeg = 10.0;

// Error gates (relative error of every compared value, as fractions): the values measured by
// `sky-bench --extremes` + 25% (see kExtremeTable in extreme_table.cpp for the date and commit).
struct ExtremeGate {
  double median = 0, p95 = 0, max = 0;
};

struct ExtremeTableCase {
  std::string name;        // the table's row label
  std::string atmosphere;  // a key of extremeAtmosphereJson (a preset name or an earth variant)
  double altitude_m = 0, sun_zenith_deg = 0;
  ExtremeViews views = ExtremeViews::Equirect;
  // Empty: the error is gated by `gate`. Otherwise the reason it is reported and not gated (the
  // reference is ~0, or the case is refused by validation and its outcome is the message).
  std::string not_gated;
  ExtremeGate gate;
};

// The table. Atmosphere keys: "earth", "hazy-earth", "mars" (luts/atmospheres), and earth
// variants "earth-aerosol-albedo-1", "earth-aerosol-g+0.9999", "earth-aerosol-g-0.9999",
// "earth-0.1%-thick".
const std::vector<ExtremeTableCase>& extremeTable();

// The atmosphere of a key as JSON (the atmosphere file the engine reads and the reference's
// input). Throws std::invalid_argument for an unknown key.
nlohmann::json extremeAtmosphereJson(const std::string& key);
// The preset name for a preset key, "" for a variant (written to a file for the engine).
std::string extremePresetName(const std::string& key);

// The reference queries of a case, in the order the run compares them: Equirect row-major
// (j over kExtremesH, i over kExtremesW / 2), Horizon per heading, Zenith one.
std::vector<ReferenceQuery> extremeCaseQueries(const ExtremeTableCase& c);

// The reference radiance (the converged all-orders solver, through the reference cache) for
// every case: result[k][q][channel] for case k, query q. One solver per atmosphere, its cases'
// queries in one cache file "extreme-table-<key>"; the earth equirect cases that
// sky_extremes_test also has (kExtremeCases) read that test's rows ("sky-extremes-earth"). A case whose atmosphere the model refuses gets
// no rows and its message in `refusals[k]` (empty otherwise). With `only` non-empty, the solver
// runs for those atmosphere keys only (the others get no rows; refusals are found for all).
// With `cached_only`, an atmosphere whose answer is not in the cache is skipped too (its cases
// get no rows and `uncached[k]` true) instead of running its solver.
// A case whose atmosphere the reference solver refuses (a phase lobe narrower than its direction
// grid) gets no rows and the solver's message in `unreferenced[k]`.
struct ExtremeReference {
  std::vector<std::vector<std::vector<double>>> radiance;
  std::vector<std::string> refusals;
  std::vector<bool> uncached;
  std::vector<std::string> unreferenced;
};
ExtremeReference extremeTableReference(const std::vector<ExtremeTableCase>& cases,
                                       const std::vector<std::string>& only = {}, bool cached_only = false);
// The table's atmosphere keys, each once, in table order.
std::vector<std::string> extremeAtmosphereKeys(const std::vector<ExtremeTableCase>& cases);

// The queries of "extreme-table-<key>" (the cases of `key` not shared with kExtremeCases), for
// the cache fixture (reference_cache_fill).
std::vector<ReferenceQuery> extremeAtmosphereQueries(const std::vector<ExtremeTableCase>& cases,
                                                     const std::string& key);
std::string extremeCacheName(const std::string& key);

// Relative-error statistics as the accuracy tests take them: median = rel[n / 2],
// p95 = rel[floor(0.95 (n - 1))], max.
struct ExtremeErrorStats {
  size_t count = 0;
  double median = 0, p95 = 0, max = 0;
};
ExtremeErrorStats extremeErrorStats(std::vector<double> rel);

}  // namespace sky::test
