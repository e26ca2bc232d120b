#include "atmosphere/aerial_perspective_lut.h"

#include "frame/pass_context.h"

namespace sky {
namespace {

gl::Texture makeVolume(int n) {
  gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
  glTextureStorage3D(t.id(), 1, GL_RGBA32F, n, n, n);
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(t.id(), wrap, GL_CLAMP_TO_EDGE);
  }
  return t;
}

}  // namespace

void runAerialPerspectiveLut(PassContext& ctx) {
  const AtmosphereQuality& q = ctx.content.sky.quality;
  AerialPerspectiveLut& lut = ctx.luts.aerial_perspective;
  const int n = q.aerial_perspective_size;
  if (lut.size != n) {
    lut.inscatter = makeVolume(n);
    lut.transmittance = makeVolume(n);
    lut.size = n;
  }
  contract::AerialPerspectiveLutParams params{};
  params.max_distance = static_cast<float>(q.aerial_perspective_distance_m);
  params.steps_per_slice = q.aerial_perspective_steps;
  ctx.blocks.set(params);
  glBindImageTexture(contract::IMAGE_OUT_0, lut.inscatter.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(contract::IMAGE_OUT_1, lut.transmittance.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  dispatch2D(ctx.program(), n, n);  // one invocation per froxel column, all slices
}

}  // namespace sky
