#include "cloud_image_file.h"

#include <stdexcept>

namespace sky::ref {

void writeCloudImageExr(const std::string& path, const CloudImage& img, const LutAttributes& attributes) {
  const size_t nw = img.wavelengths_nm.size();
  if (nw != 3) throw std::runtime_error(path + ": a cloud image EXR holds exactly three wavelengths");
  LutImage out;
  out.width = img.width;
  out.height = img.height;
  out.channels = 8;
  const size_t pixels = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
  out.values.assign(pixels * 8, 0.0);
  for (size_t p = 0; p < pixels; ++p) {
    for (size_t w = 0; w < 3; ++w) {
      out.values[p * 8 + w] = img.radiance[p * nw + w];
      out.values[p * 8 + 4 + w] = img.radiance_se[p * nw + w];
    }
    out.values[p * 8 + 3] = img.transmittance[p];
    out.values[p * 8 + 7] = img.transmittance_se.empty() ? 0.0 : img.transmittance_se[p];
  }
  LutAttributes attrs = attributes;
  attrs.emplace_back("image_rows", "scanline 0 = top image row (pixel centres, GPU capture order)");
  writeLutExr(path, out, cloudImageChannels(), attrs);
}

CloudImage readCloudImageExr(const std::string& path) {
  const LutImage in = readLutExr(path, cloudImageChannels());
  CloudImage img;
  img.width = in.width;
  img.height = in.height;
  const size_t pixels = static_cast<size_t>(in.width) * static_cast<size_t>(in.height);
  img.radiance.resize(pixels * 3);
  img.radiance_se.resize(pixels * 3);
  img.transmittance.resize(pixels);
  img.transmittance_se.resize(pixels);
  for (size_t p = 0; p < pixels; ++p) {
    for (size_t w = 0; w < 3; ++w) {
      img.radiance[p * 3 + w] = in.values[p * 8 + w];
      img.radiance_se[p * 3 + w] = in.values[p * 8 + 4 + w];
    }
    img.transmittance[p] = in.values[p * 8 + 3];
    img.transmittance_se[p] = in.values[p * 8 + 7];
  }
  return img;
}

}  // namespace sky::ref
