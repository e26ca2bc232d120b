#pragma once
// A scene file's clouds as the reference sees them: sky::Scene (engine/include/sky/scene.h,
// degrees and metres) to CloudParams / CloudCamera / CloudSun, and renderSceneClouds, the one
// call that renders the reference image of a scene's cloud layer. Header-only on purpose:
// sky_ref itself does not depend on the scene library, so only targets that link sky_scene
// (sky-ref, the GPU tests) include this.
#include <string>

#include "atmosphere_file.h"
#include "cloud_field.h"
#include "cloud_image.h"
#include "sky/scene.h"

namespace sky::ref {

// The engine's three channels (engine/src/post/spectral_to_srgb.cpp: 680, 550, 440 nm).
inline const std::vector<double>& cloudImageWavelengths() {
  static const std::vector<double> wl{680, 550, 440};
  return wl;
}

inline Atmosphere atmosphereFromScene(const sky::Scene& scene) {
  if (!scene.atmosphere.file.empty()) return loadAtmosphereFile(scene.atmosphere.file, cloudImageWavelengths());
  return loadPreset(scene.atmosphere.preset, cloudImageWavelengths());
}

inline CloudParams cloudParamsFromScene(const sky::Scene& scene, double planet_radius_m) {
  const sky::CloudsDesc& c = scene.clouds;
  CloudParams p;
  p.planet_radius_m = planet_radius_m;
  p.bottom_m = c.bottom_m;
  p.top_m = c.top_m;
  p.coverage = c.coverage;
  p.cloud_type = c.cloud_type;
  p.type_variation = c.type_variation;
  p.extinction_per_m = c.extinction_per_m;
  p.albedo = c.albedo;
  p.weather_period_m = c.weather_period_m;
  p.base_scale_m = c.base_scale_m;
  p.detail_scale_m = c.detail_scale_m;
  p.detail_strength = c.detail_strength;
  p.curl_distortion_m = c.curl_distortion_m;
  for (int k = 0; k < 2; ++k) {
    p.offset_m[k] = c.offset_m[k];
    p.wind_mps[k] = c.wind_mps[k];
  }
  p.time_s = c.time_s;
  if (c.seed < 0 || c.seed > 65535)
    throw std::invalid_argument("clouds.seed must be in [0, 65535] (got " + std::to_string(c.seed) + ")");
  p.seed = static_cast<std::uint32_t>(c.seed);
  p.droplet_phase = c.phase == sky::CloudPhase::Droplet;
  p.g_forward = c.g_forward;
  p.g_back = c.g_back;
  p.forward_weight = c.forward_weight;
  p.droplet_diameter_um = c.droplet_diameter_um;
  p.ambient = c.ambient;
  validateCloudParams(p);
  return p;
}

inline CloudCamera cloudCameraFromScene(const sky::Scene& scene) {
  CloudCamera cam;
  cam.altitude_m = scene.camera.altitude_m;
  cam.equirect = scene.camera.projection == sky::Projection::Equirect;
  cam.heading_deg = scene.camera.heading_deg;
  cam.pitch_deg = scene.camera.pitch_deg;
  cam.fov_deg = scene.camera.fov_deg;
  cam.width = scene.width;
  cam.height = scene.height;
  return cam;
}

inline CloudSun cloudSunFromScene(const sky::Scene& scene) { return {scene.sun.zenith_deg, scene.sun.azimuth_deg}; }

// The reference image of the scene's cloud layer (whether or not clouds.enabled is set: the
// caller asked for the clouds). Validates the scene, loads its atmosphere at 680/550/440 nm.
inline CloudImage renderSceneClouds(const sky::Scene& scene, const CloudImageOptions& options) {
  sky::validateScene(scene);
  const Atmosphere atm = atmosphereFromScene(scene);
  sky::validateSceneAgainstAtmosphere(scene, atm.top_radius_m - atm.bottom_radius_m);
  CloudFieldOptions fo;
  fo.threads = options.threads;
  const CloudField field(cloudParamsFromScene(scene, atm.bottom_radius_m), fo);
  return renderCloudImage(atm, field, cloudCameraFromScene(scene), cloudSunFromScene(scene), options);
}

}  // namespace sky::ref
