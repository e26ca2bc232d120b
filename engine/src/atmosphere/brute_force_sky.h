#pragma once
// brute_force_sky: the per-pixel single-scattering march (shaders/atmosphere/brute_force_sky.frag)
// into the frame's colour. The baseline the LUT pipeline is measured against.
namespace sky {
struct PassContext;
void runBruteForceSky(PassContext& ctx);
}  // namespace sky
