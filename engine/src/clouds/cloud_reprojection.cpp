#include "clouds/cloud_reprojection.h"

#include <cmath>
#include <stdexcept>

#include "clouds/cloud_blue_noise.h"
#include "clouds/cloud_reprojection_plan.h"
#include "frame/pass_context.h"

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
  inputs_ = {};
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

const CloudMarchSampling& CloudReprojection::beginFrame(const PassContext& ctx) {
  const Scene& scene = ctx.content;
  CloudMarchSampling s;
  cloudTargetSize(scene.clouds.quality, ctx.view.width, ctx.view.height, s.full_width, s.full_height);
  s.jitter = false;  // sample 0 of every pixel: step midpoints
  const CloudQuality& q = scene.clouds.quality;
  if (!q.reprojection) {
    release();  // reprojection off allocates no history and no blue noise
    s.width = s.full_width;
    s.height = s.full_height;
    sampling_ = s;
    return sampling_;
  }
  // Everything a converged pixel depends on (the camera and the field's motion are reprojected).
  const Inputs inputs{ctx.plan_version, ctx.luts.builds, scene.sun, withoutMotion(scene.clouds), ctx.view.width,
                      ctx.view.height, jitter_};
  if (!(inputs == inputs_)) {
    inputs_ = inputs;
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
  return sampling_;
}

void CloudReprojection::resolve(PassContext& ctx) {
  const CloudMarchSampling& s = sampling_;
  const CloudTargets& fresh = ctx.clouds.targets;
  if (!fresh || fresh.width != s.width || fresh.height != s.height) {
    throw std::logic_error("cloud_reprojection: no fresh samples of this frame (cloud_march must run first)");
  }
  ensureHistory(s.full_width, s.full_height);
  const FrameView& v = ctx.view;
  double origin[2];
  fieldOrigin(ctx.content.clouds, origin);
  const double shift[2] = {origin[0] - previous_origin_[0], origin[1] - previous_origin_[1]};
  const double sun_azimuth = v.block.sun_azimuth;
  const bool still = history_valid_ && v.world_to_clip == previous_world_to_clip_ &&
                     v.camera_world == previous_camera_ && sun_azimuth == previous_sun_azimuth_ && shift[0] == 0.0 &&
                     shift[1] == 0.0;

  // This frame's local frame -> world: p_W = R^T p_L + g.
  const glm::dmat3 Rt = glm::transpose(v.local_from_world);
  glm::dmat4 local_to_world(1.0);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) local_to_world[c][r] = Rt[c][r];
  }
  local_to_world[3] = glm::dvec4(v.ground_world, 1.0);
  const bool have = history_valid_;
  const glm::dmat4 prev_clip = (have ? previous_world_to_clip_ : v.world_to_clip) * local_to_world;
  const glm::dvec3 prev_camera = v.local_from_world * ((have ? previous_camera_ : v.camera_world) - v.ground_world);
  // The field's own motion in this frame's local axes.
  const glm::dvec3 motion = v.local_from_world * glm::dvec3(shift[0], shift[1], 0.0);

  contract::CloudReprojectionParams params{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) params.previous_local_to_clip.col[c][static_cast<size_t>(r)] = static_cast<float>(prev_clip[c][r]);
  }
  params.previous_camera[0] = static_cast<float>(prev_camera.x);
  params.previous_camera[1] = static_cast<float>(prev_camera.y);
  params.previous_camera[2] = static_cast<float>(prev_camera.z);
  params.previous_camera[3] = static_cast<float>(have ? previous_sun_azimuth_ : sun_azimuth);
  params.block[0] = s.pixel_x;
  params.block[1] = s.pixel_y;
  params.block[2] = s.block;
  params.block[3] = history_valid_ ? 1 : 0;
  params.motion[0] = static_cast<float>(motion.x);
  params.motion[1] = static_cast<float>(motion.y);
  params.motion[2] = still ? 1.0f : 0.0f;
  params.motion[3] = static_cast<float>(kCloudHistoryMaxSamples);
  ctx.blocks.set(params);

  const History& previous = history_[1 - next_];
  glBindTextureUnit(contract::UNIT_CLOUD_FRESH_LAYER, fresh.layer.id());
  glBindTextureUnit(contract::UNIT_CLOUD_FRESH_DISTANCE, fresh.distance.id());
  glBindTextureUnit(contract::UNIT_CLOUD_HISTORY_LAYER, previous.layer.id());
  glBindTextureUnit(contract::UNIT_CLOUD_HISTORY_AUX, previous.aux.id());
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, history_[next_].framebuffer.id(), 0, 0, width_, height_, ctx.program());

  previous_world_to_clip_ = v.world_to_clip;
  previous_camera_ = v.camera_world;
  previous_sun_azimuth_ = sun_azimuth;
  previous_origin_[0] = origin[0];
  previous_origin_[1] = origin[1];
  resolved_ = next_;
  next_ = 1 - next_;
  has_resolved_ = history_valid_ = true;
  ++frame_;
}

void runCloudReprojection(PassContext& ctx) { ctx.clouds.reprojection.resolve(ctx); }

}  // namespace sky
