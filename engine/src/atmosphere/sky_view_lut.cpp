#include "atmosphere/sky_view_lut.h"

#include "frame/pass_context.h"

namespace sky {

void runSkyViewLut(PassContext& ctx) {
  const AtmosphereQuality& q = ctx.content.sky.quality;
  ctx.luts.sky_view.ensure(q.sky_view_width, q.sky_view_height);
  contract::SkyViewLutParams params{};
  params.ray_steps = q.sky_view_steps;
  ctx.blocks.set(params);
  ctx.luts.sky_view.dispatch(ctx.program());
}

}  // namespace sky
