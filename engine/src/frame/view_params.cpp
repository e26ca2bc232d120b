#include "frame/view_params.h"

#include <cmath>
#include <numbers>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace sky {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void put(float dst[4], const glm::dvec3& v) {
  dst[0] = static_cast<float>(v.x);
  dst[1] = static_cast<float>(v.y);
  dst[2] = static_cast<float>(v.z);
  dst[3] = 0.0f;
}

glm::dvec3 direction(double zenith, double azimuth) {
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

}  // namespace

GpuView makeGpuView(const Scene& scene) {
  GpuView v{};
  const CameraDesc& cam = scene.camera;
  const glm::dvec3 forward = direction((90.0 - cam.pitch_deg) * kDeg, cam.heading_deg * kDeg);
  // Right is horizontal (no roll); at pitch +-90 the heading defines it.
  const glm::dvec3 right{std::sin(cam.heading_deg * kDeg), -std::cos(cam.heading_deg * kDeg), 0.0};
  const glm::dvec3 up = glm::cross(right, forward);
  put(v.camera_right, right);
  put(v.camera_up, up);
  put(v.camera_forward, forward);
  put(v.sun_direction, direction(scene.sun.zenith_deg * kDeg, scene.sun.azimuth_deg * kDeg));
  v.viewport[0] = static_cast<float>(scene.width);
  v.viewport[1] = static_cast<float>(scene.height);
  v.tan_half_fov = static_cast<float>(std::tan(0.5 * cam.fov_deg * kDeg));
  v.camera_altitude = static_cast<float>(cam.altitude_m);
  v.sun_azimuth = static_cast<float>(scene.sun.azimuth_deg * kDeg);
  v.primary_steps = scene.sky_march.primary_steps;
  v.light_steps = scene.sky_march.light_steps;
  const CameraMatrices m = cameraMatrices(scene);
  const glm::dmat4 vp = m.projection * m.view;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) v.view_projection[c * 4 + r] = static_cast<float>(vp[c][r]);
  }
  v.depth_range[0] = static_cast<float>(kCameraNearM);
  v.depth_range[1] = static_cast<float>(kCameraFarM);
  return v;
}

CameraMatrices cameraMatrices(const Scene& scene) {
  const CameraDesc& cam = scene.camera;
  const glm::dvec3 eye(0.0, 0.0, cam.altitude_m);
  const glm::dvec3 forward = direction((90.0 - cam.pitch_deg) * kDeg, cam.heading_deg * kDeg);
  const glm::dvec3 right{std::sin(cam.heading_deg * kDeg), -std::cos(cam.heading_deg * kDeg), 0.0};
  const glm::dvec3 up = glm::cross(right, forward);
  CameraMatrices m;
  m.view = glm::lookAt(eye, eye + forward, up);
  m.projection = glm::perspective(cam.fov_deg * kDeg, static_cast<double>(scene.width) / scene.height,
                                  kCameraNearM, kCameraFarM);
  m.near_m = kCameraNearM;
  m.far_m = kCameraFarM;
  return m;
}

}  // namespace sky
