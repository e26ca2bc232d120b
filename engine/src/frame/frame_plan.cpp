#include "sky/frame_plan.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "atmosphere/atmosphere_params.h"
#include "clouds/cloud_reprojection_plan.h"
#include "frame/pass_table.h"

namespace sky {

std::string PlannedPass::define(const std::string& key) const {
  for (const auto& [k, v] : defines) {
    if (k == key) return v;
  }
  return "";
}

bool FramePlan::has(const std::string& name) const {
  return std::any_of(passes.begin(), passes.end(), [&](const PlannedPass& p) { return p.name == name; });
}

std::string passScheduleName(PassSchedule s) {
  switch (s) {
    case PassSchedule::AtmosphereChange: return "atmosphere_change";
    case PassSchedule::SkyViewChange: return "sky_view_change";
    case PassSchedule::CloudSeedChange: return "cloud_seed_change";
    case PassSchedule::EveryFrame: return "every_frame";
  }
  return "?";
}

std::string FramePlan::toJson() const {
  nlohmann::json j = nlohmann::json::array();
  for (const PlannedPass& p : passes) {
    nlohmann::json defines = nlohmann::json::object();
    for (const auto& [k, v] : p.defines) defines[k] = v;
    nlohmann::json programs = nlohmann::json::array();
    for (const ShaderProgram& s : p.programs) {
      nlohmann::json files = nlohmann::json::array();
      for (const std::string* f : {&s.vertex, &s.fragment, &s.compute}) {
        if (!f->empty()) files.push_back(*f);
      }
      programs.push_back(files);
    }
    const PassDesc& d = passDesc(p.id);
    j.push_back({{"name", p.name}, {"stage", p.stage}, {"programs", programs}, {"defines", defines},
                 {"schedule", passScheduleName(p.schedule)}, {"reason", p.reason},
                 {"inputs", d.inputs}, {"outputs", d.outputs},
                 {"samples_per_pixel", p.samples_per_pixel}, {"loop_iterations", p.loop_iterations}});
  }
  return nlohmann::json{{"passes", j}}.dump(2);
}

namespace {

using Defines = std::vector<std::pair<std::string, std::string>>;

std::string str(long long v) { return std::to_string(v); }
const char* flag(bool b) { return b ? "1" : "0"; }

void planBruteForce(const Scene& scene, const PlanContext& ctx, FramePlan& plan) {
  const long long n = scene.sky_march.primary_steps, m = scene.sky_march.light_steps;
  plan.passes.push_back(makePlannedPass(
      PassId::BruteForceSky, "", {{"SKY_EQUIRECT", flag(ctx.equirect)}}, PassSchedule::EveryFrame,
      "sky.method brute_force: per-pixel single-scattering march (" + str(n) + " primary x " + str(m) +
          " light steps), no LUTs",
      // N primary samples, each with M light samples; M more for the ground's sun ray.
      n * (m + 1) + m, n * (m + 1) + m));
}

// Clouds (docs/clouds.md): noise volumes and weather map once per seed and the shadow map,
// before the terrain (which the clouds shadow), then the march (after the terrain, whose depth
// ends its rays).
void planCloudVolumes(const Scene& scene, FramePlan& plan) {
  const CloudsDesc& c = scene.clouds;
  if (!c.enabled) return;
  const std::string seed = std::to_string(c.seed);
  // Per base texel: 5 Perlin octaves x 8 corners and 5 distinct Worley frequencies x 27 cells.
  plan.passes.push_back(makePlannedPass(PassId::CloudNoise, "", {}, PassSchedule::CloudSeedChange,
                                        "clouds.seed " + seed + ": base 128^3, detail 32^3 and curl 128^2 noise",
                                        0, 5 * 8 + 5 * 27));
  plan.passes.push_back(makePlannedPass(PassId::CloudWeather, "", {}, PassSchedule::CloudSeedChange,
                                        "clouds.seed " + seed + ": 512^2 weather map", 0, (4 + 2 + 3) * 8));
  if (c.quality.shadow_map || c.quality.shadow_atmosphere) {
    // (K - 1) slice intervals x 2 midpoint samples per texel.
    const long long n = c.quality.shadow_map_size, per_texel = 2LL * (kCloudShadowSlices - 1);
    const std::string why = c.quality.shadow_map ? "clouds.quality.shadow_map" : "clouds.quality.shadow_atmosphere";
    plan.passes.push_back(makePlannedPass(PassId::CloudShadowMap, "", {}, PassSchedule::EveryFrame,
                                          why + ": " + str(n) + "^2 x " + str(kCloudShadowSlices) +
                                              " optical-depth slices from the sun, " + str(per_texel) +
                                              " density samples per texel",
                                          0, per_texel));
  }
}

void planClouds(const Scene& scene, const PlanContext& ctx, bool opaque, FramePlan& plan) {
  const CloudsDesc& c = scene.clouds;
  if (!c.enabled) return;
  // View samples (fine steps and coarse probes, plus the step-backs); each fine step in cloud
  // marches light_steps more samples towards the sun. Loop iterations per invocation: the view
  // loop, and in each of its iterations the light loop (light_steps + 1 with its exit) and the
  // octave loop (ms_octaves + 1), counted as if none were unrolled.
  const long long view = c.quality.steps + kCloudMarchStepBacks;
  const long long light = c.quality.light_steps;
  const bool compute = c.quality.pass == CloudPass::Compute;
  const int block = cloudReprojectionBlock(c.quality);
  plan.passes.push_back(makePlannedPass(
      PassId::CloudMarch, compute ? "compute" : "fragment",
      {{"SKY_EQUIRECT", flag(ctx.equirect)}, {"CLOUD_OPAQUE", flag(opaque)},
       {"CLOUD_SHADOW_MAP", flag(c.quality.shadow_map)}, {"CLOUD_REPROJECTION_BLOCK", str(block)}},
      PassSchedule::EveryFrame,
      "clouds.enabled: " + str(c.quality.steps) + " view steps x " + str(light) + " light steps" +
          (c.quality.shadow_map ? " outside the shadow map" : "") + ", " + str(c.ms_octaves) + " octave(s), " +
          cloudPassName(c.quality.pass) + " pass at resolution scale " + std::to_string(c.quality.resolution_scale),
      view * (1 + light), view * (1 + (light + 1) + std::min(c.ms_octaves + 1, 8))));
  planCloudReprojection(scene, ctx.equirect, plan);  // reprojection: 1 of N pixels, then the resolve pass
}

void planLutSky(const Scene& scene, const PlanContext& ctx, FramePlan& plan) {
  const AtmosphereQuality& q = scene.sky.quality;
  const bool directional = scene.sky.multiple_scattering == MultipleScatteringModel::Directional;
  const std::pair<std::string, std::string> ms_define{"SKY_MS_DIRECTIONAL", flag(directional)};
  const std::string ms_name = multipleScatteringName(scene.sky.multiple_scattering);
  const std::string why = "the atmosphere or its LUT quality (built when they change)";
  // Each smooth piece of a ray (<= 2 halves x (8 kinks + 1)) takes segments x 8 nodes.
  plan.passes.push_back(makePlannedPass(PassId::TransmittanceLut, "", {}, PassSchedule::AtmosphereChange, why,
                                        18LL * q.transmittance_segments * 8, 18LL * q.transmittance_segments));
  const long long ms_dirs = 1LL * q.multiple_scattering_sqrt_directions * q.multiple_scattering_sqrt_directions;
  const long long ms_higher = 1LL * q.multiple_scattering_higher_sqrt_directions *
                              q.multiple_scattering_higher_sqrt_directions * q.multiple_scattering_higher_steps;
  plan.passes.push_back(makePlannedPass(
      PassId::MultipleScatteringLut, ms_name, {ms_define}, PassSchedule::AtmosphereChange,
      why + " (" + ms_name + " model" + (directional ? ", " + str(q.multiple_scattering_orders) + " orders)" : ")"),
      ms_dirs * q.multiple_scattering_steps + (directional ? (q.multiple_scattering_orders - 1) * ms_higher : 0),
      ms_dirs * (q.multiple_scattering_steps + 1)));
  // Marched for both models: the directional field's clamped-cosine convolution was measured
  // 33-136% too high at 20-40 km (light from below dominates there; 10 SH cannot separate it).
  const long long irr_dirs = 1LL * q.irradiance_sqrt_directions * q.irradiance_sqrt_directions;
  plan.passes.push_back(makePlannedPass(PassId::IrradianceLut, "", {ms_define}, PassSchedule::AtmosphereChange, why,
                                        irr_dirs * q.irradiance_steps, irr_dirs * (q.irradiance_steps + 1)));

  const bool camera_inside = ctx.camera_altitude_m < ctx.atmosphere_top_altitude_m;
  if (ctx.host_geometry && ctx.equirect) {
    throw std::invalid_argument("host opaque geometry needs a perspective view (View.kind Perspective)");
  }
  const bool use_sky_view = scene.sky.method == SkyMethod::Lut && camera_inside;
  if (scene.terrain.enabled && ctx.host_geometry) {
    throw std::invalid_argument("terrain.enabled and host opaque geometry exclude each other: clear one");
  }
  if (scene.terrain.enabled && ctx.equirect) throw std::invalid_argument("terrain.enabled needs a perspective view");
  const bool opaque = scene.terrain.enabled || ctx.host_geometry;
  const bool clouds = scene.clouds.enabled;
  const char* shadow_map = flag(clouds && scene.clouds.quality.shadow_map);
  // The clouds shadow the ground (sky pass) and the terrain: their sun term times the clouds'
  // transmittance towards the sun, by a light march of clouds.quality.light_steps (+1 for its
  // exit) or the shadow map, per ground or terrain pixel.
  const long long shadow_samples = clouds ? scene.clouds.quality.light_steps : 0;
  planCloudVolumes(scene, plan);
  if (scene.terrain.enabled) {
    plan.passes.push_back(makePlannedPass(
        PassId::Terrain, "", {{"TERRAIN_CLOUDS", flag(clouds)}, {"CLOUD_SHADOW_MAP", shadow_map}},
        PassSchedule::EveryFrame,
        "terrain.enabled: " + str(scene.terrain.cells) + "^2 quads into radiance + scene_depth" +
            (clouds ? "; sun term shadowed by the clouds" : ""),
        shadow_samples, clouds ? shadow_samples + 1 : 0));
  }
  // The froxels serve opaque geometry and the clouds (aerial perspective at the cloud distance).
  if (use_sky_view && (opaque || clouds)) {
    const long long n = q.aerial_perspective_size;
    // clouds.quality.shadow_atmosphere: the clouds shadow the froxels' single scattering.
    const bool crepuscular = clouds && scene.clouds.quality.shadow_atmosphere;
    plan.passes.push_back(makePlannedPass(
        PassId::AerialPerspectiveLut, "",
        // The froxel columns follow the view's pixel rays, equirect ones included.
        {{"SKY_EQUIRECT", flag(ctx.equirect)}, ms_define, {"AP_CLOUD_SHADOWS", flag(crepuscular)}},
        PassSchedule::EveryFrame,
        std::string(opaque ? "opaque geometry" : "clouds") + " in view: froxel in-scattering and transmittance" +
            (crepuscular ? "; sun term shadowed by the cloud shadow map (crepuscular rays)" : ""),
        n * q.aerial_perspective_steps, n * q.aerial_perspective_steps));
  }
  if (use_sky_view) {
    plan.passes.push_back(makePlannedPass(PassId::SkyViewLut, "", {ms_define}, PassSchedule::SkyViewChange,
                                          "the camera altitude, the sun's zenith at the camera or the atmosphere",
                                          q.sky_view_steps, q.sky_view_steps));
  }
  std::string reason;
  if (use_sky_view) reason = "sky from the sky-view LUT, ground and sun disc per pixel";
  if (opaque) {
    reason += use_sky_view ? "; aerial perspective over opaque geometry from the froxels"
                           : "; the march ends on opaque geometry";
    reason += ", composited in place (dual-source blending)";
  } else if (!camera_inside) {
    reason = "camera above the atmosphere: per-pixel march (a sky-view LUT cannot serve it)";
  } else if (!use_sky_view) {
    reason = "sky.method per_pixel: per-pixel march fed by the transmittance and multiple-scattering LUTs";
  }
  long long per_pixel = use_sky_view ? 0 : q.per_pixel_steps;
  long long per_pixel_loops = per_pixel;
  planClouds(scene, ctx, opaque, plan);
  if (clouds) {
    reason += use_sky_view ? "; clouds composited with froxel aerial perspective at their distance"
                           : "; clouds composited with transmittance-LUT aerial perspective at their distance";
    reason += "; ground pixels: cloud shadow on the sun term (" +
              (std::string(shadow_map) == "1" ? std::string("shadow map, light march outside it")
                                              : str(scene.clouds.quality.light_steps) + "-step light march") +
              ")";
    per_pixel += shadow_samples;
    per_pixel_loops += shadow_samples + 1;
  }
  plan.passes.push_back(makePlannedPass(
      PassId::Sky, "",
      {{"SKY_EQUIRECT", flag(ctx.equirect)}, {"SKY_PER_PIXEL_MARCH", flag(!use_sky_view)}, ms_define,
       {"SKY_OPAQUE", flag(opaque)}, {"SKY_CLOUDS", flag(clouds)}, {"CLOUD_SHADOW_MAP", shadow_map}},
      PassSchedule::EveryFrame, reason, per_pixel, per_pixel_loops));
}

}  // namespace

FramePlan planFrame(const Scene& scene, const OutputRequest& output, const PlanContext& ctx) {
  FramePlan plan;
  if (scene.sky.method == SkyMethod::BruteForce) {
    if (scene.clouds.enabled) {
      throw std::invalid_argument("clouds.enabled needs sky.method lut or per_pixel (brute_force has no cloud composite)");
    }
    if (scene.terrain.enabled || ctx.host_geometry) {
      throw std::invalid_argument("sky.method brute_force has no opaque-geometry composite: use lut or per_pixel");
    }
    planBruteForce(scene, ctx, plan);
  } else {
    planLutSky(scene, ctx, plan);
  }
  if (output.tonemapped) {
    plan.passes.push_back(makePlannedPass(PassId::Tonemap, "", {}, PassSchedule::EveryFrame,
                                          "8-bit sRGB output requested: exposure EV100 " +
                                              std::to_string(scene.exposure.ev100) + ", ACES fit",
                                          0, 0));
  }
  return plan;
}

FramePlan planFrame(const Scene& scene, const OutputRequest& output) {
  validateScene(scene);
  const model::Atmosphere atm = loadChannelAtmosphere(scene.atmosphere.preset, scene.atmosphere.file);
  PlanContext ctx;
  ctx.atmosphere_top_altitude_m = atm.top_radius_m - atm.bottom_radius_m;
  ctx.camera_altitude_m = scene.camera.altitude_m;
  ctx.equirect = scene.camera.projection == Projection::Equirect;
  return planFrame(scene, output, ctx);
}

}  // namespace sky
