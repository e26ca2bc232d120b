#include "scene/terrain_pass.h"

#include <stdexcept>

#include "frame/bindings.h"

namespace sky {

void runTerrainPass(PassContext& ctx, const PlannedPass& pass) {
  const Scene& scene = ctx.scene;
  RenderTarget& color = ctx.targets.get("scene_color", scene.width, scene.height, GL_RGBA32F);
  RenderTarget& depth = ctx.targets.getDepth("scene_depth", scene.width, scene.height);
  glNamedFramebufferTexture(color.framebuffer.id(), GL_DEPTH_ATTACHMENT, depth.texture.id(), 0);
  if (glCheckNamedFramebufferStatus(color.framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("terrain: colour + depth framebuffer is incomplete");
  }
  const GLuint program = fragmentProgram(ctx, pass);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, color.framebuffer.id());
  glViewport(0, 0, scene.width, scene.height);
  const float clear_color[4] = {0, 0, 0, 0};
  const float clear_depth = 1.0f;
  glClearNamedFramebufferfv(color.framebuffer.id(), GL_COLOR, 0, clear_color);
  glClearNamedFramebufferfv(color.framebuffer.id(), GL_DEPTH, 0, &clear_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(program);
  glProgramUniform1i(program, 4, scene.terrain.cells);  // terrain.vert: locations 4-6
  glProgramUniform1f(program, 5, static_cast<float>(scene.terrain.extent_m));
  glProgramUniform1f(program, 6, static_cast<float>(scene.terrain.height_m));
  glProgramUniform3f(program, 3, static_cast<float>(scene.terrain.albedo[0]), static_cast<float>(scene.terrain.albedo[1]),
                     static_cast<float>(scene.terrain.albedo[2]));
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 6 * scene.terrain.cells * scene.terrain.cells);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace sky
