#include "atmosphere/sky_pass.h"

namespace sky {

void runSkyPass(PassContext& ctx, const PlannedPass& pass) {
  const GLuint program = fragmentProgram(ctx, pass);
  RenderTarget& target = ctx.targets.get("radiance", ctx.scene.width, ctx.scene.height, GL_RGBA32F);
  glProgramUniform1i(program, 0, ctx.scene.sky.quality.per_pixel_steps);
  glProgramUniform1i(program, 1, ctx.scene.sky.sun_disc ? 1 : 0);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, target, program);
}

}  // namespace sky
