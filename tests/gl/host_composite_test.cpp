// The host-driven API (sky/view.h): the host's own matrices, floating origin, reversed-Z infinite
// projection and colour + depth targets, composited into in place.
//  - Where the host's depth is empty the composite is the sky the engine renders on its own.
//  - Over the host's geometry L = L_surface T + L_in: with the surface radiance 0 and 1 the two
//    composites give L_in and T, compared with the reference along the centre pixel's ray (the
//    aerial-perspective case of tests/support/reference_queries.h: T by quadrature, L_in =
//    L(0) - T L(t) from the converged orders solver).
//  - The same view through a standard projection, and through another floating origin, gives
//    the same image; the host's GL state survives.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "atmosphere/atmosphere_params.h"
#include "gl/gl_state.h"
#include "gl/handles.h"
#include "gl_test_env.h"
#include "reference/transmittance.h"
#include "reference_queries.h"

namespace sky::test {
namespace {

class HostCompositeTest : public GlTest {};

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kW = 33, kH = 17;
constexpr double kNear = 0.5;

// The host's targets: colour cleared to `radiance`, depth to `depth` in the lower half of the
// image (geometry) and to `empty` in the upper half (sky).
struct HostTargets {
  gl::Texture color = gl::createTexture(GL_TEXTURE_2D), depth = gl::createTexture(GL_TEXTURE_2D);
  HostTargets(float radiance, float depth_value, float empty) {
    glTextureStorage2D(color.id(), 1, GL_RGBA32F, kW, kH);
    glTextureStorage2D(depth.id(), 1, GL_DEPTH_COMPONENT32F, kW, kH);
    const float c[4] = {radiance, radiance, radiance, 1};
    glClearTexImage(color.id(), 0, GL_RGBA, GL_FLOAT, c);
    std::vector<float> d(static_cast<size_t>(kW) * kH);
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) d[static_cast<size_t>(y) * kW + x] = y <= kH / 2 ? depth_value : empty;
    }
    glTextureSubImage2D(depth.id(), 0, 0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  }
};

// The aerial-perspective case's camera (300 m above the world origin, heading 40, pitch 5) in
// host coordinates of floating origin `origin`, reversed-Z infinite or standard projection.
View hostView(const AerialCase& ac, const glm::dvec3& origin, bool reversed) {
  const glm::dvec3 eye = glm::dvec3(0, 0, ac.camera_altitude_m) - origin;
  const double th = (90.0 - ac.pitch_deg) * kDeg, ph = ac.heading_deg * kDeg;
  const glm::dvec3 forward(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  View v;
  v.origin_m = origin;
  v.view = glm::lookAt(eye, eye + forward, glm::dvec3(0, 0, 1));
  const double fovy = 60 * kDeg, aspect = static_cast<double>(kW) / kH;
  if (reversed) {
    const double f = 1.0 / std::tan(fovy / 2);
    v.projection = glm::dmat4(0.0);
    v.projection[0][0] = f / aspect;
    v.projection[1][1] = f;
    v.projection[2][3] = -1.0;
    v.projection[3][2] = kNear;
    v.depth = DepthConvention::ZeroToOne;
    v.reversed_z = true;
  } else {
    v.projection = glm::perspective(fovy, aspect, kNear, 400e3);
  }
  v.width = kW;
  v.height = kH;
  return v;
}

// Window depth of eye distance t along the axis.
float windowDepth(bool reversed, double t) {
  if (reversed) return static_cast<float>(kNear / t);  // clip z = n, w = t
  const double f = 400e3, n = kNear;
  return static_cast<float>(0.5 * ((f + n - 2.0 * n * f / t) / (f - n)) + 0.5);
}

Image composite(Renderer& r, View v, float radiance, double t) {
  const HostTargets host(radiance, windowDepth(v.reversed_z, t), v.reversed_z ? 0.0f : 1.0f);
  v.host = {host.color.id(), host.depth.id()};
  r.render(v);
  return r.readRadiance();
}

double maxRelative(const Image& a, const Image& b, bool upper_half_only) {
  double worst = 0;
  for (int y = 0; y < a.height; ++y) {
    if (upper_half_only && y > a.height / 2 - 1) continue;  // rows top to bottom: sky is the top
    for (int x = 0; x < a.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double va = a.at(x, y, c), vb = b.at(x, y, c);
        worst = std::max(worst, std::abs(va - vb) / std::max(std::abs(vb), 1e-12));
      }
    }
  }
  return worst;
}

TEST_F(HostCompositeTest, SkyWhereDepthIsEmptyAndAerialPerspectiveOverGeometryMatchTheReference) {
  const AerialCase ac;
  const model::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const auto ref_radiance = referenceRadiance(atm, aerialQueries(atm, ac), "aerial-perspective-earth");
  Renderer r(glContext());
  r.setSun({ac.sun_zenith_deg, ac.sun_azimuth_deg});
  const glm::dvec3 origin(1234.5, -987.25, 0.0);
  const View v = hostView(ac, origin, true);
  r.render(v);
  const Image sky_alone = r.readRadiance();

  const gl::GlState before = gl::GlState::capture();
  const double view_zenith = (90.0 - ac.pitch_deg) * kDeg, r0 = atm.bottom_radius_m + ac.camera_altitude_m;
  double worst_t = 0, worst_l = 0;
  for (size_t k = 0; k < kAerialDistances.size(); ++k) {
    const double t = kAerialDistances[k];
    const Image dark = composite(r, v, 0.0f, t), lit = composite(r, v, 1.0f, t);
    EXPECT_LT(maxRelative(dark, sky_alone, true), 1e-6) << "the sky above the host's geometry, t " << t;
    const ref::Vec3 a{0, 0, r0};
    const ref::Vec3 b{t * std::sin(view_zenith), 0, r0 + t * std::cos(view_zenith)};
    const ref::Spectrum T = ref::transmittanceBetween(atm, a, b);
    const int cx = kW / 2, cy = kH - 1 - kH / 2;  // the centre pixel, on the geometry's row (bottom half)
    for (int c = 0; c < 3; ++c) {
      const size_t ch = static_cast<size_t>(c);
      const double L_in_ref = ref_radiance[0][ch] - T[ch] * ref_radiance[k + 1][ch];
      const double L_in = dark.at(cx, cy, c), T_gpu = lit.at(cx, cy, c) - L_in;
      worst_t = std::max(worst_t, std::abs(T_gpu / T[ch] - 1));
      worst_l = std::max(worst_l, std::abs(L_in / L_in_ref - 1));
      std::printf("t %6.0f m ch %d: T %.5f (ref %.5f), L_in %.5e (ref %.5e)\n", t, c, T_gpu, T[ch], L_in, L_in_ref);
    }
  }
  EXPECT_TRUE(before.differences(gl::GlState::capture()).empty());
  std::printf("worst: T %.3f%%, L_in %.3f%%\n", 100 * worst_t, 100 * worst_l);
  // aerial_perspective_lut_test's bound for L_in (3%, the froxels at 32^3); T from the same
  // froxels, measured below 1%.
  EXPECT_LT(worst_t, 0.01);
  EXPECT_LT(worst_l, 0.03);
}

TEST_F(HostCompositeTest, ReversedZAndFloatingOriginDoNotChangeTheImage) {
  const AerialCase ac;
  Renderer r(glContext());
  r.setSun({ac.sun_zenith_deg, ac.sun_azimuth_deg});
  const double t = kAerialDistances[1];
  const Image reversed = composite(r, hostView(ac, {0, 0, 0}, true), 0.02f, t);
  const Image standard = composite(r, hostView(ac, {0, 0, 0}, false), 0.02f, t);
  const Image shifted = composite(r, hostView(ac, {35e3, -12e3, 0}, true), 0.02f, t);
  const double d_projection = maxRelative(standard, reversed, false);
  const double d_origin = maxRelative(shifted, reversed, false);
  std::printf("standard vs reversed-Z infinite: %.2e, floating origin 37 km away: %.2e (max relative)\n",
              d_projection, d_origin);
  // Float rounding of the ray directions and the depth reconstruction (the standard projection's
  // depth at 10 km holds ~1e-4 of the distance).
  EXPECT_LT(d_projection, 2e-3);
  EXPECT_LT(d_origin, 1e-4);
}

}  // namespace
}  // namespace sky::test
