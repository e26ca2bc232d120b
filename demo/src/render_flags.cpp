#include "render_flags.h"

namespace sky::render {

using sky::cli::UsageError;

const char* const kUsage =
    "[--backend egl|osmesa] [--preset NAME | --atmosphere FILE | --scene FILE]\n"
    "                  [--width W] [--height H] [--projection perspective|equirect] ...\n"
    "                  --out FILE.exr|FILE.png [--out ...] [--stats FILE.json]";
const char* const kDescription =
    "Renders the scene offscreen. Radiance in the EXR is W m^-2 sr^-1 nm^-1 at 680/550/440 nm.";

void declareFlags(sky::cli::Flags& f) {
  f.addChoice("--backend", {"egl", "osmesa"}, "EGL surfaceless (device platform as fallback) or OSMesa", "egl");
  f.addText("--preset", "NAME", "atmosphere preset name", "earth");
  f.addText("--atmosphere", "FILE", "JSON atmosphere file (instead of --preset)");
  f.addText("--scene", "FILE", "JSON scene file; the flags below override its fields");
  f.addInteger("--width", "W", 1, 8192, "image width in pixels [1, 8192]", "640");
  f.addInteger("--height", "H", 1, 8192, "image height in pixels [1, 8192]", "360");
  f.addChoice("--projection", {"perspective", "equirect"}, "equirect: column 0 looks towards the sun's azimuth",
              "perspective");
  f.addNumber("--camera-altitude", "M", {0, 1e8}, "camera altitude above the ground, m [0, 1e8]");
  f.addNumber("--camera-heading", "DEG", {-360, 360}, "azimuth the camera looks towards, degrees [-360, 360]");
  f.addNumber("--camera-pitch", "DEG", {-90, 90}, "elevation of the view axis, degrees [-90, 90]");
  f.addNumber("--fov", "DEG", {1, 179}, "vertical field of view, degrees [1, 179]");
  f.addNumber("--sun-zenith", "DEG", {0, 180}, "sun zenith angle, degrees [0, 180]");
  f.addNumber("--sun-azimuth", "DEG", {-360, 360}, "sun azimuth, degrees [-360, 360]");
  f.addInteger("--primary-steps", "N", 1, 1024, "brute-force march: steps along the view ray [1, 1024]");
  f.addInteger("--light-steps", "N", 1, 256, "brute-force march: steps towards the sun [1, 256]");
  f.addNumber("--ev100", "EV", {-10, 30}, "exposure value for the PNG, EV100 [-10, 30]", "14");
  f.addInteger("--frames", "N", 1, 1000, "render this many frames and report the median pass times [1, 1000]", "1");
  f.addToggle("--rebuild-luts", "rebuild every LUT in each timed frame (to time the LUT passes)");
  f.addChoice("--method", {"lut", "per_pixel", "brute_force"}, "sky method", "lut");
  f.addChoice("--multiple-scattering", {"hillaire", "directional"}, "LUT pipeline's model", "directional");
  f.addChoice("--quality", {"low", "default", "high"}, "LUT quality level (docs/bench)", "the scene's");
  f.addChoice("--cloud-pass", {"fragment", "compute"}, "cloud march pass (scenes with clouds.enabled)");
  f.addInteger("--cloud-steps", "N", 1, 1024, "cloud march view steps [1, 1024] (clouds.quality.steps)");
  f.addInteger("--cloud-light-steps", "N", 0, 64, "cloud march sun light steps [0, 64] (clouds.quality.light_steps)");
  f.addChoice("--cloud-reprojection", {"0", "1", "4", "16"},
              "cloud temporal reprojection: 0 off, or march 1 of 1|4|16 pixels per frame (clouds.quality.reprojection)");
  f.addOutput("--out", "FILE", {".exr", ".png"}, "FILE.exr (float, physical) or FILE.png (tone-mapped sRGB); repeatable",
              false, true);
  f.addOutput("--stats", "FILE.json", {".json"}, "renderer, GL version, backend, plan, per-pass times");
  f.addToggle("--plan", "print the frame plan and exit without rendering");
}

sky::Scene sceneFromFlags(const sky::cli::Flags& f) {
  if (f.has("--preset") && f.has("--atmosphere")) throw UsageError("give --preset or --atmosphere, not both");
  sky::Scene s = f.has("--scene") ? sky::loadSceneFile(f.text("--scene")) : sky::Scene{};
  if (f.has("--preset")) s.atmosphere = {f.text("--preset"), ""};
  if (f.has("--atmosphere")) s.atmosphere = {"", f.text("--atmosphere")};
  s.width = static_cast<int>(f.integer("--width", s.width));
  s.height = static_cast<int>(f.integer("--height", s.height));
  if (f.has("--projection")) s.camera.projection = sky::parseProjection(f.text("--projection"));
  s.camera.altitude_m = f.number("--camera-altitude", s.camera.altitude_m);
  s.camera.heading_deg = f.number("--camera-heading", s.camera.heading_deg);
  s.camera.pitch_deg = f.number("--camera-pitch", s.camera.pitch_deg);
  s.camera.fov_deg = f.number("--fov", s.camera.fov_deg);
  s.sun.zenith_deg = f.number("--sun-zenith", s.sun.zenith_deg);
  s.sun.azimuth_deg = f.number("--sun-azimuth", s.sun.azimuth_deg);
  s.sky_march.primary_steps = static_cast<int>(f.integer("--primary-steps", s.sky_march.primary_steps));
  s.sky_march.light_steps = static_cast<int>(f.integer("--light-steps", s.sky_march.light_steps));
  s.exposure.ev100 = f.number("--ev100", s.exposure.ev100);
  if (f.has("--multiple-scattering")) {
    s.sky.multiple_scattering = sky::parseMultipleScattering(f.text("--multiple-scattering"));
  }
  if (f.has("--quality")) s.sky.quality = sky::atmosphereQualityLevel(f.text("--quality"));
  if (f.has("--cloud-pass")) s.clouds.quality.pass = sky::parseCloudPass(f.text("--cloud-pass"));
  s.clouds.quality.steps = static_cast<int>(f.integer("--cloud-steps", s.clouds.quality.steps));
  s.clouds.quality.light_steps = static_cast<int>(f.integer("--cloud-light-steps", s.clouds.quality.light_steps));
  if (f.has("--cloud-reprojection")) {
    const int n = std::stoi(f.text("--cloud-reprojection"));  // one of 0, 1, 4, 16 (a checked choice)
    s.clouds.quality.reprojection = n != 0;
    if (n != 0) s.clouds.quality.reprojection_pixels = n;
  }
  if (f.has("--method")) s.sky.method = sky::parseSkyMethod(f.text("--method"));
  // The combination (terrain needs perspective, clouds below the top, ...): the same checks as
  // a scene file's, named by field.
  sky::validateScene(s);
  return s;
}

}  // namespace sky::render
