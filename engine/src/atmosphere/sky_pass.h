#pragma once
// sky: the camera's view of the atmosphere (shaders/atmosphere/sky.frag) into the frame's
// colour: sky-view LUT lookup or per-pixel march, ground, sun disc, clouds; over opaque geometry
// (the terrain's or the host's) composited in place by dual-source blending. Reads the view
// block and the LUTs.
namespace sky {
struct PassContext;
void runSkyPass(PassContext& ctx);
}  // namespace sky
