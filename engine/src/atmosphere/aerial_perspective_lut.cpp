#include "atmosphere/aerial_perspective_lut.h"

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

void runAerialPerspectiveLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                             AerialPerspectiveLut& lut) {
  const int n = q.aerial_perspective_size;
  if (lut.size != n) {
    lut.inscatter = makeVolume(n);
    lut.transmittance = makeVolume(n);
    lut.size = n;
  }
  const GLuint program = shaders.program({"", "", "atmosphere/aerial_perspective_lut.comp", defines});
  glUseProgram(program);
  glProgramUniform1f(program, 2, static_cast<float>(q.aerial_perspective_distance_m));  // locations 2-3
  glProgramUniform1i(program, 3, q.aerial_perspective_steps);
  glBindImageTexture(0, lut.inscatter.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(1, lut.transmittance.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glDispatchCompute(static_cast<GLuint>((n + 7) / 8), static_cast<GLuint>((n + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace sky
