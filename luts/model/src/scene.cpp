#include "sky/scene.h"

#include <stdexcept>

#include "fields.h"
#include "sky/model/json_text.h"

namespace sky {
namespace {

using namespace model::fields;

// Names of the enumerations, written once for the reader, the writer and the parse functions.
const Names<Projection>& projectionNames() {
  static const Names<Projection> n{{"perspective", Projection::Perspective}, {"equirect", Projection::Equirect}};
  return n;
}
const Names<SkyMethod>& skyMethodNames() {
  static const Names<SkyMethod> n{
      {"lut", SkyMethod::Lut}, {"per_pixel", SkyMethod::PerPixel}, {"brute_force", SkyMethod::BruteForce}};
  return n;
}
const Names<MultipleScatteringModel>& multipleScatteringNames() {
  static const Names<MultipleScatteringModel> n{{"hillaire", MultipleScatteringModel::Hillaire},
                                                {"directional", MultipleScatteringModel::Directional}};
  return n;
}
const Names<CloudPhase>& cloudPhaseNames() {
  static const Names<CloudPhase> n{{"two_lobe_hg", CloudPhase::TwoLobeHg}, {"droplet", CloudPhase::Droplet}};
  return n;
}
const Names<CloudPass>& cloudPassNames() {
  static const Names<CloudPass> n{{"fragment", CloudPass::Fragment}, {"compute", CloudPass::Compute}};
  return n;
}

constexpr Range kUnit{0, 1};
constexpr Range kOpenUnit{0, 1, true, false};  // (0, 1]
constexpr Range kAsymmetry{-0.9999, 0.9999};

const Table<AtmosphereDesc>& atmosphereTable() {
  static const Table<AtmosphereDesc> t{
      text("preset", &AtmosphereDesc::preset, "a preset atmosphere (earth, clear-sky-2016, hazy-earth, mars)"),
      text("file", &AtmosphereDesc::file, "a JSON atmosphere file, relative to the scene file; wins over preset"),
  };
  return t;
}

const Table<SunDesc>& sunTable() {
  static const Table<SunDesc> t{
      number("zenith_deg", &SunDesc::zenith_deg, {0, 180}, "sun zenith angle at the camera, degrees"),
      number("azimuth_deg", &SunDesc::azimuth_deg, {-360, 360}, "sun azimuth from +X towards +Y, degrees"),
  };
  return t;
}

const Table<CameraDesc>& cameraTable() {
  static const Table<CameraDesc> t{
      number("altitude_m", &CameraDesc::altitude_m, {0, 1e8}, "camera altitude above the ground, m"),
      choice("projection", &CameraDesc::projection, projectionNames(), "perspective, or equirect around the sun"),
      number("heading_deg", &CameraDesc::heading_deg, {-360, 360}, "azimuth the camera looks towards, degrees"),
      number("pitch_deg", &CameraDesc::pitch_deg, {-90, 90}, "view axis elevation above the horizon, degrees"),
      number("fov_deg", &CameraDesc::fov_deg, {1, 179}, "vertical field of view, degrees"),
  };
  return t;
}

const Table<AtmosphereQuality>& atmosphereQualityTable() {
  using Q = AtmosphereQuality;
  static const Table<Q> t{
      integer("transmittance_width", &Q::transmittance_width, 4, 4096, "transmittance LUT texels in mu"),
      integer("transmittance_height", &Q::transmittance_height, 4, 4096, "transmittance LUT texels in r"),
      integer("transmittance_segments", &Q::transmittance_segments, 1, 64, "Gauss-Legendre segments per ray"),
      integer("multiple_scattering_size", &Q::multiple_scattering_size, 4, 256, "multiple-scattering LUT side"),
      integer("multiple_scattering_steps", &Q::multiple_scattering_steps, 1, 256, "steps per ray (order 1)"),
      integer("multiple_scattering_sqrt_directions", &Q::multiple_scattering_sqrt_directions, 2, 64,
              "sqrt of the direction count (Hillaire) / azimuths (directional, order 1)"),
      integer("multiple_scattering_orders", &Q::multiple_scattering_orders, 1, 16, "directional: explicit orders"),
      integer("multiple_scattering_higher_steps", &Q::multiple_scattering_higher_steps, 1, 256,
              "directional, orders >= 2: steps per ray"),
      integer("multiple_scattering_higher_sqrt_directions", &Q::multiple_scattering_higher_sqrt_directions, 2, 64,
              "directional, orders >= 2: azimuths"),
      boolean("multiple_scattering_mie_table", &Q::multiple_scattering_mie_table,
              "directional: the most forward-peaked component's source from a table of view directions, not SH"),
      integer("irradiance_width", &Q::irradiance_width, 4, 1024, "irradiance LUT texels in mu_s"),
      integer("irradiance_height", &Q::irradiance_height, 4, 1024, "irradiance LUT texels in altitude"),
      integer("irradiance_steps", &Q::irradiance_steps, 1, 256, "irradiance march steps per direction"),
      integer("irradiance_sqrt_directions", &Q::irradiance_sqrt_directions, 2, 64, "sqrt of the direction count"),
      integer("sky_view_width", &Q::sky_view_width, 4, 4096, "sky-view LUT texels in azimuth, 0 to 180 deg from the sun"),
      integer("sky_view_height", &Q::sky_view_height, 4, 4096, "sky-view LUT texels in zenith angle"),
      integer("sky_view_steps", &Q::sky_view_steps, 1, 1024, "sky-view march steps per texel"),
      integer("per_pixel_steps", &Q::per_pixel_steps, 1, 1024, "per-pixel march steps"),
      integer("aerial_perspective_size", &Q::aerial_perspective_size, 4, 256, "froxels per axis"),
      integer("aerial_perspective_steps", &Q::aerial_perspective_steps, 1, 64, "march steps per froxel slice"),
      number("aerial_perspective_distance_m", &Q::aerial_perspective_distance_m, {100, 1e6},
             "distance of the last froxel slice, m"),
  };
  return t;
}

const Table<SkyDesc>& skyTable() {
  static const Table<SkyDesc> t{
      // Read before "quality": the level sets every knob, knobs given beside it override it.
      {"quality_level", "low|default|high: sets every sky.quality knob", [](const SkyDesc&, const std::string&) {},
       [](SkyDesc& s, const Json& j, const std::string& p) {
         if (!j.is_string()) fail(p + " must be low|default|high (got " + j.dump() + ")");
         s.quality = atmosphereQualityLevel(j.get<std::string>());
       },
       nullptr},
      choice("method", &SkyDesc::method, skyMethodNames(), "how the sky is computed"),
      choice("multiple_scattering", &SkyDesc::multiple_scattering, multipleScatteringNames(),
             "the LUT pipeline's multiple-scattering model"),
      boolean("sun_disc", &SkyDesc::sun_disc, "draw the sun's disc"),
      section("quality", &SkyDesc::quality, atmosphereQualityTable(), "LUT sizes and steps"),
  };
  return t;
}

const Table<TerrainDesc>& terrainTable() {
  static const Table<TerrainDesc> t{
      boolean("enabled", &TerrainDesc::enabled, "render the demo terrain (perspective only)"),
      integer("cells", &TerrainDesc::cells, 1, 2048, "quads per side"),
      number("extent_m", &TerrainDesc::extent_m, {10, 1e6}, "side of the square, m"),
      number("height_m", &TerrainDesc::height_m, {0, 1e4}, "height scale, m"),
      numbers("albedo", &TerrainDesc::albedo, kUnit, "Lambertian albedo at (680, 550, 440) nm"),
  };
  return t;
}

const Table<SkyMarchQuality>& skyMarchTable() {
  static const Table<SkyMarchQuality> t{
      integer("primary_steps", &SkyMarchQuality::primary_steps, 1, 1024, "brute force: view-ray steps"),
      integer("light_steps", &SkyMarchQuality::light_steps, 1, 256, "brute force: sun-ray steps"),
  };
  return t;
}

const Table<ExposureDesc>& exposureTable() {
  static const Table<ExposureDesc> t{
      number("ev100", &ExposureDesc::ev100, {-10, 30}, "exposure value at ISO 100"),
  };
  return t;
}

const Table<CloudQuality>& cloudQualityTable() {
  using Q = CloudQuality;
  static const Table<Q> t{
      integer("steps", &Q::steps, 1, 1024, "view-ray march steps"),
      integer("light_steps", &Q::light_steps, 0, 64, "sun light-march steps"),
      boolean("shadow_map", &Q::shadow_map, "sun light from a cloud shadow map instead of the light march"),
      integer("shadow_map_size", &Q::shadow_map_size, 16, 4096, "shadow map texels per side"),
      boolean("shadow_atmosphere", &Q::shadow_atmosphere, "clouds shadow the aerial-perspective froxels"),
      number("resolution_scale", &Q::resolution_scale, kOpenUnit, "cloud target size / image size"),
      boolean("reprojection", &Q::reprojection, "march 1 of reprojection_pixels pixels per frame"),
      integer("reprojection_pixels", &Q::reprojection_pixels, 1, 16, "1, 4 or 16"),
      choice("pass", &Q::pass, cloudPassNames(), "fragment or compute march"),
  };
  return t;
}

const Table<CloudsDesc>& cloudsTable() {
  using C = CloudsDesc;
  static const Table<C> t{
      boolean("enabled", &C::enabled, "a scene without clouds plans no cloud pass"),
      number("bottom_m", &C::bottom_m, {0, 30000}, "layer bottom above the ground, m"),
      number("top_m", &C::top_m, {0, 30000}, "layer top above the ground, m (below the atmosphere's top)"),
      number("coverage", &C::coverage, kUnit, "0 clear, 0.5 the noise itself, 1 overcast"),
      number("cloud_type", &C::cloud_type, kUnit, "0 stratus ... 1 cumulus"),
      number("type_variation", &C::type_variation, kUnit, "weather-map variation of the type"),
      number("extinction_per_m", &C::extinction_per_m, kUnit, "sigma_t at density 1, m^-1"),
      number("albedo", &C::albedo, kUnit, "single-scattering albedo"),
      number("weather_period_m", &C::weather_period_m, {1000, 1e6}, "weather map tile, m"),
      number("base_scale_m", &C::base_scale_m, {100, 1e5}, "base noise tile, m"),
      number("detail_scale_m", &C::detail_scale_m, {10, 1e4}, "detail noise tile, m"),
      number("detail_strength", &C::detail_strength, {0, 0.9}, "erosion by the detail noise"),
      number("curl_distortion_m", &C::curl_distortion_m, {0, 1e4}, "curl-noise distortion of the detail, m"),
      numbers("offset_m", &C::offset_m, {-1e7, 1e7}, "cloud-field offset (x, y), m"),
      numbers("wind_mps", &C::wind_mps, {-200, 200}, "wind (x, y), m/s"),
      number("time_s", &C::time_s, {0, 1e7}, "time the wind has blown, s"),
      integer("seed", &C::seed, 0, 65535, "noise seed"),
      choice("phase", &C::phase, cloudPhaseNames(), "two-lobe Henyey-Greenstein or Jendersie-d'Eon droplets"),
      number("g_forward", &C::g_forward, kAsymmetry, "two-lobe HG: forward lobe g"),
      number("g_back", &C::g_back, kAsymmetry, "two-lobe HG: backward lobe g"),
      number("forward_weight", &C::forward_weight, kUnit, "two-lobe HG: weight of the forward lobe"),
      number("droplet_diameter_um", &C::droplet_diameter_um, {5, 50}, "droplet phase: diameter, um"),
      boolean("ambient", &C::ambient, "sky light from the irradiance LUT"),
      integer("ms_octaves", &C::ms_octaves, 1, 8, "Wrenninge octaves; 1 = single scattering"),
      number("ms_attenuation", &C::ms_attenuation, kOpenUnit, "Wrenninge a"),
      number("ms_contribution", &C::ms_contribution, kOpenUnit, "Wrenninge b"),
      number("ms_eccentricity", &C::ms_eccentricity, kOpenUnit, "Wrenninge c"),
      boolean("powder", &C::powder, "powder (dark-edge) term"),
      section("quality", &C::quality, cloudQualityTable(), "march quality"),
  };
  return t;
}

const Table<Scene>& sceneTable() {
  static const Table<Scene> t{
      section("atmosphere", &Scene::atmosphere, atmosphereTable(), "which atmosphere"),
      section("sun", &Scene::sun, sunTable(), "the sun's direction"),
      section("camera", &Scene::camera, cameraTable(), "the capture camera"),
      section("sky", &Scene::sky, skyTable(), "how the sky is computed"),
      section("terrain", &Scene::terrain, terrainTable(), "the demo terrain"),
      section("sky_march", &Scene::sky_march, skyMarchTable(), "brute-force march quality"),
      section("exposure", &Scene::exposure, exposureTable(), "exposure of the tone-mapped image"),
      section("clouds", &Scene::clouds, cloudsTable(), "the cloud layer (docs/clouds.md section 7)"),
      integer("width", &Scene::width, 1, 8192, "image width, pixels"),
      integer("height", &Scene::height, 1, 8192, "image height, pixels"),
  };
  return t;
}

// Checks that involve more than one field.
void checkCloudRelations(const CloudsDesc& c) {
  if (!(c.bottom_m < c.top_m)) {
    fail("clouds.bottom_m must be below clouds.top_m (got " + numberText(c.bottom_m) + " >= " + numberText(c.top_m) +
         ")");
  }
  const int n = c.quality.reprojection_pixels;
  if (n != 1 && n != 4 && n != 16) {
    fail("clouds.quality.reprojection_pixels must be 1, 4 or 16 (got " + std::to_string(n) + ")");
  }
}

void checkRelations(const Scene& s) {
  checkCloudRelations(s.clouds);
  if (s.terrain.enabled && s.camera.projection != Projection::Perspective) {
    fail("terrain.enabled needs camera.projection perspective");
  }
  if (s.atmosphere.preset.empty() && s.atmosphere.file.empty()) fail("atmosphere needs a preset or a file");
}

}  // namespace

std::string projectionName(Projection p) { return nameOf(projectionNames(), p); }
Projection parseProjection(const std::string& name) { return parseName(projectionNames(), name, "projection"); }
std::string skyMethodName(SkyMethod m) { return nameOf(skyMethodNames(), m); }
SkyMethod parseSkyMethod(const std::string& name) { return parseName(skyMethodNames(), name, "sky.method"); }
std::string multipleScatteringName(MultipleScatteringModel m) { return nameOf(multipleScatteringNames(), m); }
MultipleScatteringModel parseMultipleScattering(const std::string& name) {
  return parseName(multipleScatteringNames(), name, "sky.multiple_scattering");
}
std::string cloudPhaseName(CloudPhase p) { return nameOf(cloudPhaseNames(), p); }
CloudPhase parseCloudPhase(const std::string& name) { return parseName(cloudPhaseNames(), name, "clouds.phase"); }
std::string cloudPassName(CloudPass p) { return nameOf(cloudPassNames(), p); }
CloudPass parseCloudPass(const std::string& name) { return parseName(cloudPassNames(), name, "clouds.quality.pass"); }

void validateSceneAgainstAtmosphere(const Scene& s, double atmosphere_top_altitude_m) {
  if (s.clouds.enabled && !(s.clouds.top_m < atmosphere_top_altitude_m)) {
    fail("clouds.top_m must be below the atmosphere's top at " + numberText(atmosphere_top_altitude_m) + " m (got " +
         numberText(s.clouds.top_m) + ")");
  }
}

void validateClouds(const CloudsDesc& c) {
  checkAll(cloudsTable(), c, "clouds");
  checkCloudRelations(c);
}

void validateCamera(const CameraDesc& c) { checkAll(cameraTable(), c, "camera"); }
void validateSun(const SunDesc& s) { checkAll(sunTable(), s, "sun"); }

void validateSky(const SkyDesc& s) { checkAll(skyTable(), s, "sky"); }
void validateTerrain(const TerrainDesc& t) { checkAll(terrainTable(), t, "terrain"); }
void validateSkyMarch(const SkyMarchQuality& q) { checkAll(skyMarchTable(), q, "sky_march"); }
void validateExposure(const ExposureDesc& e) { checkAll(exposureTable(), e, "exposure"); }
void validateAtmosphereDesc(const AtmosphereDesc& a) {
  if (a.preset.empty() && a.file.empty()) fail("atmosphere needs a preset or a file");
}

void validateScene(const Scene& s) {
  checkAll(sceneTable(), s, "");
  checkRelations(s);
}

AtmosphereQuality atmosphereQualityLevel(const std::string& level) {
  AtmosphereQuality q;
  if (level == "default") return q;
  if (level == "low") {
    q.transmittance_width = 64, q.transmittance_height = 16, q.transmittance_segments = 2;
    q.multiple_scattering_size = 16, q.multiple_scattering_steps = 12, q.multiple_scattering_sqrt_directions = 4;
    q.multiple_scattering_orders = 2, q.multiple_scattering_higher_steps = 8;
    q.multiple_scattering_higher_sqrt_directions = 2;
    q.multiple_scattering_mie_table = false;
    q.irradiance_width = 32, q.irradiance_height = 8, q.irradiance_steps = 8, q.irradiance_sqrt_directions = 4;
    q.sky_view_width = 48, q.sky_view_height = 72, q.sky_view_steps = 20;
    q.per_pixel_steps = 16;
    return q;
  }
  if (level == "high") {
    q.transmittance_width = 512, q.transmittance_height = 128, q.transmittance_segments = 8;
    q.multiple_scattering_size = 64, q.multiple_scattering_steps = 48, q.multiple_scattering_sqrt_directions = 12;
    q.multiple_scattering_orders = 5, q.multiple_scattering_higher_steps = 32;
    q.multiple_scattering_higher_sqrt_directions = 8;
    q.irradiance_width = 128, q.irradiance_height = 32, q.irradiance_steps = 32, q.irradiance_sqrt_directions = 16;
    q.sky_view_width = 192, q.sky_view_height = 288, q.sky_view_steps = 80;
    q.per_pixel_steps = 64;
    return q;
  }
  throw std::invalid_argument("sky.quality_level must be low|default|high (got '" + model::printableKey(level) + "')");
}

Scene sceneFromJson(const std::string& text, const std::string& origin) {
  // Every error names the origin (the file) and the JSON path of the value.
  const std::string prefix = origin.empty() ? "" : origin + ": ";
  const Json j = model::parseJsonText(text, origin);
  Scene s;
  try {
    readAll(sceneTable(), s, j, "");
    checkRelations(s);
  } catch (const std::invalid_argument& e) {
    fail(prefix + e.what());
  }
  return s;
}

Scene loadSceneFile(const std::string& path) {
  Scene s = sceneFromJson(model::readInputFile("--scene", path), path);
  // A relative atmosphere file is relative to the scene file.
  if (!s.atmosphere.file.empty() && s.atmosphere.file.front() != '/') {
    const auto slash = path.find_last_of('/');
    if (slash != std::string::npos) s.atmosphere.file = path.substr(0, slash + 1) + s.atmosphere.file;
  }
  return s;
}

std::string sceneToJson(const Scene& scene) { return writeAll(sceneTable(), scene).dump(2); }

}  // namespace sky
