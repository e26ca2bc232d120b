#include "atmosphere/transmittance_lut.h"

#include "frame/pass_context.h"

namespace sky {

void runTransmittanceLut(PassContext& ctx) {
  const AtmosphereQuality& q = ctx.content.sky.quality;
  LutTexture& lut = ctx.luts.transmittance;
  lut.ensure(q.transmittance_width, q.transmittance_height);
  contract::TransmittanceLutParams params{};
  params.segments = q.transmittance_segments;
  ctx.blocks.set(params);
  lut.dispatch(ctx.program(0));
  // The disc-averaged transmittance to the sun, from the LUT just written, at the same size.
  LutTexture& sun = ctx.luts.sun_transmittance;
  sun.ensure(q.transmittance_width, q.transmittance_height);
  glBindTextureUnit(contract::UNIT_TRANSMITTANCE, lut.id());
  sun.dispatch(ctx.program(1));
}

}  // namespace sky
