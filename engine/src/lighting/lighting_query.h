#pragma once
// The host's lighting queries (sky/lighting.h): small compute dispatches over the last frame's
// LUTs, view and cloud blocks (shaders/lighting/lighting_sun.comp, lighting_ambient.comp), read
// back at once (a sync point: a few per frame at most).
#include <glm/glm.hpp>

#include "contract/contract.h"
#include "frame/pass_context.h"
#include "gl/handles.h"
#include "gl/shader_cache.h"
#include "sky/lighting.h"
#include "sky/model/atmosphere.h"
#include "sky/scene.h"

namespace sky {

// The programs of the queries (also compiled by the contract test).
inline constexpr const char* kLightingSunShader = "lighting/lighting_sun.comp";
inline constexpr const char* kLightingAmbientShader = "lighting/lighting_ambient.comp";

class LightingQuery {
 public:
  // `view` is the last frame's: the point goes into its local frame.
  SunLight sun(const glm::dvec3& world_position_m, const Scene& content, const model::Atmosphere& atmosphere,
               const FrameView& view, const AtmosphereLuts& luts, const CloudResources& clouds, UniformBlocks& blocks,
               gl::ShaderCache& shaders);
  SkyAmbient ambient(const glm::dvec3& world_position_m, const Scene& content,
                     const model::Atmosphere& atmosphere, const FrameView& view, const AtmosphereLuts& luts,
                     UniformBlocks& blocks, gl::ShaderCache& shaders);

 private:
  void ensureResult();
  gl::Texture result_;  // 16 x 1 RGBA32F
};

}  // namespace sky
