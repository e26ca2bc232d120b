#include "post/tonemap.h"

#include <cmath>
#include <stdexcept>

#include "frame/bindings.h"
#include "post/spectral_to_srgb.h"

namespace sky {

void runTonemap(PassContext& ctx, const PlannedPass& pass) {
  const RenderTarget* radiance = ctx.targets.find("radiance");
  if (!radiance) throw std::logic_error("tonemap planned without a radiance pass before it");
  static const SpectralToSrgb m = channelSpectralToSrgb();
  GpuPost post{};
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) post.spectral_to_srgb[col][row] = static_cast<float>(m.m[row][col]);
  }
  // Saturation-based exposure (ISO 12232): L_max = 1.2 * 2^EV100 maps to 1.
  post.exposure = static_cast<float>(1.0 / (1.2 * std::exp2(ctx.scene.exposure.ev100)));

  glNamedBufferSubData(ctx.post_block, 0, sizeof(GpuPost), &post);

  RenderTarget& target = ctx.targets.get("tonemapped", radiance->width, radiance->height, GL_RGBA8);
  const GLuint program = fragmentProgram(ctx, pass);
  glBindBufferBase(GL_UNIFORM_BUFFER, 2, ctx.post_block);
  glBindTextureUnit(binding::kUnitRadiance, radiance->texture.id());
  drawFullscreen(ctx, target, program);
}

}  // namespace sky
