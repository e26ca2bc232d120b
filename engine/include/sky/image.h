#pragma once
// CPU-side images and their files. Rows are top to bottom.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sky {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // row-major, interleaved channels
  // Names of the channels in files (EXR); empty: the format's defaults (R, G, B, A, ...).
  std::vector<std::string> channel_names;
  float at(int x, int y, int c) const {
    return pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                      static_cast<size_t>(channels) + static_cast<size_t>(c)];
  }
};

// Writes .exr as 32-bit float (linear, as given) or .png as 8-bit (values in [0,1], already
// display-encoded). The file appears complete or not at all, and only a regular file is replaced
// (sky/model/output_file.h: a locked temporary in the same directory, renamed). A path that
// cannot be written (a directory, device, symlink, read-only file, missing directory, a full
// disk) throws std::invalid_argument naming the path; an inconsistent image std::runtime_error.
void writeImageFile(const std::string& path, const Image& image);
Image readImageFile(const std::string& path);  // float pixels, any format OpenImageIO reads

// A radiance image (RGB = W m^-2 sr^-1 nm^-1 at 680, 550, 440 nm) with the colour the tone
// mapping displays appended: channels R, G, B (the radiance, unchanged) and srgb.R, srgb.G,
// srgb.B = radiance_to_srgb applied per pixel: linear sRGB (IEC 61966-2-1 primaries, D65 white,
// no transfer curve) scaled so that Y is luminance in cd m^-2, before the exposure and the tone
// curve (the PNG is sRGB-encode(ACES(exposure * srgb))). Pass the frame's conversion,
// Renderer::radianceToLinearSrgb() (or radianceToLinearSrgb(sun zenith, camera altitude), sky/lighting.h).
Image withDisplayColour(const Image& radiance, const glm::dmat3& radiance_to_srgb);

}  // namespace sky
