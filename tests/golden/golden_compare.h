#pragma once
// Golden files and their comparison, through OpenImageIO.
//  - The radiance is stored as ZIP-compressed half EXR, scaled by a power of two (attribute
//    "sky:scale") so that the largest value lands near 2^15: the deep-twilight sky (1e-9) stays in
//    half's normal range, 29 binades below the brightest value. A fresh render is rounded through
//    the same half at the same scale before comparing, so an unchanged render compares equal bit
//    for bit.
//  - compareToGolden applies the case's tolerance with ImageBufAlgo::compare's rule (a value is
//    over a threshold when both its absolute and its relative difference are); on failure
//    writeFailureArtifacts writes the difference image, a heat map of the relative difference
//    and golden | new | heat side by side.
#include <string>

#include "golden_set.h"
#include "sky/image.h"

namespace sky::golden {

struct GoldenImage {
  Image radiance;     // as stored: the half values divided by the scale
  double scale = 1;   // 2^k
};

// Writes `radiance` (and `tonemapped` as 8-bit PNG) as a golden pair; returns what it stored.
GoldenImage writeGolden(const std::string& exr_path, const std::string& png_path, const Image& radiance,
                        const Image& tonemapped);
GoldenImage readGolden(const std::string& exr_path);
// `radiance` rounded through half at `scale`, as a golden at that scale would hold it.
Image roundedLikeGolden(const Image& radiance, double scale);

struct Comparison {
  size_t pixels = 0, above_threshold = 0, above_hard_max = 0;  // pixels with any channel above
  double max_relative = 0;
  int worst_x = 0, worst_y = 0;
  double rmse_relative = 0;  // sqrt(sum (a - b)^2 / sum b^2)
  bool pass = false;
};

Comparison compareToGolden(const Image& fresh, const GoldenImage& golden, const Tolerance& t);

// golden, fresh and their difference under `dir`: <name>.diff.exr, <name>.heat.png (log10 of the
// relative difference from 1e-6 to 1e-1, inferno), <name>.side_by_side.png. Returns the paths.
std::string writeFailureArtifacts(const std::string& dir, const std::string& name, const Image& fresh_tonemapped,
                                  const std::string& golden_png, const Image& fresh, const GoldenImage& golden);

}  // namespace sky::golden
