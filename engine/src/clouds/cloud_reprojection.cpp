#include "clouds/cloud_reprojection.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "clouds/cloud_blue_noise.h"
#include "clouds/cloud_reprojection_plan.h"

namespace sky {
namespace {

// The field's origin q0 = offset_m + wind_mps time_s (docs/clouds.md section 1), in double.
void fieldOrigin(const CloudsDesc& c, double q0[2]) {
  for (int i = 0; i < 2; ++i) q0[i] = c.offset_m[i] + c.wind_mps[i] * c.time_s;
}

// The clouds fields a converged pixel depends on: all but the field's motion.
CloudsDesc withoutMotion(CloudsDesc c) {
  c.offset_m[0] = c.offset_m[1] = 0;
  c.wind_mps[0] = c.wind_mps[1] = 0;
  c.time_s = 0;
  return c;
}

}  // namespace

void cloudBlockPixel(int block, long long frame, int& x, int& y) {
  // Bayer matrices (values = the frame in the block's cycle at that pixel, row y, column x).
  static constexpr int kBayer2[2][2] = {{0, 2}, {3, 1}};
  static constexpr int kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  x = y = 0;
  if (block == 1) return;
  if (block != 2 && block != 4) throw std::invalid_argument("cloudBlockPixel: block must be 1, 2 or 4");
  const int i = static_cast<int>(frame % (block * block));
  for (int r = 0; r < block; ++r) {
    for (int c = 0; c < block; ++c) {
      if ((block == 2 ? kBayer2[r][c] : kBayer4[r][c]) == i) {
        x = c;
        y = r;
      }
    }
  }
}

void CloudReprojection::release() {
  blue_noise_ = {};
  history_[0] = {};
  history_[1] = {};
  width_ = height_ = 0;
  has_resolved_ = history_valid_ = false;
  key_.clear();
  frame_ = 0;
}

void CloudReprojection::ensureHistory(int w, int h) {
  if (historyAllocated() && width_ == w && height_ == h) return;
  for (History& hist : history_) {
    hist.layer = gl::createLinearClampTexture2D(w, h, GL_RGBA32F);
    hist.aux = gl::createLinearClampTexture2D(w, h, GL_RG32F);
    hist.framebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(hist.framebuffer.id(), GL_COLOR_ATTACHMENT0, hist.layer.id(), 0);
    glNamedFramebufferTexture(hist.framebuffer.id(), GL_COLOR_ATTACHMENT1, hist.aux.id(), 0);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(hist.framebuffer.id(), 2, buffers);
    if (glCheckNamedFramebufferStatus(hist.framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("cloud history framebuffer is incomplete");
    }
  }
  width_ = w;
  height_ = h;
  history_valid_ = has_resolved_ = false;
}

CloudMarchSampling CloudReprojection::beginFrame(const Scene& scene, const PlannedPass& march,
                                                 const std::string& atmosphere_key) {
  CloudMarchSampling s;
  cloudTargetSize(scene, s.full_width, s.full_height);
  s.jitter = false;  // sample 0 of every pixel: step midpoints
  const CloudQuality& q = scene.clouds.quality;
  if (!q.reprojection) {
    release();  // reprojection off allocates no history and no blue noise
    s.width = s.full_width;
    s.height = s.full_height;
    sampling_ = s;
    return s;
  }
  // Everything a converged pixel depends on besides the clouds fields (compared on their own).
  std::string key = atmosphere_key + "|" + march.stage;
  for (const auto& [name, value] : march.defines) key += "|" + name + "=" + value;
  char buf[200];
  std::snprintf(buf, sizeof buf, "|sun %.17g %.17g|%dx%d|%dx%d|%d|jitter %d", scene.sun.zenith_deg,
                scene.sun.azimuth_deg, scene.width, scene.height, s.full_width, s.full_height,
                q.reprojection_pixels, jitter_ ? 1 : 0);
  key += buf;
  const CloudsDesc clouds = withoutMotion(scene.clouds);
  if (key != key_ || !(clouds == clouds_)) {
    key_ = key;
    clouds_ = clouds;
    history_valid_ = false;
    frame_ = 0;
  }
  if (!blue_noise_) blue_noise_ = makeCloudBlueNoise();
  s.blue_noise = blue_noise_.id();
  s.block = cloudReprojectionBlock(q);
  cloudBlockPixel(s.block, frame_, s.pixel_x, s.pixel_y);
  // Each pixel's k-th own sample falls in frame k N + (its Bayer index): k = frame / N.
  const long long k = frame_ / q.reprojection_pixels;
  constexpr double kGoldenFraction = 0.6180339887498949;  // (sqrt 5 - 1) / 2
  const double shift = 0.5 + static_cast<double>(k) * kGoldenFraction;
  s.jitter_shift = static_cast<float>(shift - std::floor(shift));
  s.jitter = jitter_ && k > 0;
  s.width = (s.full_width + s.block - 1) / s.block;
  s.height = (s.full_height + s.block - 1) / s.block;
  sampling_ = s;
  return s;
}

void CloudReprojection::resolve(PassContext& ctx, const PlannedPass& pass, const CloudTargets& fresh) {
  const CloudMarchSampling& s = sampling_;
  if (!fresh || fresh.width != s.width || fresh.height != s.height) {
    throw std::logic_error("cloud_reprojection: no fresh samples of this frame (cloud_march must run first)");
  }
  ensureHistory(s.full_width, s.full_height);
  const GpuView view = makeGpuView(ctx.scene);
  double origin[2];
  fieldOrigin(ctx.scene.clouds, origin);
  const double shift[2] = {origin[0] - previous_origin_[0], origin[1] - previous_origin_[1]};
  const bool still = history_valid_ && std::memcmp(&view, &previous_view_, sizeof view) == 0 &&
                     shift[0] == 0.0 && shift[1] == 0.0;
  const GpuView& p = history_valid_ ? previous_view_ : view;

  const GLuint program = fragmentProgram(ctx, pass);
  glProgramUniform4i(program, 0, s.pixel_x, s.pixel_y, s.block, history_valid_ ? 1 : 0);
  glProgramUniform4f(program, 1, p.camera_right[0], p.camera_right[1], p.camera_right[2], p.tan_half_fov);
  glProgramUniform4f(program, 2, p.camera_up[0], p.camera_up[1], p.camera_up[2], p.camera_altitude);
  glProgramUniform4f(program, 3, p.camera_forward[0], p.camera_forward[1], p.camera_forward[2], p.sun_azimuth);
  glProgramUniform4f(program, 4, static_cast<float>(shift[0]), static_cast<float>(shift[1]), still ? 1.0f : 0.0f,
                     static_cast<float>(kCloudHistoryMaxSamples));
  const History& previous = history_[1 - next_];
  glBindTextureUnit(kUnitCloudFreshLayer, fresh.layer.id());
  glBindTextureUnit(kUnitCloudFreshDistance, fresh.distance.id());
  glBindTextureUnit(kUnitCloudHistoryLayer, previous.layer.id());
  glBindTextureUnit(kUnitCloudHistoryAux, previous.aux.id());
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, history_[next_].framebuffer.id());
  glViewport(0, 0, width_, height_);
  glUseProgram(program);
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  previous_view_ = view;
  previous_origin_[0] = origin[0];
  previous_origin_[1] = origin[1];
  resolved_ = next_;
  next_ = 1 - next_;
  has_resolved_ = history_valid_ = true;
  ++frame_;
}

}  // namespace sky
