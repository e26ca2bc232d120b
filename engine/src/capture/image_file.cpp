#include "sky/image.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "sky/model/output_file.h"

namespace sky {
namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

void writeImageFile(const std::string& path, const Image& image) {
  const std::string ext = extensionOf(path);
  if (ext != ".exr" && ext != ".png") {
    throw std::invalid_argument(path + ": output must end in .exr or .png");
  }
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    throw std::runtime_error(path + ": image has inconsistent size");
  }
  // A locked temporary beside the target (sky/model/output_file.h), renamed into place; its name
  // ends in the target's extension, from which OpenImageIO picks the format.
  model::OutputFile file("", path);
  auto out = OIIO::ImageOutput::create(file.tempPath());
  if (!out) throw std::runtime_error(path + ": no writer for this format");
  const bool is_exr = ext == ".exr";
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       is_exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (is_exr) spec.attribute("compression", "zip");
  if (!image.channel_names.empty()) {
    if (image.channel_names.size() != static_cast<size_t>(image.channels))
      throw std::runtime_error(path + ": one channel name per channel");
    spec.channelnames = image.channel_names;
  }
  errno = 0;
  if (!out->open(file.tempPath(), spec)) {
    (void)out->geterror();  // OpenImageIO's text stays out of the message
    throw std::invalid_argument(path + ": cannot open for writing (" + std::strerror(errno ? errno : EIO) + ")");
  }
  // For PNG OpenImageIO converts float [0,1] to 8-bit with rounding.
  const bool ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) && out->close();
  if (!ok) {
    (void)out->geterror();
    throw std::invalid_argument(path + ": write failed (" + std::strerror(errno ? errno : EIO) + ")");
  }
  file.commit();
}

Image readImageFile(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot open (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.channel_names = spec.channelnames;
  img.pixels.resize(static_cast<size_t>(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    throw std::runtime_error(path + ": read failed (" + in->geterror() + ")");
  }
  in->close();
  return img;
}

Image withDisplayColour(const Image& radiance, const glm::dmat3& m) {
  if (radiance.channels != 3 ||
      radiance.pixels.size() != static_cast<size_t>(radiance.width) * radiance.height * 3)
    throw std::runtime_error("withDisplayColour: needs a 3-channel radiance image");
  Image out;
  out.width = radiance.width;
  out.height = radiance.height;
  out.channels = 6;
  out.channel_names = {"R", "G", "B", "srgb.R", "srgb.G", "srgb.B"};
  const size_t n = static_cast<size_t>(radiance.width) * static_cast<size_t>(radiance.height);
  out.pixels.resize(n * 6);
  for (size_t p = 0; p < n; ++p) {
    const float* in = &radiance.pixels[p * 3];
    float* o = &out.pixels[p * 6];
    for (int c = 0; c < 3; ++c) o[c] = in[c];
    for (int r = 0; r < 3; ++r)
      o[3 + r] = static_cast<float>(m[0][r] * in[0] + m[1][r] * in[1] + m[2][r] * in[2]);  // glm: m[col][row]
  }
  return out;
}

}  // namespace sky
