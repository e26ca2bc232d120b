#include "clouds/cloud_reprojection_plan.h"

#include <stdexcept>
#include <string>

#include "frame/pass_table.h"

namespace sky {

int cloudReprojectionBlock(const CloudQuality& q) {
  if (!q.reprojection) return 1;
  switch (q.reprojection_pixels) {
    case 1: return 1;
    case 4: return 2;
    case 16: return 4;
    default:
      throw std::invalid_argument("clouds.quality.reprojection_pixels must be 1, 4 or 16 (got " +
                                  std::to_string(q.reprojection_pixels) + ")");
  }
}

void planCloudReprojection(const Scene& scene, bool equirect, FramePlan& plan) {
  const CloudQuality& q = scene.clouds.quality;
  if (!q.reprojection) return;
  if (plan.passes.empty() || plan.passes.back().id != PassId::CloudMarch) {
    throw std::logic_error("planCloudReprojection: cloud_march must be the last planned pass");
  }
  const int b = cloudReprojectionBlock(q);
  const long long n = q.reprojection_pixels;
  PlannedPass& march = plan.passes.back();
  // Density samples per full-resolution pixel: one pixel in N marches, rounded up.
  march.samples_per_pixel = (march.samples_per_pixel + n - 1) / n;
  march.reason += "; reprojection: 1 of " + std::to_string(n) + " pixels (" + std::to_string(b) + "x" +
                  std::to_string(b) + " blocks, Bayer order) per frame, blue-noise jitter";
  plan.passes.push_back(makePlannedPass(
      PassId::CloudReprojection, "", {{"SKY_EQUIRECT", equirect ? "1" : "0"}}, PassSchedule::EveryFrame,
      "clouds.quality.reprojection: full-resolution history reprojected through the last camera and the "
      "field's motion, clamped to the 3x3 fresh samples, running mean of each pixel's samples (at most " +
          std::to_string(kCloudHistoryMaxSamples) + ")",
      // No density samples; the 3x3 loops over the fresh samples and over the history.
      0, 18));
}

}  // namespace sky
