#include "atmosphere/lut_texture.h"

#include "frame/pass_context.h"

namespace sky {

void LutTexture::ensure(int width, int height, int layers) {
  if (texture_ && width == width_ && height == height_ && layers == layers_) return;
  texture_ = gl::createTexture(layers > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D);
  if (layers > 1) glTextureStorage3D(texture_.id(), 1, GL_RGBA32F, width, height, layers);
  else glTextureStorage2D(texture_.id(), 1, GL_RGBA32F, width, height);
  glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  width_ = width;
  height_ = height;
  layers_ = layers;
}

void LutTexture::dispatch(GLuint program) const {
  glBindImageTexture(contract::IMAGE_OUT_0, texture_.id(), 0, layers_ > 1 ? GL_TRUE : GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA32F);
  dispatch2D(program, width_, height_);  // later passes sample it, or read it back
}

}  // namespace sky
