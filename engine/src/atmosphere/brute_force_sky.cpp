#include "atmosphere/brute_force_sky.h"

namespace sky {

void runBruteForceSky(PassContext& ctx, const PlannedPass& pass) {
  const GLuint program = fragmentProgram(ctx, pass);
  RenderTarget& target = ctx.targets.get("radiance", ctx.scene.width, ctx.scene.height, GL_RGBA32F);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, target, program);
}

}  // namespace sky
