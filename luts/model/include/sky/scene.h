#pragma once
// What to render, in scene-file terms (degrees, metres): the model layer's scene, cloud and
// quality descriptions. Each field's JSON key, allowed range and meaning are written once, in
// the field tables of luts/model/src/scene.cpp, which drive validateScene, its messages and the
// JSON reader; the defaults are the member initialisers below. A bad field throws
// std::invalid_argument naming the field's path and its allowed range.
#include <string>

namespace sky {

enum class Projection { Perspective, Equirect };

struct AtmosphereDesc {
  std::string preset = "earth";  // a name from luts/atmospheres/, or
  std::string file;              // a JSON atmosphere file (wins over preset when set)
  bool operator==(const AtmosphereDesc&) const = default;
};

struct SunDesc {
  double zenith_deg = 60.0;   // [0, 180]
  double azimuth_deg = 0.0;   // [-360, 360], from +X towards +Y
  bool operator==(const SunDesc&) const = default;
};

struct CameraDesc {
  double altitude_m = 100.0;  // above the ground, [0, 1e8]
  Projection projection = Projection::Perspective;
  double heading_deg = 30.0;  // azimuth the camera looks towards, same frame as the sun
  double pitch_deg = 10.0;    // elevation of the view axis above the horizon, [-90, 90]
  double fov_deg = 70.0;      // vertical field of view, [1, 179]
  bool operator==(const CameraDesc&) const = default;
};

// Quality knobs of the brute-force single-scattering march.
struct SkyMarchQuality {
  int primary_steps = 32;  // [1, 1024]
  int light_steps = 8;     // [1, 256]
  bool operator==(const SkyMarchQuality&) const = default;
};

// How the sky is computed.
//  lut:         sky-view LUT near the camera, per-pixel march where it cannot serve (camera above
//               the atmosphere); all orders (Hillaire 2020 multiple scattering).
//  per_pixel:   per-pixel march fed by the transmittance and multiple-scattering LUTs.
//  brute_force: the single-scattering baseline march (no LUTs), SkyMarchQuality.
enum class SkyMethod { Lut, PerPixel, BruteForce };

// Quality knobs of the LUT pipeline (sizes in texels, steps per ray).
struct AtmosphereQuality {
  int transmittance_width = 256, transmittance_height = 64;  // [4, 4096]
  int transmittance_segments = 2;                             // Gauss-Legendre segments [1, 64]
  int multiple_scattering_size = 32;                          // square [4, 256]
  // Hillaire: steps per ray and sqrt of the direction count. Directional, order 1: steps per ray
  // and azimuth samples (x 16 Gauss-Legendre cosines split at the horizon).
  int multiple_scattering_steps = 24;                         // [1, 256]
  int multiple_scattering_sqrt_directions = 6;                // [2, 64]
  // Directional: 4 explicit orders at 12 steps cost what 3 at 16 did (the LUT rebuild 1209 against
  // 1213 ms) and cut the deep twilight's 440 nm deficit (sun 105-108: -12% -> -9%), where the
  // geometric tail's one atmosphere-wide ratio undershoots the orders in the planet's shadow.
  int multiple_scattering_orders = 4;                         // directional: explicit orders [1, 16]
  int multiple_scattering_higher_steps = 12;                  // directional, orders >= 2 [1, 256]
  int multiple_scattering_higher_sqrt_directions = 4;         // directional, orders >= 2: azimuths [2, 64]
  // Directional: the most forward-peaked component's source from a table of view directions per
  // texel (the Mie table, docs/atmosphere.md) instead of degree-3 SH. Off at `low`, where it would
  // double the multiple-scattering LUT's rebuild (48 -> 87 ms).
  bool multiple_scattering_mie_table = true;
  int irradiance_width = 64, irradiance_height = 16;          // [4, 1024]
  int irradiance_steps = 32;                                  // [1, 256]
  int irradiance_sqrt_directions = 12;                        // [2, 64]
  // Sky view: azimuth 0-180 deg from the sun (the sky is mirror-symmetric about the sun's
  // vertical plane) x zenith rows crowded at the horizon (lut_mapping.glsl).
  int sky_view_width = 96, sky_view_height = 144;             // [4, 4096]
  int sky_view_steps = 40;                                    // [1, 1024]
  int per_pixel_steps = 32;                                   // [1, 1024]
  int aerial_perspective_size = 32;                           // froxels per axis [4, 256]
  int aerial_perspective_steps = 2;                           // march steps per slice [1, 64]
  double aerial_perspective_distance_m = 32000;               // last slice [100, 1e6]
  bool operator==(const AtmosphereQuality&) const = default;
};

// Named quality levels of the LUT pipeline, measured in docs/bench (error against cost):
//  low:     meets the accuracy target (median/p95/max <= 1/3/6%) and the llvmpipe speed targets
//           (all atmosphere LUTs < 50 ms, per-view LUT + sky pass < 15 ms at 640x360);
//  default: the AtmosphereQuality defaults, about twice as accurate, ~10x the LUT cost;
//  high:    finer everywhere, for references and captures.
// A scene file's sky.quality_level sets every knob; knobs given beside it override it.
AtmosphereQuality atmosphereQualityLevel(const std::string& level);  // low|default|high

// Multiple scattering (orders >= 2) of the LUT pipeline.
//  hillaire:    Hillaire 2020: isotropic second order, geometric series for the rest.
//  directional: the second order from the SH (degree <= 3) of the order-1 radiance with the true
//               phase functions (Funk-Hecke), Hillaire's series from the third order on.
enum class MultipleScatteringModel { Hillaire, Directional };

struct SkyDesc {
  SkyMethod method = SkyMethod::Lut;
  MultipleScatteringModel multiple_scattering = MultipleScatteringModel::Directional;
  bool sun_disc = true;
  AtmosphereQuality quality;
  bool operator==(const SkyDesc&) const = default;
};

// A procedural terrain (the demo's opaque geometry): a height field of `cells` x `cells` quads
// over a square of side extent_m centred below the camera. Needs the perspective projection.
struct TerrainDesc {
  bool enabled = false;
  int cells = 256;             // [1, 2048]
  double extent_m = 40000;     // [10, 1e6]
  double height_m = 1500;      // [0, 1e4]
  double albedo[3] = {0.13, 0.11, 0.08};  // at (680, 550, 440) nm, [0, 1]
  bool operator==(const TerrainDesc&) const = default;
};

struct ExposureDesc {
  double ev100 = 14.0;  // exposure value at ISO 100; scale = 1 / (1.2 * 2^EV100) on luminance
  bool operator==(const ExposureDesc&) const = default;
};

// Volumetric clouds (docs/clouds.md, the model both the GPU passes and the CPU reference follow;
// section 7 lists these fields). Lengths in metres, angles nowhere.
enum class CloudPhase { TwoLobeHg, Droplet };
enum class CloudPass { Fragment, Compute };

struct CloudQuality {
  int steps = 64;                 // view-ray march steps [1, 1024]
  int light_steps = 6;            // sun light-march steps [0, 64]
  bool shadow_map = false;        // sun light from a cloud shadow map instead of the light march
  int shadow_map_size = 256;      // [16, 4096]
  // Cloud shadows in the atmosphere's single scattering (crepuscular rays) in the aerial-
  // perspective froxels, from the cloud shadow map (planned for it); the CPU reference ignores it.
  bool shadow_atmosphere = false;
  double resolution_scale = 1.0;  // cloud target size / image size, (0, 1]
  bool reprojection = false;      // march 1 of reprojection_pixels per frame
  int reprojection_pixels = 16;   // 1, 4 or 16
  CloudPass pass = CloudPass::Fragment;
  bool operator==(const CloudQuality&) const = default;
};

struct CloudsDesc {
  bool enabled = false;  // a scene without clouds plans no cloud pass
  double bottom_m = 1500, top_m = 4000;  // layer, 0 <= bottom < top <= 30000, below the atmosphere top
  double coverage = 0.5;                 // [0, 1]: 0 clear, 0.5 the noise itself, 1 overcast
  double cloud_type = 0.8, type_variation = 0.5;  // [0, 1]: 0 stratus ... 1 cumulus
  double extinction_per_m = 0.04;        // sigma_t at density 1, [0, 1]
  double albedo = 0.999;                 // single-scattering albedo [0, 1]
  double weather_period_m = 40000;       // weather map tile [1000, 1e6]
  double base_scale_m = 6000;            // [100, 1e5]
  double detail_scale_m = 600;           // [10, 1e4]
  double detail_strength = 0.3;          // [0, 0.9]
  double curl_distortion_m = 150;        // [0, 1e4]
  double offset_m[2] = {0, 0};           // |x| <= 1e7
  double wind_mps[2] = {10, 0};          // |w| <= 200
  double time_s = 0;                     // [0, 1e7]
  int seed = 0;                          // [0, 65535]
  CloudPhase phase = CloudPhase::TwoLobeHg;
  double g_forward = 0.8, g_back = -0.3;  // [-0.9999, 0.9999]
  double forward_weight = 0.7;            // [0, 1]
  double droplet_diameter_um = 20;        // [5, 50]
  bool ambient = true;
  int ms_octaves = 1;                    // [1, 8]; 1 = single scattering
  // Wrenninge a, b, c in (0, 1]. a = 0.25, b = 0.7 instead of the customary 0.5, 0.5: fitted at
  // equal cost against the full multiple-scattering reference (sky-bench --clouds), 3 octaves
  // with ambient: 4x4-block RMSE 45% -> 15%, image mean -53% -> -4% (docs/bench/README.md).
  double ms_attenuation = 0.25, ms_contribution = 0.7, ms_eccentricity = 0.5;
  bool powder = false;
  CloudQuality quality;
  bool operator==(const CloudsDesc&) const = default;
};

struct Scene {
  AtmosphereDesc atmosphere;
  SunDesc sun;
  CameraDesc camera;
  SkyDesc sky;
  TerrainDesc terrain;
  SkyMarchQuality sky_march;
  ExposureDesc exposure;
  CloudsDesc clouds;
  int width = 640, height = 360;  // [1, 8192]
  bool operator==(const Scene&) const = default;
};

void validateScene(const Scene& scene);
// One section's fields alone (the reference takes them without a scene).
void validateClouds(const CloudsDesc& clouds);
void validateCamera(const CameraDesc& camera);
void validateSun(const SunDesc& sun);
void validateSky(const SkyDesc& sky);
void validateTerrain(const TerrainDesc& terrain);
void validateSkyMarch(const SkyMarchQuality& quality);
void validateExposure(const ExposureDesc& exposure);
void validateAtmosphereDesc(const AtmosphereDesc& atmosphere);  // a preset or a file named
// The checks that need the atmosphere: clouds.top_m below its top (altitude of the top above
// the ground, m). validateScene cannot make them; the renderer and sky-ref call this too.
void validateSceneAgainstAtmosphere(const Scene& scene, double atmosphere_top_altitude_m);
// Reads a JSON scene file; missing fields keep their defaults, unknown fields are an error.
// A relative atmosphere.file is taken relative to the scene file.
Scene loadSceneFile(const std::string& path);
// The same from JSON text; `origin` names it in messages.
Scene sceneFromJson(const std::string& text, const std::string& origin);
// Every field of the scene (defaults included) as JSON that sceneFromJson reads back unchanged.
std::string sceneToJson(const Scene& scene);
std::string projectionName(Projection p);
std::string skyMethodName(SkyMethod m);
SkyMethod parseSkyMethod(const std::string& name);  // lut|per_pixel|brute_force
std::string multipleScatteringName(MultipleScatteringModel m);
MultipleScatteringModel parseMultipleScattering(const std::string& name);  // hillaire|directional
Projection parseProjection(const std::string& name);  // perspective|equirect
std::string cloudPhaseName(CloudPhase p);
CloudPhase parseCloudPhase(const std::string& name);  // two_lobe_hg|droplet
std::string cloudPassName(CloudPass p);
CloudPass parseCloudPass(const std::string& name);  // fragment|compute

}  // namespace sky
