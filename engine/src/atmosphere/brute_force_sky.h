#pragma once
#include "frame/pass_context.h"

namespace sky {

// brute_force_sky: the per-pixel single-scattering march (shaders/atmosphere/brute_force_sky.frag)
// into the "radiance" target (RGBA32F). The baseline the LUT pipeline is measured against.
void runBruteForceSky(PassContext& ctx, const PlannedPass& pass);

}  // namespace sky
