#pragma once
// The per-view block (std140; mirrors shaders/common/view.glsl).
#include "sky/scene.h"

namespace sky {

struct alignas(16) GpuView {
  float camera_right[4];
  float camera_up[4];
  float camera_forward[4];
  float sun_direction[4];
  float viewport[2];
  float tan_half_fov;
  float camera_altitude;
  float sun_azimuth;
  int primary_steps;
  int light_steps;
  float pad0;
};
static_assert(sizeof(GpuView) == 96);

// Local frame at the camera: +Z up; azimuth measured from +X towards +Y.
GpuView makeGpuView(const Scene& scene);

}  // namespace sky
