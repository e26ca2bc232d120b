#pragma once
// Cloud reference images as float EXR (lut_file.h underneath, so written atomically): channels
// R, G, B = L_c at the image's three wavelengths (W m^-2 sr^-1 nm^-1), A = T_c, and se.R, se.G,
// se.B, se.A their error estimates (mode full: standard errors; mode single: the quadrature's
// step-halving estimates, se.A included; full: se.A = 0). Scanline 0 is the top image row.
#include <string>

#include "cloud_image.h"
#include "lut_file.h"

namespace sky::ref {

inline const std::vector<std::string>& cloudImageChannels() {
  static const std::vector<std::string> names{"R", "G", "B", "A", "se.R", "se.G", "se.B", "se.A"};
  return names;
}

// Requires three wavelengths. Throws std::runtime_error naming the path on failure.
void writeCloudImageExr(const std::string& path, const CloudImage& image, const LutAttributes& attributes = {});
// Reads radiance, radiance_se and transmittance back (wavelengths_nm stays empty: the file's
// channels are R, G, B; stats and timings are not stored).
CloudImage readCloudImageExr(const std::string& path);

}  // namespace sky::ref
