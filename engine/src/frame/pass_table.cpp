#include "frame/pass_table.h"

#include <algorithm>
#include <stdexcept>

#include "atmosphere/aerial_perspective_lut.h"
#include "atmosphere/brute_force_sky.h"
#include "atmosphere/irradiance_lut.h"
#include "atmosphere/multiple_scattering_lut.h"
#include "atmosphere/sky_pass.h"
#include "atmosphere/sky_view_lut.h"
#include "atmosphere/transmittance_lut.h"
#include "clouds/cloud_march.h"
#include "clouds/cloud_noise.h"
#include "clouds/cloud_reprojection.h"
#include "clouds/cloud_shadow_map.h"
#include "post/tonemap.h"
#include "scene/terrain_pass.h"

namespace sky {
namespace {

ShaderProgram compute(const char* file, std::vector<std::pair<std::string, std::string>> defines = {}) {
  return {"", "", file, std::move(defines)};
}
ShaderProgram graphics(const char* vertex, const char* fragment) { return {vertex, fragment, "", {}}; }

const PassDefine kEquirect{"SKY_EQUIRECT", {"0", "1"}};
const PassDefine kDirectional{"SKY_MS_DIRECTIONAL", {"1", "0"}};
const PassDefine kShadowMap{"CLOUD_SHADOW_MAP", {"0", "1"}};

std::vector<PassDesc> makeTable() {
  std::vector<PassDesc> t{
      {PassId::TransmittanceLut, "transmittance_lut", runTransmittanceLut,
       {{"", "compute", {compute("atmosphere/transmittance_lut.comp"), compute("atmosphere/sun_transmittance_lut.comp")}}},
       {},
       {"atmosphere block"},
       {"transmittance_lut", "sun_transmittance_lut"}},
      {PassId::MultipleScatteringLut, "multiple_scattering_lut", runMultipleScatteringLut,
       {{"directional", "compute",
         {compute("atmosphere/directional_ms_lut.comp"), compute("atmosphere/directional_ms_tail.comp"),
          compute("atmosphere/directional_ms_mie_kernel.comp")}},
        {"hillaire", "compute", {compute("atmosphere/multiple_scattering_lut.comp")}}},
       {kDirectional},
       {"atmosphere block", "transmittance_lut", "sun_transmittance_lut"},
       {"multiple_scattering_lut", "multiple_scattering_mie_lut"}},
      {PassId::IrradianceLut, "irradiance_lut", runIrradianceLut,
       {{"", "compute", {compute("atmosphere/irradiance_lut.comp")}}},
       {kDirectional},
       {"atmosphere block", "transmittance_lut", "sun_transmittance_lut", "multiple_scattering_lut"},
       {"irradiance_lut"}},
      {PassId::CloudNoise, "cloud_noise", runCloudNoise,
       {{"", "compute",
         {compute("clouds/cloud_noise.comp", {{"CLOUD_NOISE_VOLUME", "0"}}),
          compute("clouds/cloud_noise.comp", {{"CLOUD_NOISE_VOLUME", "1"}}),
          compute("clouds/cloud_noise.comp", {{"CLOUD_NOISE_VOLUME", "2"}})}}},
       {},
       {},
       {"cloud_base_noise", "cloud_detail_noise", "cloud_curl_noise"}},
      {PassId::CloudWeather, "cloud_weather", runCloudWeather,
       {{"", "compute", {compute("clouds/cloud_weather.comp")}}},
       {},
       {},
       {"cloud_weather"}},
      {PassId::CloudShadowMap, "cloud_shadow_map", runCloudShadowMap,
       {{"", "compute", {compute("clouds/cloud_shadow_map.comp")}}},
       {},
       {"atmosphere block", "view block", "cloud block", "cloud noise volumes", "cloud_weather"},
       {"cloud_shadow_map"}},
      {PassId::Terrain, "terrain", runTerrainPass,
       {{"", "fragment", {graphics("scene/terrain.vert", "scene/terrain.frag")}}},
       {{"TERRAIN_CLOUDS", {"0", "1"}}, kShadowMap},
       {"view block", "transmittance_lut", "sun_transmittance_lut", "irradiance_lut", "cloud volumes (TERRAIN_CLOUDS)",
        "cloud_shadow_map (CLOUD_SHADOW_MAP)"},
       {"radiance", "scene_depth"}},
      {PassId::AerialPerspectiveLut, "aerial_perspective_lut", runAerialPerspectiveLut,
       {{"", "compute", {compute("atmosphere/aerial_perspective_lut.comp")}}},
       {kEquirect, kDirectional, {"AP_CLOUD_SHADOWS", {"0", "1"}}},
       {"view block", "transmittance_lut", "sun_transmittance_lut", "multiple_scattering_lut", "cloud_shadow_map (AP_CLOUD_SHADOWS)"},
       {"aerial_perspective_lut"}},
      {PassId::SkyViewLut, "sky_view_lut", runSkyViewLut,
       {{"", "compute", {compute("atmosphere/sky_view_lut.comp")}}},
       {kDirectional},
       {"view block", "transmittance_lut", "sun_transmittance_lut", "multiple_scattering_lut", "irradiance_lut"},
       {"sky_view_lut"}},
      {PassId::BruteForceSky, "brute_force_sky", runBruteForceSky,
       {{"", "fragment", {graphics("common/fullscreen.vert", "atmosphere/brute_force_sky.frag")}}},
       {kEquirect},
       {"atmosphere block", "view block"},
       {"radiance"}},
      {PassId::CloudMarch, "cloud_march", runCloudMarch,
       {{"fragment", "fragment", {graphics("common/fullscreen.vert", "clouds/cloud_march.frag")}},
        {"compute", "compute", {compute("clouds/cloud_march.comp")}}},
       {kEquirect, {"CLOUD_OPAQUE", {"0", "1"}}, kShadowMap, {"CLOUD_REPROJECTION_BLOCK", {"1", "2", "4"}}},
       {"view block", "cloud block", "cloud volumes", "transmittance_lut", "sun_transmittance_lut", "irradiance_lut", "scene depth (CLOUD_OPAQUE)",
        "cloud_shadow_map (CLOUD_SHADOW_MAP)"},
       {"cloud_layer", "cloud_distance"}},
      {PassId::CloudReprojection, "cloud_reprojection", runCloudReprojection,
       {{"", "fragment", {graphics("common/fullscreen.vert", "clouds/cloud_reprojection.frag")}}},
       {kEquirect},
       {"cloud_layer", "cloud_distance", "cloud history"},
       {"cloud_history_layer", "cloud_history_aux"}},
      {PassId::Sky, "sky", runSkyPass,
       {{"", "fragment", {graphics("atmosphere/sky.vert", "atmosphere/sky.frag")}}},
       {kEquirect,
        {"SKY_PER_PIXEL_MARCH", {"0", "1"}},
        kDirectional,
        {"SKY_OPAQUE", {"0", "1"}},
        {"SKY_CLOUDS", {"0", "1"}},
        kShadowMap},
       {"view block", "transmittance_lut", "sun_transmittance_lut", "multiple_scattering_lut", "irradiance_lut", "sky_view_lut",
        "aerial_perspective_lut (SKY_OPAQUE or SKY_CLOUDS)", "scene depth (SKY_OPAQUE)", "cloud layer (SKY_CLOUDS)"},
       {"the frame's colour (radiance, or the host's)"}},
      {PassId::Tonemap, "tonemap", runTonemap,
       {{"", "fragment", {graphics("common/fullscreen.vert", "post/tonemap.frag")}}},
       {},
       {"the frame's colour", "post block"},
       {"tonemapped"}},
  };
  std::sort(t.begin(), t.end(), [](const PassDesc& a, const PassDesc& b) { return a.id < b.id; });
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i].id != static_cast<PassId>(i)) throw std::logic_error("pass table: one entry per PassId");
  }
  if (t.size() != static_cast<size_t>(PassId::Count)) throw std::logic_error("pass table: a PassId has no entry");
  return t;
}

}  // namespace

const PassVariant& PassDesc::variant(const std::string& variant_name) const {
  for (const PassVariant& v : variants) {
    if (variant_name == v.name) return v;
  }
  throw std::logic_error(std::string("pass ") + name + " has no variant '" + variant_name + "'");
}

const std::vector<PassDesc>& passTable() {
  static const std::vector<PassDesc> table = makeTable();
  return table;
}

const PassDesc& passDesc(PassId id) { return passTable().at(static_cast<size_t>(id)); }

PlannedPass makePlannedPass(PassId id, const std::string& variant_name,
                            std::vector<std::pair<std::string, std::string>> defines, PassSchedule schedule,
                            std::string reason, long long samples_per_pixel, long long loop_iterations) {
  const PassDesc& d = passDesc(id);
  // Every define of the pass, in its table order, with a value the table allows.
  if (defines.size() != d.defines.size()) {
    throw std::logic_error(std::string("pass ") + d.name + ": planned with " + std::to_string(defines.size()) +
                           " defines, its table has " + std::to_string(d.defines.size()));
  }
  for (size_t i = 0; i < defines.size(); ++i) {
    const PassDefine& allowed = d.defines[i];
    const bool known = defines[i].first == allowed.name &&
                       std::any_of(allowed.values.begin(), allowed.values.end(),
                                   [&](const char* v) { return defines[i].second == v; });
    if (!known) throw std::logic_error(std::string("pass ") + d.name + ": define " + defines[i].first + "=" + defines[i].second);
  }
  const PassVariant& v = d.variant(variant_name);
  PlannedPass p;
  p.id = id;
  p.name = d.name;
  p.stage = v.stage;
  p.programs = v.programs;
  for (ShaderProgram& prog : p.programs) prog.defines.insert(prog.defines.begin(), defines.begin(), defines.end());
  p.defines = std::move(defines);
  p.schedule = schedule;
  p.reason = std::move(reason);
  p.samples_per_pixel = samples_per_pixel;
  p.loop_iterations = loop_iterations;
  return p;
}

}  // namespace sky
