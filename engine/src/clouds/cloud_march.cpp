#include "clouds/cloud_march.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frame/pass_context.h"

namespace sky {
namespace {

void ensureTargets(CloudTargets& t, int w, int h) {
  if (t && t.width == w && t.height == h) return;
  t.layer = gl::createLinearClampTexture2D(w, h, GL_RGBA32F);
  t.distance = gl::createLinearClampTexture2D(w, h, GL_R32F);
  t.framebuffer = gl::createFramebuffer();
  glNamedFramebufferTexture(t.framebuffer.id(), GL_COLOR_ATTACHMENT0, t.layer.id(), 0);
  glNamedFramebufferTexture(t.framebuffer.id(), GL_COLOR_ATTACHMENT1, t.distance.id(), 0);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glNamedFramebufferDrawBuffers(t.framebuffer.id(), 2, buffers);
  if (glCheckNamedFramebufferStatus(t.framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("cloud target framebuffer is incomplete");
  }
  t.width = w;
  t.height = h;
}

}  // namespace

void cloudTargetSize(const CloudQuality& q, int image_width, int image_height, int& width, int& height) {
  const double s = q.resolution_scale;
  width = std::max(1, static_cast<int>(std::ceil(image_width * s)));
  height = std::max(1, static_cast<int>(std::ceil(image_height * s)));
}

void runCloudMarch(PassContext& ctx) {
  const CloudMarchSampling& s = ctx.clouds.reprojection.beginFrame(ctx);
  CloudTargets& targets = ctx.clouds.targets;
  const int w = s.width, h = s.height;
  ensureTargets(targets, w, h);
  contract::CloudSamplingParams params{};
  params.target[0] = w;
  params.target[1] = h;
  params.block[0] = s.pixel_x;
  params.block[1] = s.pixel_y;
  params.block[2] = s.full_width;
  params.block[3] = s.full_height;
  params.jitter[0] = s.jitter_shift;
  params.jitter[1] = s.jitter ? 1.0f : 0.0f;
  ctx.blocks.set(params);
  glBindTextureUnit(contract::UNIT_CLOUD_BLUE_NOISE, s.blue_noise);
  if (ctx.content.clouds.quality.pass == CloudPass::Compute) {
    glBindImageTexture(contract::IMAGE_OUT_0, targets.layer.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindImageTexture(contract::IMAGE_OUT_1, targets.distance.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    dispatch2D(ctx.program(), w, h);
    return;
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, targets.framebuffer.id(), 0, 0, w, h, ctx.program());
}

}  // namespace sky
