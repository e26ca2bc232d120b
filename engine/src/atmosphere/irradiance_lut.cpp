#include "atmosphere/irradiance_lut.h"

#include "frame/pass_context.h"

namespace sky {

void runIrradianceLut(PassContext& ctx) {
  const AtmosphereQuality& q = ctx.content.sky.quality;
  ctx.luts.irradiance.ensure(q.irradiance_width, q.irradiance_height);
  contract::IrradianceLutParams params{};
  params.ray_steps = q.irradiance_steps;
  params.sqrt_directions = q.irradiance_sqrt_directions;
  ctx.blocks.set(params);
  ctx.luts.irradiance.dispatch(ctx.program());
}

}  // namespace sky
