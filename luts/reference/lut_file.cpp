#include "lut_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "sky/model/output_file.h"

namespace sky::ref {

void writeLutExr(const std::string& path, const LutImage& lut, const std::vector<std::string>& channel_names,
                 const LutAttributes& attributes) {
  if (lut.width <= 0 || lut.height <= 0 || lut.channels <= 0 ||
      lut.values.size() != static_cast<size_t>(lut.width) * lut.height * lut.channels)
    throw std::runtime_error(path + ": LUT has an inconsistent size");
  if (channel_names.size() != static_cast<size_t>(lut.channels))
    throw std::runtime_error(path + ": one channel name per LUT channel is needed");
  // A locked temporary beside the target (sky/model/output_file.h), renamed into place.
  model::OutputFile file("", path);
  auto out = OIIO::ImageOutput::create("exr");
  if (!out) throw std::runtime_error(path + ": no EXR writer");
  OIIO::ImageSpec spec(lut.width, lut.height, lut.channels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = channel_names;
  spec.attribute("compression", "zip");
  spec.attribute("sky:row_order", "scanline y = texel row y, v = (y + 0.5) / height (GL readback order)");
  for (const auto& [key, value] : attributes) spec.attribute("sky:" + key, value);
  errno = 0;
  if (!out->open(file.tempPath(), spec)) {
    (void)out->geterror();  // OpenImageIO's text stays out of the message
    throw std::invalid_argument(path + ": cannot open for writing (" + std::strerror(errno ? errno : EIO) + ")");
  }
  const std::vector<float> pixels(lut.values.begin(), lut.values.end());
  if (!(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close())) {
    (void)out->geterror();
    throw std::invalid_argument(path + ": write failed (" + std::strerror(errno ? errno : EIO) + ")");
  }
  file.commit();
}

LutImage readLutExr(const std::string& path, const std::vector<std::string>& channel_names) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot open (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<int> source;
  for (const std::string& name : channel_names) {
    const int c = spec.channelindex(name);
    if (c < 0) throw std::runtime_error(path + ": no channel named " + name);
    source.push_back(c);
  }
  const size_t texels = static_cast<size_t>(spec.width) * spec.height, nc = static_cast<size_t>(spec.nchannels);
  std::vector<float> pixels(texels * nc);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw std::runtime_error(path + ": read failed (" + in->geterror() + ")");
  in->close();
  LutImage lut{spec.width, spec.height, static_cast<int>(source.size()), std::vector<double>(texels * source.size())};
  for (size_t t = 0; t < texels; ++t)
    for (size_t c = 0; c < source.size(); ++c) lut.values[t * source.size() + c] = pixels[t * nc + source[c]];
  return lut;
}

std::vector<std::string> wavelengthChannelNames(const std::vector<double>& wavelengths_nm, const std::string& prefix) {
  std::vector<std::string> names;
  for (double wl : wavelengths_nm) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%gnm", prefix.c_str(), wl);
    names.emplace_back(buf);
  }
  return names;
}

}  // namespace sky::ref
