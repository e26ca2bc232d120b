#pragma once
// terrain: the demo's opaque geometry (shaders/scene/terrain.{vert,frag}) into "scene_color"
// (RGBA32F physical radiance) with its depth in "scene_depth" (DEPTH_COMPONENT32F), which the
// sky pass composites with aerial perspective.
#include "frame/pass_context.h"

namespace sky {
void runTerrainPass(PassContext& ctx, const PlannedPass& pass);
}  // namespace sky
