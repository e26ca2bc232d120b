#include "atmosphere/sky_pass.h"

namespace sky {

void runSkyPass(PassContext& ctx, const PlannedPass& pass) {
  const GLuint program = fragmentProgram(ctx, pass);
  RenderTarget& target = ctx.targets.get("radiance", ctx.scene.width, ctx.scene.height, GL_RGBA32F);
  glProgramUniform1i(program, 0, ctx.scene.sky.quality.per_pixel_steps);
  glProgramUniform1i(program, 1, ctx.scene.sky.sun_disc ? 1 : 0);
  for (const auto& [k, v] : pass.defines) {
    if (k == "SKY_OPAQUE" && v == "1") {
      glProgramUniform1f(program, 2, static_cast<float>(ctx.scene.sky.quality.aerial_perspective_distance_m));
    }
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, target, program);
}

}  // namespace sky
