#include "atmosphere/sky_pass.h"

#include "frame/pass_context.h"

namespace sky {

void runSkyPass(PassContext& ctx) {
  const Scene& c = ctx.content;
  contract::SkyParams params{};
  params.march_steps = c.sky.quality.per_pixel_steps;
  params.draw_sun_disc = c.sky.sun_disc ? 1 : 0;
  params.aerial_max_distance = static_cast<float>(c.sky.quality.aerial_perspective_distance_m);
  ctx.blocks.set(params);
  glDisable(GL_DEPTH_TEST);
  if (ctx.frame.depth_texture != 0) {
    // L = B + L_surface A (sky.frag): dst = src0 + dst src1.
    glEnable(GL_BLEND);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE, GL_SRC1_COLOR, GL_ZERO, GL_ONE);
    glBindTextureUnit(contract::UNIT_DEPTH, ctx.frame.depth_texture);
  } else {
    glDisable(GL_BLEND);
  }
  drawFullscreen(ctx, ctx.frame.framebuffer, ctx.frame.x, ctx.frame.y, ctx.frame.width, ctx.frame.height,
                 ctx.program());
  glDisable(GL_BLEND);
}

}  // namespace sky
