#include "golden_render.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <glad/gl.h>
#include <glm/gtc/matrix_transform.hpp>

namespace sky::golden {
namespace {

// The host target of the host-composite case: texture names the renderer composites into.
struct HostTarget {
  GLuint color = 0, depth = 0;
  HostTarget(int w, int h) {
    glCreateTextures(GL_TEXTURE_2D, 1, &color);
    glTextureStorage2D(color, 1, GL_RGBA32F, w, h);
    glCreateTextures(GL_TEXTURE_2D, 1, &depth);
    glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, w, h);
    std::vector<float> c(static_cast<size_t>(w) * h * 4), d(static_cast<size_t>(w) * h);
    const int geometry_rows = 3 * h / 5;  // GL rows from the bottom
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        const double u = (x + 0.5) / w;
        // Surface radiance 0.01-0.05 varying by column and channel.
        c[4 * i + 0] = static_cast<float>(0.01 + 0.04 * u);
        c[4 * i + 1] = static_cast<float>(0.03);
        c[4 * i + 2] = static_cast<float>(0.05 - 0.04 * u);
        c[4 * i + 3] = 1.0f;
        // Reversed-Z infinite: window depth near / t; planes from 30 km (top geometry row) to 300 m.
        if (y < geometry_rows) {
          const double t = 300.0 * std::pow(100.0, static_cast<double>(y) / (geometry_rows - 1));
          d[i] = static_cast<float>(0.5 / t);
        } else {
          d[i] = 0.0f;  // empty: the far plane of reversed Z
        }
      }
    }
    glTextureSubImage2D(color, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, c.data());
    glTextureSubImage2D(depth, 0, 0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  }
  ~HostTarget() {
    glDeleteTextures(1, &color);
    glDeleteTextures(1, &depth);
  }
};

View hostView(const Scene& s) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const glm::dvec3 origin(35e3, -12e3, 0.0);
  const glm::dvec3 eye = glm::dvec3(0, 0, s.camera.altitude_m) - origin;
  const double th = (90.0 - s.camera.pitch_deg) * kDeg, ph = s.camera.heading_deg * kDeg;
  const glm::dvec3 forward(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  View v;
  v.origin_m = origin;
  v.view = glm::lookAt(eye, eye + forward, glm::dvec3(0, 0, 1));
  const double f = 1.0 / std::tan(0.5 * s.camera.fov_deg * kDeg);
  v.projection = glm::dmat4(0.0);
  v.projection[0][0] = f * s.height / s.width;
  v.projection[1][1] = f;
  v.projection[2][3] = -1.0;
  v.projection[3][2] = 0.5;  // near plane, m
  v.depth = DepthConvention::ZeroToOne;
  v.reversed_z = true;
  v.width = s.width;
  v.height = s.height;
  return v;
}

}  // namespace

GoldenFrame renderGolden(Context& context, const GoldenCase& c, const model::Atmosphere* atmosphere) {
  RendererOptions options;
  options.timing = PassTiming::Off;
  Renderer r(context, options);
  r.setScene(c.scene, OutputRequest{true});
  if (atmosphere) r.setAtmosphere(*atmosphere);
  if (c.host_composite) {
    const HostTarget host(c.scene.width, c.scene.height);
    View v = hostView(c.scene);
    v.host = {host.color, host.depth};
    for (int f = 0; f < c.frames; ++f) r.render(v);
    return {r.readRadiance(), r.readTonemapped(), {}};
  }
  for (int f = 0; f < c.frames; ++f) r.renderFrame();
  return {r.readRadiance(), r.readTonemapped(), c.scene.clouds.enabled ? r.readCloudLayer() : Image{}};
}

}  // namespace sky::golden
