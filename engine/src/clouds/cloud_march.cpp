#include "clouds/cloud_march.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// Uniforms of shaders/clouds/cloud_jitter.glsl.
void setSamplingUniforms(GLuint program, const CloudMarchSampling& s) {
  glProgramUniform4i(program, 10, s.pixel_x, s.pixel_y, s.full_width, s.full_height);
  glProgramUniform2f(program, 11, s.jitter_shift, s.jitter ? 1.0f : 0.0f);
  glBindTextureUnit(kUnitCloudBlueNoise, s.blue_noise);
}

}  // namespace

void cloudTargetSize(const Scene& scene, int& width, int& height) {
  const double s = scene.clouds.quality.resolution_scale;
  width = std::max(1, static_cast<int>(std::ceil(scene.width * s)));
  height = std::max(1, static_cast<int>(std::ceil(scene.height * s)));
}

void runCloudMarch(PassContext& ctx, const PlannedPass& pass, CloudTargets& targets,
                   const CloudMarchSampling& sampling) {
  const int w = sampling.width, h = sampling.height;
  ensureTargets(targets, w, h);
  if (pass.stage == "compute") {
    const GLuint program = ctx.shaders.program({"", "", pass.shaders.at(0), pass.defines});
    glProgramUniform2i(program, 0, w, h);
    setSamplingUniforms(program, sampling);
    glUseProgram(program);
    glBindImageTexture(0, targets.layer.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindImageTexture(1, targets.distance.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(static_cast<GLuint>((w + 7) / 8), static_cast<GLuint>((h + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    return;
  }
  const GLuint program = fragmentProgram(ctx, pass);
  glProgramUniform2i(program, 0, w, h);
  setSamplingUniforms(program, sampling);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, targets.framebuffer.id());
  glViewport(0, 0, w, h);
  glUseProgram(program);
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace sky
