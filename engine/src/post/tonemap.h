#pragma once
// tonemap: the frame's colour (physical) -> "tonemapped" (RGBA8, sRGB-encoded): spectral samples
// to linear sRGB scaled to luminance (cd m^-2), exposure 1/(1.2 * 2^EV100), ACES fit, sRGB OETF.
namespace sky {
struct PassContext;
void runTonemap(PassContext& ctx);
}  // namespace sky
