#include "clouds/cloud_shadow_map.h"

#include "clouds/cloud_params.h"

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

void runCloudShadowMap(gl::ShaderCache& shaders, int size, CloudShadowMap& map) {
  if (map.size != size) {
    map.depth = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(map.depth.id(), 1, GL_R32F, size, size, kCloudShadowSlices);
    setClampLinear(map.depth.id());
    map.range = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(map.range.id(), 1, GL_RG32F, size, size);
    setClampLinear(map.range.id());
    map.size = size;
  }
  const GLuint program = shaders.program({"", "", "clouds/cloud_shadow_map.comp", {}});
  glUseProgram(program);
  glBindImageTexture(0, map.depth.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(1, map.range.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  glDispatchCompute(static_cast<GLuint>((size + 7) / 8), static_cast<GLuint>((size + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace sky
