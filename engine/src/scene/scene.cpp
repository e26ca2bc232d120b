#include "sky/scene.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace sky {
namespace {

void checkRange(const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << field << " must be in [" << lo << ", " << hi << "] (got " << v << ")";
    throw std::invalid_argument(s.str());
  }
}

void checkRange(const char* field, int v, int lo, int hi) {
  if (v < lo || v > hi) {
    throw std::invalid_argument(std::string(field) + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] (got " + std::to_string(v) + ")");
  }
}

// For ranges open at the low end, (lo, hi].
void checkRangeOpenLow(const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v <= lo || v > hi) {
    std::ostringstream s;
    s << field << " must be in (" << lo << ", " << hi << "] (got " << v << ")";
    throw std::invalid_argument(s.str());
  }
}

void validateClouds(const CloudsDesc& c) {
  checkRange("clouds.bottom_m", c.bottom_m, 0.0, 30000.0);
  checkRange("clouds.top_m", c.top_m, 0.0, 30000.0);
  if (!(c.bottom_m < c.top_m)) {
    std::ostringstream s;
    s << "clouds.bottom_m must be below clouds.top_m (got " << c.bottom_m << " >= " << c.top_m << ")";
    throw std::invalid_argument(s.str());
  }
  checkRange("clouds.coverage", c.coverage, 0.0, 1.0);
  checkRange("clouds.cloud_type", c.cloud_type, 0.0, 1.0);
  checkRange("clouds.type_variation", c.type_variation, 0.0, 1.0);
  checkRange("clouds.extinction_per_m", c.extinction_per_m, 0.0, 1.0);
  checkRange("clouds.albedo", c.albedo, 0.0, 1.0);
  checkRange("clouds.weather_period_m", c.weather_period_m, 1000.0, 1e6);
  checkRange("clouds.base_scale_m", c.base_scale_m, 100.0, 1e5);
  checkRange("clouds.detail_scale_m", c.detail_scale_m, 10.0, 1e4);
  checkRange("clouds.detail_strength", c.detail_strength, 0.0, 0.9);
  checkRange("clouds.curl_distortion_m", c.curl_distortion_m, 0.0, 1e4);
  for (double v : c.offset_m) checkRange("clouds.offset_m", v, -1e7, 1e7);
  for (double v : c.wind_mps) checkRange("clouds.wind_mps", v, -200.0, 200.0);
  checkRange("clouds.time_s", c.time_s, 0.0, 1e7);
  checkRange("clouds.seed", c.seed, 0, 65535);
  checkRange("clouds.g_forward", c.g_forward, -0.9999, 0.9999);
  checkRange("clouds.g_back", c.g_back, -0.9999, 0.9999);
  checkRange("clouds.forward_weight", c.forward_weight, 0.0, 1.0);
  checkRange("clouds.droplet_diameter_um", c.droplet_diameter_um, 5.0, 50.0);
  checkRange("clouds.ms_octaves", c.ms_octaves, 1, 8);
  checkRangeOpenLow("clouds.ms_attenuation", c.ms_attenuation, 0.0, 1.0);
  checkRangeOpenLow("clouds.ms_contribution", c.ms_contribution, 0.0, 1.0);
  checkRangeOpenLow("clouds.ms_eccentricity", c.ms_eccentricity, 0.0, 1.0);
  const CloudQuality& q = c.quality;
  checkRange("clouds.quality.steps", q.steps, 1, 1024);
  checkRange("clouds.quality.light_steps", q.light_steps, 0, 64);
  checkRange("clouds.quality.shadow_map_size", q.shadow_map_size, 16, 4096);
  checkRangeOpenLow("clouds.quality.resolution_scale", q.resolution_scale, 0.0, 1.0);
  if (q.reprojection_pixels != 1 && q.reprojection_pixels != 4 && q.reprojection_pixels != 16) {
    throw std::invalid_argument("clouds.quality.reprojection_pixels must be 1, 4 or 16 (got " +
                                std::to_string(q.reprojection_pixels) + ")");
  }
}

// Reads a 2-vector field.
void readPair(const nlohmann::json& j, const char* key, double (&out)[2], const std::string& where) {
  if (!j.contains(key)) return;
  std::vector<double> v;
  try {
    v = j.at(key).get<std::vector<double>>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(where + "." + key + " has the wrong type");
  }
  if (v.size() != 2) throw std::invalid_argument(where + "." + key + " must have 2 values (x, y)");
  out[0] = v[0];
  out[1] = v[1];
}

// Reads j[key] into out when present; rejects keys the scene format does not have.
template <typename T>
void read(const nlohmann::json& j, const char* key, T& out, const std::string& where) {
  if (!j.contains(key)) return;
  try {
    out = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(where + "." + key + " has the wrong type");
  }
}

void rejectUnknown(const nlohmann::json& j, const std::set<std::string>& known, const std::string& where) {
  if (!j.is_object()) throw std::invalid_argument(where + " must be an object");
  for (const auto& [k, v] : j.items()) {
    (void)v;
    if (!known.count(k)) throw std::invalid_argument("unknown field " + where + "." + k);
  }
}

void readClouds(const nlohmann::json& a, CloudsDesc& c) {
  rejectUnknown(a,
                {"enabled", "bottom_m", "top_m", "coverage", "cloud_type", "type_variation", "extinction_per_m",
                 "albedo", "weather_period_m", "base_scale_m", "detail_scale_m", "detail_strength",
                 "curl_distortion_m", "offset_m", "wind_mps", "time_s", "seed", "phase", "g_forward", "g_back",
                 "forward_weight", "droplet_diameter_um", "ambient", "ms_octaves", "ms_attenuation",
                 "ms_contribution", "ms_eccentricity", "powder", "quality"},
                "clouds");
  const std::pair<const char*, double*> numbers[] = {
      {"bottom_m", &c.bottom_m}, {"top_m", &c.top_m}, {"coverage", &c.coverage}, {"cloud_type", &c.cloud_type},
      {"type_variation", &c.type_variation}, {"extinction_per_m", &c.extinction_per_m}, {"albedo", &c.albedo},
      {"weather_period_m", &c.weather_period_m}, {"base_scale_m", &c.base_scale_m},
      {"detail_scale_m", &c.detail_scale_m}, {"detail_strength", &c.detail_strength},
      {"curl_distortion_m", &c.curl_distortion_m}, {"time_s", &c.time_s}, {"g_forward", &c.g_forward},
      {"g_back", &c.g_back}, {"forward_weight", &c.forward_weight}, {"droplet_diameter_um", &c.droplet_diameter_um},
      {"ms_attenuation", &c.ms_attenuation}, {"ms_contribution", &c.ms_contribution},
      {"ms_eccentricity", &c.ms_eccentricity}};
  for (const auto& [k, p] : numbers) read(a, k, *p, "clouds");
  read(a, "enabled", c.enabled, "clouds");
  read(a, "seed", c.seed, "clouds");
  read(a, "ambient", c.ambient, "clouds");
  read(a, "ms_octaves", c.ms_octaves, "clouds");
  read(a, "powder", c.powder, "clouds");
  readPair(a, "offset_m", c.offset_m, "clouds");
  readPair(a, "wind_mps", c.wind_mps, "clouds");
  std::string phase = cloudPhaseName(c.phase);
  read(a, "phase", phase, "clouds");
  c.phase = parseCloudPhase(phase);
  if (a.contains("quality")) {
    const auto& q = a["quality"];
    rejectUnknown(q, {"steps", "light_steps", "shadow_map", "shadow_map_size", "shadow_atmosphere", "resolution_scale",
                      "reprojection", "reprojection_pixels", "pass"},
                  "clouds.quality");
    CloudQuality& o = c.quality;
    read(q, "steps", o.steps, "clouds.quality");
    read(q, "light_steps", o.light_steps, "clouds.quality");
    read(q, "shadow_map", o.shadow_map, "clouds.quality");
    read(q, "shadow_map_size", o.shadow_map_size, "clouds.quality");
    read(q, "shadow_atmosphere", o.shadow_atmosphere, "clouds.quality");
    read(q, "resolution_scale", o.resolution_scale, "clouds.quality");
    read(q, "reprojection", o.reprojection, "clouds.quality");
    read(q, "reprojection_pixels", o.reprojection_pixels, "clouds.quality");
    std::string pass = cloudPassName(o.pass);
    read(q, "pass", pass, "clouds.quality");
    o.pass = parseCloudPass(pass);
  }
}

}  // namespace

std::string projectionName(Projection p) { return p == Projection::Equirect ? "equirect" : "perspective"; }

Projection parseProjection(const std::string& name) {
  if (name == "perspective") return Projection::Perspective;
  if (name == "equirect") return Projection::Equirect;
  throw std::invalid_argument("projection must be perspective|equirect (got '" + name + "')");
}

std::string skyMethodName(SkyMethod m) {
  switch (m) {
    case SkyMethod::Lut: return "lut";
    case SkyMethod::PerPixel: return "per_pixel";
    case SkyMethod::BruteForce: return "brute_force";
  }
  return "?";
}

SkyMethod parseSkyMethod(const std::string& name) {
  if (name == "lut") return SkyMethod::Lut;
  if (name == "per_pixel") return SkyMethod::PerPixel;
  if (name == "brute_force") return SkyMethod::BruteForce;
  throw std::invalid_argument("sky.method must be lut|per_pixel|brute_force (got '" + name + "')");
}

std::string multipleScatteringName(MultipleScatteringModel m) {
  return m == MultipleScatteringModel::Hillaire ? "hillaire" : "directional";
}

MultipleScatteringModel parseMultipleScattering(const std::string& name) {
  if (name == "hillaire") return MultipleScatteringModel::Hillaire;
  if (name == "directional") return MultipleScatteringModel::Directional;
  throw std::invalid_argument("sky.multiple_scattering must be hillaire|directional (got '" + name + "')");
}

std::string cloudPhaseName(CloudPhase p) { return p == CloudPhase::Droplet ? "droplet" : "two_lobe_hg"; }

CloudPhase parseCloudPhase(const std::string& name) {
  if (name == "two_lobe_hg") return CloudPhase::TwoLobeHg;
  if (name == "droplet") return CloudPhase::Droplet;
  throw std::invalid_argument("clouds.phase must be two_lobe_hg|droplet (got '" + name + "')");
}

std::string cloudPassName(CloudPass p) { return p == CloudPass::Compute ? "compute" : "fragment"; }

CloudPass parseCloudPass(const std::string& name) {
  if (name == "fragment") return CloudPass::Fragment;
  if (name == "compute") return CloudPass::Compute;
  throw std::invalid_argument("clouds.quality.pass must be fragment|compute (got '" + name + "')");
}

void validateSceneAgainstAtmosphere(const Scene& s, double atmosphere_top_altitude_m) {
  if (s.clouds.enabled && !(s.clouds.top_m < atmosphere_top_altitude_m)) {
    std::ostringstream m;
    m << "clouds.top_m must be below the atmosphere's top at " << atmosphere_top_altitude_m << " m (got "
      << s.clouds.top_m << ")";
    throw std::invalid_argument(m.str());
  }
}

void validateScene(const Scene& s) {
  validateClouds(s.clouds);
  const AtmosphereQuality& q = s.sky.quality;
  checkRange("sky.quality.transmittance_width", q.transmittance_width, 4, 4096);
  checkRange("sky.quality.transmittance_height", q.transmittance_height, 4, 4096);
  checkRange("sky.quality.transmittance_segments", q.transmittance_segments, 1, 64);
  checkRange("sky.quality.multiple_scattering_size", q.multiple_scattering_size, 4, 256);
  checkRange("sky.quality.multiple_scattering_steps", q.multiple_scattering_steps, 1, 256);
  checkRange("sky.quality.multiple_scattering_sqrt_directions", q.multiple_scattering_sqrt_directions, 2, 64);
  checkRange("sky.quality.multiple_scattering_orders", q.multiple_scattering_orders, 1, 16);
  checkRange("sky.quality.multiple_scattering_higher_steps", q.multiple_scattering_higher_steps, 1, 256);
  checkRange("sky.quality.multiple_scattering_higher_sqrt_directions", q.multiple_scattering_higher_sqrt_directions, 2, 64);
  checkRange("sky.quality.irradiance_width", q.irradiance_width, 4, 1024);
  checkRange("sky.quality.irradiance_height", q.irradiance_height, 4, 1024);
  checkRange("sky.quality.irradiance_steps", q.irradiance_steps, 1, 256);
  checkRange("sky.quality.irradiance_sqrt_directions", q.irradiance_sqrt_directions, 2, 64);
  checkRange("sky.quality.sky_view_width", q.sky_view_width, 4, 4096);
  checkRange("sky.quality.sky_view_height", q.sky_view_height, 4, 4096);
  checkRange("sky.quality.sky_view_steps", q.sky_view_steps, 1, 1024);
  checkRange("sky.quality.per_pixel_steps", q.per_pixel_steps, 1, 1024);
  checkRange("sky.quality.aerial_perspective_size", q.aerial_perspective_size, 4, 256);
  checkRange("sky.quality.aerial_perspective_steps", q.aerial_perspective_steps, 1, 64);
  checkRange("sky.quality.aerial_perspective_distance_m", q.aerial_perspective_distance_m, 100.0, 1e6);
  checkRange("terrain.cells", s.terrain.cells, 1, 2048);
  checkRange("terrain.extent_m", s.terrain.extent_m, 10.0, 1e6);
  checkRange("terrain.height_m", s.terrain.height_m, 0.0, 1e4);
  for (double a : s.terrain.albedo) checkRange("terrain.albedo", a, 0.0, 1.0);
  if (s.terrain.enabled && s.camera.projection != Projection::Perspective) {
    throw std::invalid_argument("terrain.enabled needs camera.projection perspective");
  }
  checkRange("sun.zenith_deg", s.sun.zenith_deg, 0.0, 180.0);
  checkRange("sun.azimuth_deg", s.sun.azimuth_deg, -360.0, 360.0);
  checkRange("camera.altitude_m", s.camera.altitude_m, 0.0, 1e8);
  checkRange("camera.heading_deg", s.camera.heading_deg, -360.0, 360.0);
  checkRange("camera.pitch_deg", s.camera.pitch_deg, -90.0, 90.0);
  checkRange("camera.fov_deg", s.camera.fov_deg, 1.0, 179.0);
  checkRange("sky_march.primary_steps", s.sky_march.primary_steps, 1, 1024);
  checkRange("sky_march.light_steps", s.sky_march.light_steps, 1, 256);
  checkRange("exposure.ev100", s.exposure.ev100, -10.0, 30.0);
  checkRange("width", s.width, 1, 8192);
  checkRange("height", s.height, 1, 8192);
  if (s.atmosphere.preset.empty() && s.atmosphere.file.empty()) {
    throw std::invalid_argument("atmosphere needs a preset or a file");
  }
}

AtmosphereQuality atmosphereQualityLevel(const std::string& level) {
  AtmosphereQuality q;
  if (level == "default") return q;
  if (level == "low") {
    q.transmittance_width = 64, q.transmittance_height = 16, q.transmittance_segments = 2;
    q.multiple_scattering_size = 16, q.multiple_scattering_steps = 12, q.multiple_scattering_sqrt_directions = 4;
    q.multiple_scattering_orders = 2, q.multiple_scattering_higher_steps = 8;
    q.multiple_scattering_higher_sqrt_directions = 2;
    q.irradiance_width = 32, q.irradiance_height = 8, q.irradiance_steps = 8, q.irradiance_sqrt_directions = 4;
    q.sky_view_width = 96, q.sky_view_height = 54, q.sky_view_steps = 15;
    q.per_pixel_steps = 16;
    return q;
  }
  if (level == "high") {
    q.transmittance_width = 512, q.transmittance_height = 128, q.transmittance_segments = 8;
    q.multiple_scattering_size = 64, q.multiple_scattering_steps = 48, q.multiple_scattering_sqrt_directions = 12;
    q.multiple_scattering_orders = 5, q.multiple_scattering_higher_steps = 32;
    q.multiple_scattering_higher_sqrt_directions = 8;
    q.irradiance_width = 128, q.irradiance_height = 32, q.irradiance_steps = 32, q.irradiance_sqrt_directions = 16;
    q.sky_view_width = 384, q.sky_view_height = 216, q.sky_view_steps = 60;
    q.per_pixel_steps = 64;
    return q;
  }
  throw std::invalid_argument("sky.quality_level must be low|default|high (got '" + level + "')");
}

Scene loadSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--scene: cannot read " + path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument("--scene " + path + ": " + e.what());
  }
  Scene s;
  rejectUnknown(j, {"atmosphere", "sun", "camera", "sky", "terrain", "sky_march", "exposure", "clouds", "width",
                    "height"},
                "scene");
  if (j.contains("terrain")) {
    const auto& a = j["terrain"];
    rejectUnknown(a, {"enabled", "cells", "extent_m", "height_m", "albedo"}, "terrain");
    read(a, "enabled", s.terrain.enabled, "terrain");
    read(a, "cells", s.terrain.cells, "terrain");
    read(a, "extent_m", s.terrain.extent_m, "terrain");
    read(a, "height_m", s.terrain.height_m, "terrain");
    if (a.contains("albedo")) {
      std::vector<double> v;
      read(a, "albedo", v, "terrain");
      if (v.size() != 3) throw std::invalid_argument("terrain.albedo must have 3 values (680, 550, 440 nm)");
      for (int c = 0; c < 3; ++c) s.terrain.albedo[c] = v[static_cast<size_t>(c)];
    }
  }
  if (j.contains("atmosphere")) {
    const auto& a = j["atmosphere"];
    rejectUnknown(a, {"preset", "file"}, "atmosphere");
    read(a, "preset", s.atmosphere.preset, "atmosphere");
    read(a, "file", s.atmosphere.file, "atmosphere");
  }
  if (j.contains("sun")) {
    const auto& a = j["sun"];
    rejectUnknown(a, {"zenith_deg", "azimuth_deg"}, "sun");
    read(a, "zenith_deg", s.sun.zenith_deg, "sun");
    read(a, "azimuth_deg", s.sun.azimuth_deg, "sun");
  }
  if (j.contains("camera")) {
    const auto& a = j["camera"];
    rejectUnknown(a, {"altitude_m", "projection", "heading_deg", "pitch_deg", "fov_deg"}, "camera");
    read(a, "altitude_m", s.camera.altitude_m, "camera");
    std::string projection = projectionName(s.camera.projection);
    read(a, "projection", projection, "camera");
    s.camera.projection = parseProjection(projection);
    read(a, "heading_deg", s.camera.heading_deg, "camera");
    read(a, "pitch_deg", s.camera.pitch_deg, "camera");
    read(a, "fov_deg", s.camera.fov_deg, "camera");
  }
  if (j.contains("sky")) {
    const auto& a = j["sky"];
    rejectUnknown(a, {"method", "multiple_scattering", "sun_disc", "quality_level", "quality"}, "sky");
    if (a.contains("quality_level")) {
      std::string level;
      read(a, "quality_level", level, "sky");
      s.sky.quality = atmosphereQualityLevel(level);
    }
    std::string ms = multipleScatteringName(s.sky.multiple_scattering);
    read(a, "multiple_scattering", ms, "sky");
    s.sky.multiple_scattering = parseMultipleScattering(ms);
    std::string method = skyMethodName(s.sky.method);
    read(a, "method", method, "sky");
    s.sky.method = parseSkyMethod(method);
    read(a, "sun_disc", s.sky.sun_disc, "sky");
    if (a.contains("quality")) {
      const auto& q = a["quality"];
      AtmosphereQuality& o = s.sky.quality;
      const std::pair<const char*, int*> fields[] = {
          {"transmittance_width", &o.transmittance_width}, {"transmittance_height", &o.transmittance_height},
          {"transmittance_segments", &o.transmittance_segments},
          {"multiple_scattering_size", &o.multiple_scattering_size},
          {"multiple_scattering_steps", &o.multiple_scattering_steps},
          {"multiple_scattering_sqrt_directions", &o.multiple_scattering_sqrt_directions},
          {"multiple_scattering_orders", &o.multiple_scattering_orders},
          {"multiple_scattering_higher_steps", &o.multiple_scattering_higher_steps},
          {"multiple_scattering_higher_sqrt_directions", &o.multiple_scattering_higher_sqrt_directions},
          {"irradiance_width", &o.irradiance_width}, {"irradiance_height", &o.irradiance_height},
          {"irradiance_steps", &o.irradiance_steps}, {"irradiance_sqrt_directions", &o.irradiance_sqrt_directions},
          {"sky_view_width", &o.sky_view_width}, {"sky_view_height", &o.sky_view_height},
          {"sky_view_steps", &o.sky_view_steps}, {"per_pixel_steps", &o.per_pixel_steps},
          {"aerial_perspective_size", &o.aerial_perspective_size},
          {"aerial_perspective_steps", &o.aerial_perspective_steps}};
      std::set<std::string> known{"aerial_perspective_distance_m"};
      for (const auto& [k, p] : fields) known.insert(k);
      read(q, "aerial_perspective_distance_m", o.aerial_perspective_distance_m, "sky.quality");
      rejectUnknown(q, known, "sky.quality");
      for (const auto& [k, p] : fields) read(q, k, *p, "sky.quality");
    }
  }
  if (j.contains("sky_march")) {
    const auto& a = j["sky_march"];
    rejectUnknown(a, {"primary_steps", "light_steps"}, "sky_march");
    read(a, "primary_steps", s.sky_march.primary_steps, "sky_march");
    read(a, "light_steps", s.sky_march.light_steps, "sky_march");
  }
  if (j.contains("exposure")) {
    const auto& a = j["exposure"];
    rejectUnknown(a, {"ev100"}, "exposure");
    read(a, "ev100", s.exposure.ev100, "exposure");
  }
  if (j.contains("clouds")) readClouds(j["clouds"], s.clouds);
  read(j, "width", s.width, "scene");
  read(j, "height", s.height, "scene");
  // A relative atmosphere file is relative to the scene file.
  if (!s.atmosphere.file.empty() && s.atmosphere.file.front() != '/') {
    const auto slash = path.find_last_of('/');
    if (slash != std::string::npos) s.atmosphere.file = path.substr(0, slash + 1) + s.atmosphere.file;
  }
  validateScene(s);
  return s;
}

}  // namespace sky
