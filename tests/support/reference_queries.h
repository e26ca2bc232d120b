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

// sky_twilight_test: the sun at and below the horizon, equirect kTwilightW x kTwilightH, first
// half (azimuth 0..180 deg from the sun), every camera altitude x sun zenith below.
inline constexpr int kTwilightW = 36, kTwilightH = 36;
inline const std::vector<double> kTwilightAltitudes = {0.0, 1000.0, 10000.0};
inline const std::vector<double> kTwilightSunZeniths = {90.0, 93.0, 96.0, 99.0, 102.0, 105.0, 108.0};
std::vector<ReferenceQuery> twilightQueries();

// sky_twilight_test: the limb seen from above the atmosphere, a perspective capture of
// kLimbW x kLimbH pixels (glm::perspective and lookAt as sceneCaptureView builds them, no roll)
// aimed at the tangent altitude kLimbAimM, `fov_deg` tall, `heading_deg` from the sun's azimuth.
inline constexpr int kLimbW = 4, kLimbH = 256;
inline constexpr double kLimbAimM = 30e3;
// night: the tangent point is deep in the planet's shadow (from 36000 km at sun zenith 45 deg,
// looking away from the sun, the limb is 81 deg beyond the sub-camera point: sun zenith ~126 deg
// there), so only the lit disc below sets the view's scale; reported apart from the lit limb.
struct LimbCase {
  double altitude_m, sun_zenith_deg, heading_deg, fov_deg;
  bool night = false;
};
inline const std::vector<LimbCase> kLimbCases = {{36000e3, 45, 0, 1},         {36000e3, 45, 180, 1, true},
                                                 {36000e3, 90, 90, 1},        {100e3, 30, 0, 6},
                                                 {100e3, 30, 180, 6},         {100e3, 95, 0, 6}};
// The pitch that aims the capture's centre at kLimbAimM above the ground (planet radius R).
double limbPitchDeg(double bottom_radius_m, double altitude_m);
std::vector<ReferenceQuery> limbQueries(double bottom_radius_m);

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
