#pragma once
// Reference images of the cloud layer alone (docs/clouds.md section 6): per pixel the
// in-scattered radiance L_c (W m^-2 sr^-1 nm^-1 at the atmosphere's wavelengths) and the view-ray
// transmittance T_c, with standard errors. The camera and pixel directions follow the GPU
// (shaders/common/view.glsl, engine/src/frame/view_params.cpp): camera at (0, 0, altitude) of the
// world frame, image row 0 at the top, rays through pixel centres.
//
// Sun: a point source, E_sun(lambda) T_atm(x -> sun) with T_atm the exact atmosphere
// transmittance (transmittanceToSpace, 0 where the planet hides the sun).
//
// The view ray's optical depth tau(t) is integrated deterministically (cloud_tracking.h,
// 2-point Gauss-Legendre sub-steps of at most step_m, stopped once tau > tau_stop_view, then
// T_c = 0): T_c = exp(-tau_total). Its error: single mode, the step-halving estimate below;
// full mode 0 (the same quadrature; ~1e-4 relative at the default step, tests).
//
// Mode single (the checked one: orders = 1, sun only; the scene's `ambient` is ignored):
//   L_c = albedo integral e^-tau F(x(tau)) dtau,  F = p(theta) E_sun T_atm(x) e^-tau_sun(x),
// deterministic: the midpoint rule in the collision CDF with one node per view sub-step (weight
// w_k = e^-tau_k - e^-tau_k+1, F at the sub-step's CDF median), tau_sun(x) by the same
// quadrature (sub-steps of sun_step_m, to tau_stop_sun). radiance_se and transmittance_se are NOT
// standard errors here but the step-halving error estimates |Q_h - Q_2h| / 3 of this
// second-order scheme, Q_2h the whole computation with both steps doubled (25% more cost). No
// `spp`, no seed: the steps set the cost and the error.
// Mode full: `spp` paths per pixel, the first collision drawn from stratum k of the view ray's
// collision CDF, tau* = -ln(1 - u (1 - T_c)), u = (k + xi) / spp, weight 1 - T_c; then unbiased
// path tracing of all orders: next-event estimation to the sun with ratio-tracked shadow rays
// at every collision, phase sampling, delta-tracked free flights, Russian roulette on the
// throughput (no depth cap; with albedo 1 a path ends by leaving the vertically bounded layer),
// and with `ambient` the isotropic sky radiance L_amb = E_up(h_mid, mu_s) / pi collected by
// paths whose escape ray does not hit the ground (they leave the layer through its top);
// nothing from below. SE: the standard error of the mean over the spp paths (conservative: the
// first vertex is stratified).
//
// Any majorant violation (sigma_t > sigma_maj at a tentative collision or quadrature node)
// makes renderCloudImage throw std::runtime_error after the image, naming the count.
#include <cstdint>
#include <optional>
#include <vector>

#include "atmosphere.h"
#include "cloud_field.h"
#include "cloud_tracking.h"

namespace sky::ref {

using sky::CameraDesc;
using sky::SunDesc;

// The capture camera and sun of the model's scene description (degrees, metres), and the
// image size.
struct CloudCamera : CameraDesc {
  int width = 160, height = 90;
};
using CloudSun = SunDesc;

// Unit direction of pixel (i, j), j = 0 the top row, through the pixel centre:
//   perspective: normalize(forward + x right + y up), x = (2 (i + 0.5) / W - 1) tan(fov/2) W/H,
//                y = (1 - 2 (j + 0.5) / H) tan(fov/2), forward from (heading, pitch),
//                right = (sin heading, -cos heading, 0), up = right x forward;
//   equirect:    azimuth sun_azimuth + 2 pi (i + 0.5) / W, zenith pi (j + 0.5) / H.
Vec3 cloudPixelDirection(const CloudCamera& cam, const CloudSun& sun, int i, int j);
Vec3 cloudSunDirection(const CloudSun& sun);

enum class CloudImageMode { Single, Full };

struct CloudImageOptions {
  CloudImageMode mode = CloudImageMode::Single;
  int spp = 64;               // full: paths per pixel, [2, 1e7]
  std::uint64_t seed = 1;
  int threads = 0;            // 0: all cores
  double step_m = 10;         // quadrature sub-step of the view ray (single: its nodes), m
  double sun_step_m = 20;     // single: quadrature sub-step of the sun rays, m
  double tau_stop_view = 20;  // the view ray ends once tau > this (the rest weighs < e^-20)
  double tau_stop_sun = 30;   // a sun ray counts as dark once tau > this (T < 1e-13)
  TrackingOptions tracking;
  double rr_throughput = 0.1; // full: roulette on the path throughput below this
  // Full mode with ambient: L_amb per wavelength; unset: computed by cloudAmbientRadiance.
  std::optional<Spectrum> ambient_radiance;
  bool progress = false;      // progress lines on stderr
};

struct CloudImage {
  int width = 0, height = 0;
  std::vector<double> wavelengths_nm;
  std::vector<double> radiance, radiance_se;  // ((j * width + i) * wavelengths + w)
  std::vector<double> transmittance;          // T_c per pixel, j * width + i
  std::vector<double> transmittance_se;       // its error estimate (single: step halving; full: 0)
  Spectrum ambient_radiance;                  // L_amb used (empty: none)
  TrackingStats stats;
  double seconds = 0;
  std::int64_t paths = 0;
  std::int64_t scattering_events = 0;
};

// L_amb = E_up(h_mid, sun zenith) / pi: the diffuse sky irradiance on a horizontal plane at the
// layer's mid altitude from the converged orders solver (scattering_orders.h, a coarser grid than
// its default: within 0.2% of it). One value per image: the sun zenith is the scene's, at the
// camera's vertical (curvature changes it by ~1e-3 rad per 6 km of distance; not modelled).
Spectrum cloudAmbientRadiance(const Atmosphere& atm, const CloudParams& params, double sun_zenith_deg, int threads);

// Throws std::invalid_argument on bad options (field and range named) and std::runtime_error
// on a majorant violation.
CloudImage renderCloudImage(const Atmosphere& atm, const CloudField& field, const CloudCamera& camera,
                            const CloudSun& sun, const CloudImageOptions& options);

// One pixel's estimate (the image is made of these; tests call it for single rays).
struct CloudPixel {
  Spectrum radiance, radiance_se;
  double transmittance = 1, transmittance_se = 0;
};
CloudPixel renderCloudRay(const Atmosphere& atm, const CloudField& field, const Vec3& origin, const Vec3& direction,
                          const Vec3& sun_direction, const CloudImageOptions& options, const Spectrum& ambient,
                          std::uint64_t stream, TrackingStats& stats, std::int64_t& scattering_events);

}  // namespace sky::ref
