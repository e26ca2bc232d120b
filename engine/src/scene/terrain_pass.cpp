#include "scene/terrain_pass.h"

#include <cmath>

#include "frame/pass_context.h"

namespace sky {

void runTerrainPass(PassContext& ctx) {
  const TerrainDesc& t = ctx.content.terrain;
  const FrameTarget& f = ctx.frame;
  RenderTarget& depth = ctx.targets.get(TargetId::SceneDepth, f.width, f.height, GL_DEPTH_COMPONENT32F);
  ctx.frame.depth_texture = depth.texture.id();
  // The terrain excludes host geometry (frame_plan.cpp): the frame's colour is the radiance
  // target, drawn with the terrain's depth attached (the sky pass then samples the depth through
  // a colour-only framebuffer: no feedback loop).
  const GLuint fb = ctx.targets.colorDepthFramebuffer(TargetId::Radiance, TargetId::SceneDepth);
  // The grid centred on the camera's ground point, snapped to whole cells of the world plane.
  const double e = t.extent_m / t.cells;
  const double gx = ctx.view.ground_world.x, gy = ctx.view.ground_world.y;
  contract::TerrainParams params{};
  for (int c = 0; c < 3; ++c) params.albedo[static_cast<size_t>(c)] = static_cast<float>(t.albedo[c]);
  params.cells = t.cells;
  params.extent = static_cast<float>(t.extent_m);
  params.height_scale = static_cast<float>(t.height_m);
  params.grid[0] = static_cast<float>(std::round(gx / e) * e - gx);
  params.grid[1] = static_cast<float>(std::round(gy / e) * e - gy);
  params.grid[2] = static_cast<float>(gx);
  params.grid[3] = static_cast<float>(gy);
  ctx.blocks.set(params);

  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb);
  glViewport(f.x, f.y, f.width, f.height);
  const float clear_color[4] = {0, 0, 0, 0};
  const float clear_depth = 1.0f;
  glClearNamedFramebufferfv(fb, GL_COLOR, 0, clear_color);
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &clear_depth);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glUseProgram(ctx.program());
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 6 * t.cells * t.cells);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace sky
