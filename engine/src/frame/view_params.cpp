#include "frame/view_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "sky/model/units.h"

namespace sky {
namespace {

using model::kDegree;

void put(contract::vec4& dst, const glm::dvec3& v, double w = 0.0) {
  dst[0] = static_cast<float>(v.x);
  dst[1] = static_cast<float>(v.y);
  dst[2] = static_cast<float>(v.z);
  dst[3] = static_cast<float>(w);
}

void put(contract::mat4& dst, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) dst.col[c][static_cast<size_t>(r)] = static_cast<float>(m[c][r]);
  }
}

glm::dvec3 direction(double zenith, double azimuth) {
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

// A 4x4 with the 3x3 rotation `r` and no translation.
glm::dmat4 rotation4(const glm::dmat3& r) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) m[c][k] = r[c][k];
  }
  return m;
}

}  // namespace

glm::dvec3 sunDirectionWorld(const SunDesc& sun) { return direction(sun.zenith_deg * kDegree, sun.azimuth_deg * kDegree); }

double worldAltitude(const glm::dvec3& p, double Rg) {
  const glm::dvec3 rel(p.x, p.y, p.z + Rg);
  const double r = glm::length(rel);
  return (p.x * p.x + p.y * p.y + p.z * (p.z + 2.0 * Rg)) / (r + Rg);
}

FrameView makeFrameView(const View& v, const SunDesc& sun, double Rg, const SkyMarchQuality& march) {
  if (v.width < 1 || v.height < 1 || v.width > 16384 || v.height > 16384) {
    throw std::invalid_argument("View.width and View.height must be in [1, 16384] (got " + std::to_string(v.width) +
                                " x " + std::to_string(v.height) + ")");
  }
  if (!finite(v.view) || !finite(v.projection) || !std::isfinite(v.origin_m.x) || !std::isfinite(v.origin_m.y) ||
      !std::isfinite(v.origin_m.z)) {
    throw std::invalid_argument("View.view, View.projection and View.origin_m must be finite");
  }
  FrameView f;
  f.width = v.width;
  f.height = v.height;
  f.equirect = v.kind == ViewProjection::Equirect;
  f.host_geometry = v.host.depth_texture != 0;

  // The camera in the world frame, and its orientation: eye -> host coordinates.
  const glm::dmat4 eye_to_host = glm::inverse(v.view);
  f.camera_world = v.origin_m + glm::dvec3(eye_to_host[3]);
  const glm::dvec3 centre(0.0, 0.0, -Rg);
  const glm::dvec3 rel = f.camera_world - centre;
  const double r = glm::length(rel);
  if (!(r > 0.5 * Rg)) throw std::invalid_argument("View: the camera is inside the planet (its distance from the centre is below R_ground / 2)");
  const glm::dvec3 up = rel / r;
  f.camera_altitude_m = worldAltitude(f.camera_world, Rg);
  if (!(f.camera_altitude_m >= 0.0)) {
    throw std::invalid_argument("View: the camera is below the ground (altitude " + std::to_string(f.camera_altitude_m) +
                                " m)");
  }
  f.ground_world = centre + Rg * up;
  // Local axes: the world's x on the tangent plane (the world's y where x is nearly vertical).
  glm::dvec3 x = glm::dvec3(1, 0, 0) - up.x * up;
  if (glm::length(x) < 1e-3) x = glm::dvec3(0, 1, 0) - up.y * up;
  x = glm::normalize(x);
  const glm::dvec3 y = glm::cross(up, x);
  // R: rows x, y, up (glm column-major: R[col][row]).
  glm::dmat3 R;
  for (int c = 0; c < 3; ++c) {
    R[c][0] = x[c];
    R[c][1] = y[c];
    R[c][2] = up[c];
  }
  f.local_from_world = R;

  const glm::dvec3 s_world = sunDirectionWorld(sun);
  f.sun_local = R * s_world;
  f.sun_zenith_rad = std::acos(std::clamp(f.sun_local.z, -1.0, 1.0));

  contract::ViewBlock& b = f.block;
  put(b.sun_direction, f.sun_local);
  b.viewport[0] = static_cast<float>(v.width);
  b.viewport[1] = static_cast<float>(v.height);
  b.viewport_origin[0] = static_cast<float>(v.x);
  b.viewport_origin[1] = static_cast<float>(v.y);
  b.camera_altitude = static_cast<float>(f.camera_altitude_m);
  b.sun_azimuth = static_cast<float>(std::atan2(f.sun_local.y, f.sun_local.x));
  b.primary_steps = march.primary_steps;
  b.light_steps = march.light_steps;

  if (f.equirect) {
    b.depth_params[0] = -1.0f;
    b.depth_params[1] = 1.0f;
    return f;
  }
  const double det = glm::determinant(v.projection);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) throw std::invalid_argument("View.projection must be invertible");
  // Rotation eye -> local: R (host axes are the world's) times the eye -> host rotation.
  const glm::dmat3 eye_rot(eye_to_host);
  const glm::dmat4 clip_to_local = rotation4(R * eye_rot) * glm::inverse(v.projection);
  put(b.clip_to_local, clip_to_local);
  // Local (origin g) -> host coordinates: p_H = R^T p_L + g - origin.
  glm::dmat4 local_to_host = rotation4(glm::transpose(R));
  local_to_host[3] = glm::dvec4(f.ground_world - v.origin_m, 1.0);
  put(b.local_to_clip, v.projection * v.view * local_to_host);
  f.world_to_clip = v.projection * v.view * glm::translate(glm::dmat4(1.0), -v.origin_m);

  // The near plane's clip z (ray directions) and the window depth of empty pixels.
  const bool zero_to_one = v.depth == DepthConvention::ZeroToOne;
  b.depth_params[0] = v.reversed_z ? 1.0f : (zero_to_one ? 0.0f : -1.0f);
  b.depth_params[1] = v.reversed_z ? 0.0f : 1.0f;
  b.depth_params[2] = zero_to_one ? 1.0f : 0.0f;
  return f;
}

View sceneCaptureView(const Scene& scene) {
  const CameraDesc& cam = scene.camera;
  View v;
  v.width = scene.width;
  v.height = scene.height;
  const glm::dvec3 eye(0.0, 0.0, cam.altitude_m);
  if (cam.projection == Projection::Equirect) {
    v.kind = ViewProjection::Equirect;
    v.view = glm::translate(glm::dmat4(1.0), -eye);
    return v;
  }
  const glm::dvec3 forward = direction((90.0 - cam.pitch_deg) * kDegree, cam.heading_deg * kDegree);
  // Right is horizontal (no roll); at pitch +-90 the heading defines it.
  const glm::dvec3 right{std::sin(cam.heading_deg * kDegree), -std::cos(cam.heading_deg * kDegree), 0.0};
  const glm::dvec3 up = glm::cross(right, forward);
  v.view = glm::lookAt(eye, eye + forward, up);
  v.projection = glm::perspective(cam.fov_deg * kDegree, static_cast<double>(scene.width) / scene.height, kSceneNearM,
                                  kSceneFarM);
  return v;
}

}  // namespace sky
