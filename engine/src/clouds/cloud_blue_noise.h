#pragma once
// A tileable blue-noise threshold map (Ulichney 1993, "The void-and-cluster method for dither
// array generation"), made once on the CPU: the per-pixel offset of the cloud march's samples
// within their steps (shaders/clouds/cloud_jitter.glsl). Blue noise, not white: neighbouring
// pixels get well-separated offsets, so the error one frame leaves is high-frequency (a 3x3
// neighbourhood clamp and the eye both average it away) instead of clumps; and unlike an
// interleaved-gradient or R2 pattern it has no visible lattice direction.
#include <vector>

#include "gl/handles.h"

namespace sky {

inline constexpr int kCloudBlueNoiseSize = 64;  // texels per side; 4096 distinct ranks

// Ranks 0..n^2-1 of an n x n toroidal void-and-cluster array (row-major), Gaussian energy
// filter sigma = 1.5 texels. Deterministic (a fixed LCG seeds the initial pattern).
std::vector<int> voidAndClusterRanks(int n);

// The kCloudBlueNoiseSize^2 R32F texture of (rank + 0.5) / n^2, in (0, 1), nearest, repeat
// (the ranks are made on the first call and kept for the process).
gl::Texture makeCloudBlueNoise();

}  // namespace sky
