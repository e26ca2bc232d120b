#include "lighting/lighting_query.h"


#include "frame/readback.h"

namespace sky {
namespace {

constexpr int kResultWidth = 16;

// The point in the view's local frame, its altitude, and the world axes there.
contract::LightingParams pointParams(const glm::dvec3& world, const FrameView& view, double Rg) {
  contract::LightingParams p{};
  const glm::dvec3 local = view.local_from_world * (world - view.ground_world);
  const double alt = worldAltitude(local, Rg);  // the local frame's centre is (0, 0, -R_g) too
  p.position = {{static_cast<float>(local.x), static_cast<float>(local.y), static_cast<float>(local.z),
                 static_cast<float>(alt)}};
  for (int k = 0; k < 3; ++k) {
    p.world_x[static_cast<size_t>(k)] = static_cast<float>(view.local_from_world[0][k]);
    p.world_y[static_cast<size_t>(k)] = static_cast<float>(view.local_from_world[1][k]);
    p.world_z[static_cast<size_t>(k)] = static_cast<float>(view.local_from_world[2][k]);
  }
  return p;
}

}  // namespace

void LightingQuery::ensureResult() {
  if (result_) return;
  result_ = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(result_.id(), 1, GL_RGBA32F, kResultWidth, 1);
}

SunLight LightingQuery::sun(const glm::dvec3& world, const Scene& content, const model::Atmosphere& atmosphere,
                            const FrameView& view, const AtmosphereLuts& luts, const CloudResources& clouds,
                            UniformBlocks& blocks, gl::ShaderCache& shaders) {
  ensureResult();
  contract::LightingParams p = pointParams(world, view, atmosphere.bottom_radius_m);
  p.clouds = content.clouds.enabled && clouds.volumes.weather ? 1 : 0;
  blocks.set(p);
  blocks.bindAll();
  const bool shadow_map = content.clouds.enabled && content.clouds.quality.shadow_map && clouds.shadow_map;
  const GLuint program =
      shaders.program({"", "", kLightingSunShader, {{"CLOUD_SHADOW_MAP", shadow_map ? "1" : "0"}}});
  glBindTextureUnit(contract::UNIT_TRANSMITTANCE, luts.transmittance.id());
  glBindTextureUnit(contract::UNIT_SUN_TRANSMITTANCE, luts.sun_transmittance.id());
  glBindTextureUnit(contract::UNIT_IRRADIANCE, luts.irradiance.id());
  glBindTextureUnit(contract::UNIT_CLOUD_BASE, clouds.volumes.base.id());
  glBindTextureUnit(contract::UNIT_CLOUD_DETAIL, clouds.volumes.detail.id());
  glBindTextureUnit(contract::UNIT_CLOUD_CURL, clouds.volumes.curl.id());
  glBindTextureUnit(contract::UNIT_CLOUD_WEATHER, clouds.volumes.weather.id());
  glBindTextureUnit(contract::UNIT_CLOUD_SHADOW_DEPTH, clouds.shadow_map.depth.id());
  glBindTextureUnit(contract::UNIT_CLOUD_SHADOW_RANGE, clouds.shadow_map.range.id());
  glBindImageTexture(contract::IMAGE_OUT_0, result_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glUseProgram(program);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  const Image r = readTextureRegion(result_.id(), 0, 0, 1, 1, 4);
  SunLight out;
  out.direction = sunDirectionWorld(content.sun);
  out.atmosphere_transmittance = {r.pixels[0], r.pixels[1], r.pixels[2]};
  out.cloud_transmittance = r.pixels[3];
  const glm::dvec3 E(atmosphere.solar_irradiance[0], atmosphere.solar_irradiance[1], atmosphere.solar_irradiance[2]);  // double: the model's
  out.irradiance = E * out.atmosphere_transmittance * out.cloud_transmittance;
  return out;
}

SkyAmbient LightingQuery::ambient(const glm::dvec3& world, const Scene& content,
                                  const model::Atmosphere& atmosphere, const FrameView& view,
                                  const AtmosphereLuts& luts, UniformBlocks& blocks, gl::ShaderCache& shaders) {
  ensureResult();
  contract::LightingParams p = pointParams(world, view, atmosphere.bottom_radius_m);
  p.march_steps = content.sky.quality.per_pixel_steps;
  blocks.set(p);
  blocks.bindAll();
  const bool directional = content.sky.multiple_scattering == MultipleScatteringModel::Directional;
  const GLuint program =
      shaders.program({"", "", kLightingAmbientShader, {{"SKY_MS_DIRECTIONAL", directional ? "1" : "0"}}});
  glBindTextureUnit(contract::UNIT_TRANSMITTANCE, luts.transmittance.id());
  glBindTextureUnit(contract::UNIT_SUN_TRANSMITTANCE, luts.sun_transmittance.id());
  glBindTextureUnit(contract::UNIT_MULTIPLE_SCATTERING, luts.multiple_scattering.total.id());
  glBindTextureUnit(contract::UNIT_MULTIPLE_SCATTERING_MIE, luts.multiple_scattering.mie_total.id());
  glBindTextureUnit(contract::UNIT_IRRADIANCE, luts.irradiance.id());
  glBindImageTexture(contract::IMAGE_OUT_0, result_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glUseProgram(program);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  const Image r = readTextureRegion(result_.id(), 0, 0, 11, 1, 3);
  const auto at = [&](size_t k) { return glm::dvec3(r.pixels[3 * k], r.pixels[3 * k + 1], r.pixels[3 * k + 2]); };
  SkyAmbient out;
  for (size_t k = 0; k < 9; ++k) out.sh[k] = at(k);
  out.irradiance_up = at(9);
  out.irradiance_down = at(10);
  return out;
}

}  // namespace sky
