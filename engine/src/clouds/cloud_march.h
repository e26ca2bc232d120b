#pragma once
// cloud_march: the clouds along every view ray (shaders/clouds/cloud_march.{frag,comp}, one
// shared include) into the cloud target: rgb = L_c (in-scattered radiance of the clouds alone),
// a = T_c, and the transmittance-weighted cloud distance (m) beside it. Reads the atmosphere,
// view and cloud blocks, the transmittance and irradiance LUTs and the cloud volumes.
#include "gl/handles.h"
#include "sky/scene.h"

namespace sky {

struct CloudTargets {
  gl::Texture layer;     // RGBA32F (L_c, T_c)
  gl::Texture distance;  // R32F t_c
  gl::Framebuffer framebuffer;  // both attached (fragment pass)
  int width = 0, height = 0;
  explicit operator bool() const { return static_cast<bool>(layer); }
};

// Size of the cloud target for an image of image_width x image_height at resolution_scale.
void cloudTargetSize(const CloudQuality& quality, int image_width, int image_height, int& width, int& height);

struct PassContext;
// Marches this frame's sampling (CloudReprojection::beginFrame: the full-resolution cloud
// target, or one pixel of every reprojection block) with its jitter.
void runCloudMarch(PassContext& ctx);

}  // namespace sky
