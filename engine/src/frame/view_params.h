#pragma once
// A frame's view: the host's View turned into the shaders' local frame (contract/view_block.glsl)
// in double, and what the CPU keeps of it (the sky-view LUT's inputs, the cloud field's and the
// terrain's anchoring, the next frame's reprojection).
//
// Frames (sky/view.h): world W, planet-anchored, planet centre c = (0, 0, -R_g); host
// coordinates H = W - origin; the shaders' local frame L at the camera's ground point
// g = c + R_g up, up = (p_cam - c) / |p_cam - c|, with axes (x_L, y_L, up): x_L is the world's x
// projected onto the tangent plane, y_L = up x x_L (the identity when the camera is above the
// world origin). p_L = R (p_W - g), R's rows the local axes in world coordinates.
#include <glm/glm.hpp>

#include "contract/contract.h"
#include "sky/scene.h"
#include "sky/view.h"

namespace sky {

struct FrameView {
  contract::ViewBlock block{};
  glm::dvec3 camera_world{0.0};
  glm::dvec3 ground_world{0.0};     // g
  glm::dmat3 local_from_world{1.0};  // R (glm is column-major: R[col][row])
  double camera_altitude_m = 0;
  double sun_zenith_rad = 0;        // at the camera
  glm::dvec3 sun_local{0, 0, 1};
  glm::dmat4 world_to_clip{1.0};    // projection view T(-origin)
  bool equirect = false;
  bool host_geometry = false;
  int width = 0, height = 0;
};

// The sun's unit direction in the world frame from its zenith and azimuth there.
glm::dvec3 sunDirectionWorld(const SunDesc& sun);

// Throws std::invalid_argument naming the View field when the view cannot be rendered (empty
// viewport, a singular or non-perspective projection, non-finite matrices, a camera below the
// planet's centre).
FrameView makeFrameView(const View& view, const SunDesc& sun, double planet_radius_m, const SkyMarchQuality& march);

// A scene file's capture camera as a View: at scene.camera.altitude_m above the world origin,
// looking along heading/pitch, perspective fov with near/far kSceneNearM/kSceneFarM (or equirect).
inline constexpr double kSceneNearM = 10.0, kSceneFarM = 400e3;
View sceneCaptureView(const Scene& scene);

// Altitude of a world point above the ground, |p - c| - R_g without the planet-scale
// cancellation: (x^2 + y^2 + z (z + 2 R_g)) / (|p - c| + R_g).
double worldAltitude(const glm::dvec3& p, double planet_radius_m);

}  // namespace sky
