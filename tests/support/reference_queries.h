#pragma once
// The query sets the GL tests and sky-bench compare against, defined once so that the ctest
// fixture `reference.cache_fill` can answer all of them with one solver precompute before the
// tests run (each test then reads the cache; without the fixture it computes its own).
#include <string>
#include <vector>

#include "reference_cache.h"

namespace sky::test {

// Equirect grid of sky_accuracy_test: kAccuracyW x kAccuracyH capture, first kAccuracyColumns
// columns (azimuth 10..170 deg from the sun), camera altitudes x sun zeniths below.
inline constexpr int kAccuracyW = 18, kAccuracyH = 36, kAccuracyColumns = 9;
inline const std::vector<double> kAccuracyAltitudes = {0.0, 1000.0, 10000.0};
inline const std::vector<double> kAccuracySunZeniths = {0.0, 20.0, 40.0, 60.0, 80.0};
std::vector<ReferenceQuery> accuracyQueries();

// sky_extremes_test: twilight and high cameras, equirect kExtremesW x kExtremesH, first half.
inline constexpr int kExtremesW = 36, kExtremesH = 36;
struct ExtremeCase {
  double altitude_m, sun_zenith_deg;
};
inline const std::vector<ExtremeCase> kExtremeCases = {{0, 90}, {0, 96}, {0, 102}, {0, 108}, {10000, 96},
                                                       {100e3, 30}, {100e3, 95}, {400e3, 60}, {36000e3, 45}};
std::vector<ReferenceQuery> extremesQueries();

// aerial_perspective_lut_test: the camera ray and the surface points at kAerialDistances.
struct AerialCase {
  double camera_altitude_m = 300, heading_deg = 40, pitch_deg = 5, sun_zenith_deg = 55, sun_azimuth_deg = 0;
};
inline const std::vector<double> kAerialDistances = {2000.0, 10000.0, 25000.0};
// queries[0]: from the camera; queries[k + 1]: from the point at kAerialDistances[k] onwards.
std::vector<ReferenceQuery> aerialQueries(const ref::Atmosphere& atm, const AerialCase& c);

// lighting_test: the sky seen from a point, for its SH and irradiance. Per case: 2 x kLightingMu
// Gauss-Legendre zenith cosines (split at the horizon) x kLightingPhi azimuths over 0..180 deg
// from the sun (midpoints; the sky is symmetric about the sun's plane).
inline constexpr int kLightingMu = 12, kLightingPhi = 12;
struct LightingCase {
  double altitude_m, sun_zenith_deg;
};
inline const std::vector<LightingCase> kLightingCases = {{300, 30}, {300, 80}, {8000, 60}};
struct LightingNode {
  double mu, phi_deg, weight;  // weight: the solid angle the node stands for over the full sphere
};
std::vector<LightingNode> lightingNodes();
std::vector<ReferenceQuery> lightingQueries();

// Every set with its cache name, for the fixture.
struct NamedQueries {
  std::string name;
  std::vector<ReferenceQuery> queries;
};
std::vector<NamedQueries> allReferenceQuerySets(const ref::Atmosphere& earth);

}  // namespace sky::test
