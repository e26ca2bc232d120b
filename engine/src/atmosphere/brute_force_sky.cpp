#include "atmosphere/brute_force_sky.h"

#include "frame/pass_context.h"

namespace sky {

void runBruteForceSky(PassContext& ctx) {
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, ctx.frame.framebuffer, ctx.frame.x, ctx.frame.y, ctx.frame.width, ctx.frame.height,
                 ctx.program());
}

}  // namespace sky
