#pragma once
// The frame plan's side of the clouds' temporal reprojection (clouds.quality.reprojection):
// the cloud_march pass marches one pixel of every sqrt(N) x sqrt(N) block per frame and a
// cloud_reprojection pass resolves the full-resolution layer (engine/src/clouds/cloud_reprojection.h).
#include "sky/frame_plan.h"

namespace sky {

// Samples per pixel a history holds at most: its running mean becomes an exponential average
// of weight 1 / (kCloudHistoryMaxSamples + 1) from there, so a cloud that changes (wind,
// evolving shapes) is followed within about that many of the pixel's own samples.
inline constexpr int kCloudHistoryMaxSamples = 8;

// b = sqrt(clouds.quality.reprojection_pixels) with reprojection on, else 1.
int cloudReprojectionBlock(const CloudQuality& quality);

// With reprojection on: counts the planned cloud_march (the last pass of `plan`, planned with
// CLOUD_REPROJECTION_BLOCK b) as the reduced march (samples per full-resolution pixel / N) and
// plans cloud_reprojection after it. With it off the plan is left as it is.
void planCloudReprojection(const Scene& scene, bool equirect, FramePlan& plan);

}  // namespace sky
