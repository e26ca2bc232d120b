#pragma once
// sky: the camera's view of the atmosphere (shaders/atmosphere/sky.frag) into the "radiance"
// target: sky-view LUT lookup or per-pixel march, ground, sun disc. Needs the atmosphere and view
// blocks and the LUTs bound.
#include "frame/pass_context.h"

namespace sky {
void runSkyPass(PassContext& ctx, const PlannedPass& pass);
}  // namespace sky
