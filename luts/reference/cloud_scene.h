#pragma once
// A scene's clouds as the reference sees them: the model's sky::Scene to CloudParams /
// CloudCamera / CloudSun, and renderSceneClouds, the one call that renders the reference image of
// a scene's cloud layer.
#include <string>

#include "atmosphere.h"
#include "cloud_field.h"
#include "cloud_image.h"
#include "sky/model/units.h"
#include "sky/scene.h"

namespace sky::ref {

// The engine's channels (sky/model/units.h).
inline const std::vector<double>& cloudImageWavelengths() {
  static const std::vector<double> wl = model::channelWavelengths();
  return wl;
}

inline Atmosphere atmosphereFromScene(const sky::Scene& scene) {
  if (!scene.atmosphere.file.empty()) return loadAtmosphereFile(scene.atmosphere.file, cloudImageWavelengths());
  return loadPreset(scene.atmosphere.preset, cloudImageWavelengths());
}

inline CloudParams cloudParamsFromScene(const sky::Scene& scene, double planet_radius_m) {
  CloudParams p;
  static_cast<CloudsDesc&>(p) = scene.clouds;
  p.planet_radius_m = planet_radius_m;
  validateCloudParams(p);
  return p;
}

inline CloudCamera cloudCameraFromScene(const sky::Scene& scene) {
  CloudCamera cam;
  static_cast<CameraDesc&>(cam) = scene.camera;
  cam.width = scene.width;
  cam.height = scene.height;
  return cam;
}

inline CloudSun cloudSunFromScene(const sky::Scene& scene) { return scene.sun; }

// The reference image of the scene's cloud layer (whether or not clouds.enabled is set: the
// caller asked for the clouds). Validates the scene, loads its atmosphere at the channel
// wavelengths.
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
