#pragma once
// CPU-side images and their files. Rows are top to bottom.
#include <string>
#include <vector>

namespace sky {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // row-major, interleaved channels
  float at(int x, int y, int c) const {
    return pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                      static_cast<size_t>(channels) + static_cast<size_t>(c)];
  }
};

// Writes .exr as 32-bit float (linear, as given) or .png as 8-bit (values in [0,1], already
// display-encoded). The file appears complete or not at all: written to a temporary name in the
// same directory, then renamed. Throws std::runtime_error naming the path on failure.
void writeImageFile(const std::string& path, const Image& image);
Image readImageFile(const std::string& path);  // float pixels, any format OpenImageIO reads

}  // namespace sky
