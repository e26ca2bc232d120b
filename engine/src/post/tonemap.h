#pragma once
#include "frame/pass_context.h"

namespace sky {

// tonemap: "radiance" (physical) -> "tonemapped" (RGBA8, sRGB-encoded): spectral samples to
// linear sRGB scaled to luminance (cd m^-2), exposure 1/(1.2 * 2^EV100), ACES fit, sRGB OETF.
void runTonemap(PassContext& ctx, const PlannedPass& pass);

}  // namespace sky
