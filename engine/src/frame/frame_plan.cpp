#include "sky/frame_plan.h"

#include <algorithm>

#include <nlohmann/json.hpp>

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

FramePlan planFrame(const Scene& scene, const OutputRequest& output) {
  validateScene(scene);
  FramePlan plan;
  const bool equirect = scene.camera.projection == Projection::Equirect;
  const long long n = scene.sky_march.primary_steps, m = scene.sky_march.light_steps;
  plan.passes.push_back(
      {"brute_force_sky", "fragment",
       {"common/fullscreen.vert", "atmosphere/brute_force_sky.frag"},
       {{"SKY_EQUIRECT", equirect ? "1" : "0"}},
       "per-pixel single-scattering march of the atmosphere (" + projectionName(scene.camera.projection) +
           " projection, " + std::to_string(scene.sky_march.primary_steps) + " primary x " +
           std::to_string(scene.sky_march.light_steps) + " light steps)",
       // N primary samples, each with M light samples; M more for the ground's sun ray.
       n * (m + 1) + m, n * (m + 1) + m});
  if (output.tonemapped) {
    plan.passes.push_back({"tonemap", "fragment", {"common/fullscreen.vert", "post/tonemap.frag"}, {},
                           "8-bit sRGB output requested: exposure EV100 " +
                               std::to_string(scene.exposure.ev100) + ", ACES fit",
                           0, 0});
  }
  return plan;
}

}  // namespace sky
