#pragma once
// What one frame's cloud march samples (shaders/contract/passes/cloud_sampling.glsl): the pixel
// of every reprojection block it marches, the target size that follows, and the blue-noise
// jitter of its samples within their steps. Made per frame by CloudReprojection::beginFrame.
#include "gl/gl.h"

namespace sky {

struct CloudMarchSampling {
  int block = 1;                        // b = sqrt(reprojection_pixels); 1: every pixel
  int pixel_x = 0, pixel_y = 0;         // o: the pixel of each b x b block marched this frame
  int full_width = 0, full_height = 0;  // full-resolution cloud target (resolution_scale applied)
  int width = 0, height = 0;            // march target: ceil(full / b)
  bool jitter = false;                  // false: samples at step midpoints (sample 0, or jitter off)
  float jitter_shift = 0;               // fract(1/2 + k phi), k = the pixels' sample index this frame
  GLuint blue_noise = 0;                // kCloudBlueNoiseSize^2 R32F
};

}  // namespace sky
