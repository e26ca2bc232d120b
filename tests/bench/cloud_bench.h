#pragma once
// sky-bench --clouds: error against run time for the cloud knobs (view steps, light steps,
// shadow map vs light march, resolution scale, reprojection, fragment vs compute pass).
//
// Error of a row: the single-scattering cloud layer of the gated scene
// (tests/support/cloud_reference_scenes.h, "clouds-single-160x90") at 160x90 against the CPU
// reference image (exact transmittances), relative RMSE over the pixels where the cloud is
// visible; reprojection rows after `accumulate` static frames.
// Cost of a row: the same scene at 320x180, the median over N frames of the per-frame cloud
// passes' wall time after glFinish (cloud_march, cloud_shadow_map, cloud_reprojection; the noise
// and weather volumes are built once and left out), plus the plan's density samples per pixel.
#include <string>

#include "sky/context.h"

namespace sky::bench {

struct CloudBenchOptions {
  bool quick = false;   // 3 rows
  int frames = 5;       // timed frames per row
  std::string csv, png;
};

// Returns the number of failed rows plus GL errors (0: all well).
int runCloudBench(Context& context, const CloudBenchOptions& options);

}  // namespace sky::bench
