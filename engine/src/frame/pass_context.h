#pragma once
// What a pass driver gets to run with: the shader cache, the named targets, the scene, and the
// shared uniform blocks (binding 0: atmosphere, 1: view, 2: post).
#include "frame/render_targets.h"
#include "gl/shader_cache.h"
#include "sky/frame_plan.h"
#include "sky/scene.h"

namespace sky {

struct PassContext {
  gl::ShaderCache& shaders;
  RenderTargets& targets;
  const Scene& scene;
  GLuint empty_vao;
  GLuint atmosphere_block;
  GLuint view_block;
  GLuint post_block;  // binding 2: GpuPost
};

// The post-processing block (std140; mirrors shaders/post/tonemap.frag).
struct alignas(16) GpuPost {
  float spectral_to_srgb[3][4];  // columns of the 3x3 matrix
  float exposure;
  float pad[3];
};

// Builds the program of a planned fragment pass (vertex + fragment shaders, permutation defines).
inline GLuint fragmentProgram(PassContext& ctx, const PlannedPass& pass) {
  gl::ProgramDesc desc{pass.shaders.at(0), pass.shaders.at(1), {}, {}};
  desc.defines.assign(pass.defines.begin(), pass.defines.end());
  return ctx.shaders.program(desc);
}

// Draws the full-screen triangle into `target` with `program`.
inline void drawFullscreen(PassContext& ctx, const RenderTarget& target, GLuint program) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer.id());
  glViewport(0, 0, target.width, target.height);
  glUseProgram(program);
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace sky
