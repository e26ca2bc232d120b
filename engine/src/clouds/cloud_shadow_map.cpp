#include "clouds/cloud_shadow_map.h"

#include "clouds/cloud_params.h"
#include "frame/pass_context.h"

namespace sky {
namespace {

void setClampLinear(GLuint t) {
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(t, wrap, GL_CLAMP_TO_EDGE);
  }
}

}  // namespace

void runCloudShadowMap(PassContext& ctx) {
  const int size = ctx.content.clouds.quality.shadow_map_size;
  CloudShadowMap& map = ctx.clouds.shadow_map;
  if (map.size != size) {
    map.depth = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(map.depth.id(), 1, GL_R32F, size, size, kCloudShadowSlices);
    setClampLinear(map.depth.id());
    map.range = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(map.range.id(), 1, GL_RG32F, size, size);
    setClampLinear(map.range.id());
    map.size = size;
  }
  glBindImageTexture(contract::IMAGE_OUT_0, map.depth.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(contract::IMAGE_OUT_1, map.range.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  dispatch2D(ctx.program(), size, size);
}

}  // namespace sky
