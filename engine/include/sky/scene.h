#pragma once
// What to render, in scene-file terms (degrees, metres). Validated before planning: a bad field
// throws std::invalid_argument naming the field and its allowed range.
#include <string>

namespace sky {

enum class Projection { Perspective, Equirect };

struct AtmosphereDesc {
  std::string preset = "earth";  // a name from luts/atmospheres/, or
  std::string file;              // a JSON atmosphere file (wins over preset when set)
};

struct SunDesc {
  double zenith_deg = 60.0;   // [0, 180]
  double azimuth_deg = 0.0;   // [-360, 360], from +X towards +Y
};

struct CameraDesc {
  double altitude_m = 100.0;  // above the ground, [0, 1e8]
  Projection projection = Projection::Perspective;
  double heading_deg = 30.0;  // azimuth the camera looks towards, same frame as the sun
  double pitch_deg = 10.0;    // elevation of the view axis above the horizon, [-90, 90]
  double fov_deg = 70.0;      // vertical field of view, (0, 179)
};

// Quality knobs of the brute-force single-scattering march.
struct SkyMarchQuality {
  int primary_steps = 32;  // [1, 1024]
  int light_steps = 8;     // [1, 256]
};

struct ExposureDesc {
  double ev100 = 14.0;  // exposure value at ISO 100; scale = 1 / (1.2 * 2^EV100) on luminance
};

struct Scene {
  AtmosphereDesc atmosphere;
  SunDesc sun;
  CameraDesc camera;
  SkyMarchQuality sky_march;
  ExposureDesc exposure;
  int width = 640, height = 360;  // [1, 8192]
};

void validateScene(const Scene& scene);
// Reads a JSON scene file; missing fields keep their defaults, unknown fields are an error.
Scene loadSceneFile(const std::string& path);
std::string projectionName(Projection p);
Projection parseProjection(const std::string& name);  // perspective|equirect

}  // namespace sky
