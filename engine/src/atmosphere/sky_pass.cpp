#include "atmosphere/sky_pass.h"

namespace sky {

void runSkyPass(PassContext& ctx, const PlannedPass& pass) {
  const GLuint program = fragmentProgram(ctx, pass);
  RenderTarget& target = ctx.targets.get("radiance", ctx.scene.width, ctx.scene.height, GL_RGBA32F);
  glProgramUniform1i(program, 3, ctx.scene.sky.quality.per_pixel_steps);  // sky.frag: locations 3-5
  glProgramUniform1i(program, 4, ctx.scene.sky.sun_disc ? 1 : 0);
  // The froxel lookups (opaque geometry, or clouds with the sky-view LUT) need their last slice's distance.
  bool opaque = false, clouds = false, per_pixel = false;
  for (const auto& [k, v] : pass.defines) {
    opaque = opaque || (k == "SKY_OPAQUE" && v == "1");
    clouds = clouds || (k == "SKY_CLOUDS" && v == "1");
    per_pixel = per_pixel || (k == "SKY_PER_PIXEL_MARCH" && v == "1");
  }
  if (opaque || (clouds && !per_pixel)) {
    glProgramUniform1f(program, 5, static_cast<float>(ctx.scene.sky.quality.aerial_perspective_distance_m));
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, target, program);
}

}  // namespace sky
