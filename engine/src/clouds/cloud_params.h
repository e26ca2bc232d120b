#pragma once
// The cloud block (shaders/contract/cloud_block.glsl): the clouds' fields as the shaders read
// them, with what the CPU derives in double (tile origins, the field's axes, phase fit).
#include "contract/contract.h"
#include "frame/view_params.h"
#include "sky/scene.h"

namespace sky {



// Half-width of the cloud shadow map's square around the camera (m): 60 km across covers what
// the light reaches the visible clouds through at moderate sun heights; beyond it the light
// march (if any) serves.
inline constexpr double kCloudShadowHalfWidthM = 30000;


// The cloud block for the clouds seen by a view (its frame anchors the field in the world; its
// sun orients the shadow map).
contract::CloudBlock makeCloudBlock(const CloudsDesc& clouds, const FrameView& view);

}  // namespace sky
