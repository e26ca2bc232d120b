#pragma once
// cloud_shadow_map (shaders/clouds/cloud_shadow_map.comp): the clouds' optical depth towards
// the sun, orthographic from the sun over kCloudShadowHalfWidthM around the camera, in
// kCloudShadowSlices slices along each texel's sun line (FP32: optical depth). Made every frame
// the scene asks for it (clouds.quality.shadow_map); cloud_march reads it instead of marching
// towards the sun.
#include "gl/handles.h"

namespace sky {

struct CloudShadowMap {
  gl::Texture depth;  // R32F size x size x slices: tau from the line's entry
  gl::Texture range;  // RG32F size x size: (lambda_in, lambda_out) of the line in the shell
  int size = 0;
  explicit operator bool() const { return static_cast<bool>(depth); }
};

// Needs the atmosphere, view and cloud blocks and the cloud volumes bound.
struct PassContext;
// cloud_shadow_map: the clouds' optical depth from the sun over a square around the camera.
void runCloudShadowMap(PassContext& ctx);

}  // namespace sky
