#include "sky/frame_plan.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "clouds/cloud_reprojection_plan.h"

namespace sky {

bool FramePlan::has(const std::string& name) const {
  return std::any_of(passes.begin(), passes.end(), [&](const PlannedPass& p) { return p.name == name; });
}

std::string FramePlan::toJson() const {
  nlohmann::json j = nlohmann::json::array();
  for (const PlannedPass& p : passes) {
    nlohmann::json defines = nlohmann::json::object();
    for (const auto& [k, v] : p.defines) defines[k] = v;
    j.push_back({{"name", p.name}, {"stage", p.stage}, {"shaders", p.shaders},
                 {"defines", defines}, {"reason", p.reason},
                 {"samples_per_pixel", p.samples_per_pixel}, {"loop_iterations", p.loop_iterations}});
  }
  return nlohmann::json{{"passes", j}}.dump(2);
}

namespace {

std::string str(long long v) { return std::to_string(v); }

void planBruteForce(const Scene& scene, FramePlan& plan) {
  const long long n = scene.sky_march.primary_steps, m = scene.sky_march.light_steps;
  plan.passes.push_back(
      {"brute_force_sky", "fragment",
       {"common/fullscreen.vert", "atmosphere/brute_force_sky.frag"},
       {{"SKY_EQUIRECT", scene.camera.projection == Projection::Equirect ? "1" : "0"}},
       "sky.method brute_force: per-pixel single-scattering march (" + str(n) + " primary x " + str(m) +
           " light steps), no LUTs",
       // N primary samples, each with M light samples; M more for the ground's sun ray.
       n * (m + 1) + m, n * (m + 1) + m});
}

// Clouds (docs/clouds.md): noise volumes and weather map once per seed and the shadow map,
// before the terrain (which the clouds shadow), then the march (after the terrain, whose depth
// ends its rays).
void planCloudVolumes(const Scene& scene, const FrameCache& cache, FramePlan& plan) {
  const CloudsDesc& c = scene.clouds;
  if (!c.enabled) return;
  const std::string seed = std::to_string(c.seed);
  if (cache.cloud_noise_seed != c.seed) {
    // Per base texel: 5 Perlin octaves x 8 corners and 5 distinct Worley frequencies x 27 cells.
    plan.passes.push_back({"cloud_noise", "compute", {"clouds/cloud_noise.comp"}, {},
                           "clouds.seed " + seed + ": base 128^3, detail 32^3 and curl 128^2 noise not built for it",
                           0, 5 * 8 + 5 * 27});
  }
  if (cache.cloud_weather_seed != c.seed) {
    plan.passes.push_back({"cloud_weather", "compute", {"clouds/cloud_weather.comp"}, {},
                           "clouds.seed " + seed + ": 512^2 weather map not built for it", 0, (4 + 2 + 3) * 8});
  }
  if (c.quality.shadow_map || c.quality.shadow_atmosphere) {
    // (K - 1) slice intervals x 2 midpoint samples per texel.
    const long long n = c.quality.shadow_map_size, per_texel = 2LL * (kCloudShadowSlices - 1);
    const std::string why = c.quality.shadow_map ? "clouds.quality.shadow_map" : "clouds.quality.shadow_atmosphere";
    plan.passes.push_back({"cloud_shadow_map", "compute", {"clouds/cloud_shadow_map.comp"}, {},
                           why + ": " + std::to_string(n) + "^2 x " +
                               std::to_string(kCloudShadowSlices) + " optical-depth slices from the sun, " +
                               std::to_string(per_texel) + " density samples per texel (every frame)",
                           0, per_texel});
  }
}

void planClouds(const Scene& scene, bool opaque, FramePlan& plan) {
  const CloudsDesc& c = scene.clouds;
  if (!c.enabled) return;
  // View samples (fine steps and coarse probes, plus the step-backs); each fine step in cloud
  // marches light_steps more samples towards the sun. Loop iterations per invocation: the view
  // loop, and in each of its iterations the light loop (light_steps + 1 with its exit) and the
  // octave loop (ms_octaves + 1), counted as if none were unrolled.
  const long long view = c.quality.steps + kCloudMarchStepBacks;
  const long long light = c.quality.light_steps;
  const bool compute = c.quality.pass == CloudPass::Compute;
  plan.passes.push_back(
      {"cloud_march", compute ? "compute" : "fragment",
       compute ? std::vector<std::string>{"clouds/cloud_march.comp"}
               : std::vector<std::string>{"common/fullscreen.vert", "clouds/cloud_march.frag"},
       {{"SKY_EQUIRECT", scene.camera.projection == Projection::Equirect ? "1" : "0"},
        {"CLOUD_OPAQUE", opaque ? "1" : "0"}, {"CLOUD_SHADOW_MAP", c.quality.shadow_map ? "1" : "0"}},
       "clouds.enabled: " + std::to_string(c.quality.steps) + " view steps x " + std::to_string(light) +
           " light steps" + (c.quality.shadow_map ? " outside the shadow map" : "") + ", " +
           std::to_string(c.ms_octaves) + " octave(s), " + cloudPassName(c.quality.pass) +
           " pass at resolution scale " + std::to_string(c.quality.resolution_scale),
       view * (1 + light), view * (1 + (light + 1) + std::min(c.ms_octaves + 1, 8))});
  planCloudReprojection(scene, plan);  // reprojection: 1 of N pixels, then the resolve pass
}

void planLutSky(const Scene& scene, const FrameCache& cache, FramePlan& plan) {
  const AtmosphereQuality& q = scene.sky.quality;
  const std::pair<std::string, std::string> ms_define{
      "SKY_MS_DIRECTIONAL", scene.sky.multiple_scattering == MultipleScatteringModel::Directional ? "1" : "0"};
  const std::string ms_name = multipleScatteringName(scene.sky.multiple_scattering);
  if (!cache.atmosphere_luts_valid) {
    const std::string why = "atmosphere or its LUT quality changed since the last build";
    // Each smooth piece of a ray (<= 2 halves x (8 kinks + 1)) takes segments x 8 nodes.
    plan.passes.push_back({"transmittance_lut", "compute", {"atmosphere/transmittance_lut.comp"}, {}, why,
                           18LL * q.transmittance_segments * 8, 18LL * q.transmittance_segments});
    const long long ms_dirs = 1LL * q.multiple_scattering_sqrt_directions * q.multiple_scattering_sqrt_directions;
    const long long ms_higher = 1LL * q.multiple_scattering_higher_sqrt_directions *
                                q.multiple_scattering_higher_sqrt_directions * q.multiple_scattering_higher_steps;
    const bool directional = scene.sky.multiple_scattering == MultipleScatteringModel::Directional;
    plan.passes.push_back({"multiple_scattering_lut", "compute",
                           {ms_name == "directional" ? "atmosphere/directional_ms_lut.comp"
                                                     : "atmosphere/multiple_scattering_lut.comp"},
                           {ms_define}, why + " (" + ms_name + " model" +
                               (directional ? ", " + std::to_string(q.multiple_scattering_orders) + " orders)" : ")"),
                           ms_dirs * q.multiple_scattering_steps +
                               (directional ? (q.multiple_scattering_orders - 1) * ms_higher : 0),
                           ms_dirs * (q.multiple_scattering_steps + 1)});
    // Marched for both models: the directional field's clamped-cosine convolution was measured
    // 33-136% too high at 20-40 km (light from below dominates there; 10 SH cannot separate it).
    const long long irr_dirs = 1LL * q.irradiance_sqrt_directions * q.irradiance_sqrt_directions;
    plan.passes.push_back({"irradiance_lut", "compute", {"atmosphere/irradiance_lut.comp"}, {ms_define}, why,
                           irr_dirs * q.irradiance_steps, irr_dirs * (q.irradiance_steps + 1)});
  }
  const bool camera_inside = scene.camera.altitude_m < cache.atmosphere_top_altitude_m;
  if (cache.host_geometry && scene.camera.projection != Projection::Perspective) {
    throw std::invalid_argument("host opaque geometry needs camera.projection perspective");
  }
  const bool use_sky_view = scene.sky.method == SkyMethod::Lut && camera_inside;
  if (scene.terrain.enabled && cache.host_geometry) {
    throw std::invalid_argument("terrain.enabled and host opaque geometry exclude each other: clear one");
  }
  const bool opaque = scene.terrain.enabled || cache.host_geometry;
  const bool clouds = scene.clouds.enabled;
  const std::string shadow_map = clouds && scene.clouds.quality.shadow_map ? "1" : "0";
  // The clouds shadow the ground (sky pass) and the terrain: their sun term times the clouds'
  // transmittance towards the sun, by a light march of clouds.quality.light_steps (+1 for its
  // exit) or the shadow map, per ground or terrain pixel.
  const long long shadow_samples = clouds ? scene.clouds.quality.light_steps : 0;
  planCloudVolumes(scene, cache, plan);
  if (opaque) {
    const long long cells = scene.terrain.cells;
    if (scene.terrain.enabled) {
      plan.passes.push_back({"terrain", "fragment", {"scene/terrain.vert", "scene/terrain.frag"},
                             {{"TERRAIN_CLOUDS", clouds ? "1" : "0"}, {"CLOUD_SHADOW_MAP", shadow_map}},
                             "terrain.enabled: " + std::to_string(cells) + "^2 quads into scene_color + depth" +
                                 (clouds ? "; sun term shadowed by the clouds" : ""),
                             shadow_samples, clouds ? shadow_samples + 1 : 0});
    }
  }
  // The froxels serve opaque geometry and the clouds (aerial perspective at the cloud distance).
  if (use_sky_view && (opaque || scene.clouds.enabled)) {
    const long long n = q.aerial_perspective_size;
    // clouds.quality.shadow_atmosphere: the clouds shadow the froxels' single scattering.
    const bool crepuscular = scene.clouds.enabled && scene.clouds.quality.shadow_atmosphere;
    plan.passes.push_back({"aerial_perspective_lut", "compute", {"atmosphere/aerial_perspective_lut.comp"},
                           {ms_define, {"AP_CLOUD_SHADOWS", crepuscular ? "1" : "0"}},
                           std::string(opaque ? "opaque geometry" : "clouds") +
                               " in view: froxel in-scattering and transmittance" +
                               (crepuscular ? "; sun term shadowed by the cloud shadow map (crepuscular rays)" : ""),
                           n * q.aerial_perspective_steps, n * q.aerial_perspective_steps});
  }
  if (use_sky_view && !cache.sky_view_valid) {
    plan.passes.push_back({"sky_view_lut", "compute", {"atmosphere/sky_view_lut.comp"}, {ms_define},
                           "camera altitude, sun zenith or the atmosphere changed",
                           q.sky_view_steps, q.sky_view_steps});
  }
  std::string reason;
  if (use_sky_view) reason = "sky from the sky-view LUT, ground and sun disc per pixel";
  if (opaque) reason += use_sky_view ? "; aerial perspective over opaque geometry from the froxels"
                                     : "; the march ends on opaque geometry";
  else if (!camera_inside) reason = "camera above the atmosphere: per-pixel march (a sky-view LUT cannot serve it)";
  else reason = "sky.method per_pixel: per-pixel march fed by the transmittance and multiple-scattering LUTs";
  long long per_pixel = use_sky_view ? 0 : q.per_pixel_steps;
  long long per_pixel_loops = per_pixel;
  planClouds(scene, opaque, plan);
  if (clouds) {
    reason += use_sky_view ? "; clouds composited with froxel aerial perspective at their distance"
                           : "; clouds composited with transmittance-LUT aerial perspective at their distance";
    reason += "; ground pixels: cloud shadow on the sun term (" +
              (shadow_map == "1" ? std::string("shadow map, light march outside it")
                                 : std::to_string(scene.clouds.quality.light_steps) + "-step light march") + ")";
    per_pixel += shadow_samples;
    per_pixel_loops += shadow_samples + 1;
  }
  plan.passes.push_back(
      {"sky", "fragment", {"atmosphere/sky.vert", "atmosphere/sky.frag"},
       {{"SKY_EQUIRECT", scene.camera.projection == Projection::Equirect ? "1" : "0"},
        {"SKY_PER_PIXEL_MARCH", use_sky_view ? "0" : "1"}, ms_define, {"SKY_OPAQUE", opaque ? "1" : "0"},
        {"SKY_CLOUDS", clouds ? "1" : "0"}, {"CLOUD_SHADOW_MAP", shadow_map}},
       reason, per_pixel, per_pixel_loops});
}

}  // namespace

FramePlan planFrame(const Scene& scene, const OutputRequest& output, const FrameCache& cache) {
  validateScene(scene);
  FramePlan plan;
  if (scene.sky.method == SkyMethod::BruteForce) {
    if (scene.clouds.enabled) {
      throw std::invalid_argument("clouds.enabled needs sky.method lut or per_pixel (brute_force has no cloud composite)");
    }
    planBruteForce(scene, plan);
  } else {
    planLutSky(scene, cache, plan);
  }
  if (output.tonemapped) {
    plan.passes.push_back({"tonemap", "fragment", {"common/fullscreen.vert", "post/tonemap.frag"}, {},
                           "8-bit sRGB output requested: exposure EV100 " +
                               std::to_string(scene.exposure.ev100) + ", ACES fit",
                           0, 0});
  }
  return plan;
}

}  // namespace sky
