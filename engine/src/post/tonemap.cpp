#include "post/tonemap.h"

#include <cmath>

#include "frame/pass_context.h"
#include "post/spectral_to_srgb.h"

namespace sky {

void runTonemap(PassContext& ctx) {
  // The sky's spectra change with the sun and the camera's altitude: the conversion follows both
  // (a few flops per frame).
  const SpectralToSrgb m = channelSpectralToSrgb(ctx.view.sun_zenith_rad, ctx.view.camera_altitude_m);
  contract::PostBlock post{};
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) post.spectral_to_srgb.col[col][static_cast<size_t>(row)] = static_cast<float>(m.m[row][col]);
  }
  // Saturation-based exposure (ISO 12232): L_max = 1.2 * 2^EV100 maps to 1.
  post.exposure = static_cast<float>(1.0 / (1.2 * std::exp2(ctx.content.exposure.ev100)));
  ctx.blocks.set(post);
  const FrameTarget& f = ctx.frame;
  RenderTarget& target = ctx.targets.get(TargetId::Tonemapped, f.width, f.height, GL_RGBA8);
  glBindTextureUnit(contract::UNIT_RADIANCE, f.color_texture);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  drawFullscreen(ctx, target.framebuffer.id(), 0, 0, f.width, f.height, ctx.program());
}

}  // namespace sky
