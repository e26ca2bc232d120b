#include "frame/readback.h"

#include <vector>

namespace sky {

Image readTextureRegion(GLuint texture, int x, int y, int width, int height, int channels) {
  Image img;
  img.width = width;
  img.height = height;
  img.channels = channels;
  std::vector<float> rgba(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureSubImage(texture, 0, x, y, 0, width, height, 1, GL_RGBA, GL_FLOAT,
                       static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
  img.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels));
  for (int row = 0; row < height; ++row) {
    const size_t src_row = static_cast<size_t>(height - 1 - row) * static_cast<size_t>(width);
    for (int col = 0; col < width; ++col) {
      for (int c = 0; c < channels; ++c) {
        img.pixels[(static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)) *
                       static_cast<size_t>(channels) + static_cast<size_t>(c)] =
            rgba[(src_row + static_cast<size_t>(col)) * 4 + static_cast<size_t>(c)];
      }
    }
  }
  return img;
}

}  // namespace sky
