#pragma once
// The per-view block (std140; mirrors shaders/common/view.glsl).
#include <glm/glm.hpp>

#include "sky/renderer.h"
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
  float view_projection[16];  // column-major
  float depth_range[4];       // near, far
};
static_assert(sizeof(GpuView) == 96 + 64 + 16);

// The camera's near and far planes for opaque geometry (terrain, host objects).
inline constexpr double kCameraNearM = 10.0, kCameraFarM = 400e3;

// Local frame at the camera: +Z up; azimuth measured from +X towards +Y.
GpuView makeGpuView(const Scene& scene);

// View and projection of the scene camera for opaque geometry (sky/renderer.h: CameraMatrices).
CameraMatrices cameraMatrices(const Scene& scene);

}  // namespace sky
