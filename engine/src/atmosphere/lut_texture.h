#pragma once
// A 2D (or 2D-array, layers > 1) RGBA32F LUT texture that a compute pass writes through image
// unit IMAGE_OUT_0 and later passes sample with linear filtering (texel centres at the mapping's ends).
#include "gl/handles.h"

namespace sky {

class LutTexture {
 public:
  // (Re)allocates when the size changed. Both axes clamp: every LUT map puts texel centres at its
  // ends (lut_mapping.glsl), the sky-view azimuth included (folded to [0, pi]).
  void ensure(int width, int height, int layers = 1);
  // Binds the texture as image IMAGE_OUT_0 and dispatches `program` over its texels.
  void dispatch(GLuint program) const;
  GLuint id() const { return texture_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int layers() const { return layers_; }
  explicit operator bool() const { return static_cast<bool>(texture_); }

 private:
  gl::Texture texture_;
  int width_ = 0, height_ = 0, layers_ = 1;
};

}  // namespace sky
