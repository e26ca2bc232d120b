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
  lut.dispatch(ctx.program());
}

}  // namespace sky
