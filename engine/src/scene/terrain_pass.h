#pragma once
// terrain: the demo's procedural height field (shaders/scene/terrain.vert, terrain.frag) into the
// frame's colour (radiance) and scene_depth, lit by the sun (shadowed by the clouds) and the
// irradiance LUT; the sky pass composites aerial perspective over it.
namespace sky {
struct PassContext;
void runTerrainPass(PassContext& ctx);
}  // namespace sky
