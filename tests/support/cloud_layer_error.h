#pragma once
// The error of a GPU cloud layer (Renderer::readCloudLayer: L_c rgb, T_c) against a reference
// image of the same scene (cloud_reference_cache.h), over the pixels where the cloud is visible
// (reference T_c <= 0.95: at least 5% of the view is cloud), optionally only over rays rising at
// least `min_elevation_deg` (grazing rays cross tens of km of layer). A GPU layer of another size
// (clouds.quality.resolution_scale < 1) is read at the pixel nearest each reference pixel.
#include <algorithm>
#include <cmath>

#include "reference/cloud_scene.h"
#include "sky/image.h"
#include "sky/scene.h"

namespace sky::test {

struct CloudLayerError {
  double rmse_rel = 0;       // sqrt(sum (L_gpu - L_ref)^2 / sum L_ref^2) over cloudy pixels x channels
  double ref_noise_rel = 0;  // sqrt(sum SE^2 / sum L_ref^2): the reference's own share
  double t_rmse = 0;         // RMSE of T_c over the same pixels (absolute)
  double mean_signed = 0;    // sum (L_gpu - L_ref) / sum L_ref over the same pixels
  int cloudy = 0;
};

inline CloudLayerError cloudLayerError(const Image& gpu, const ref::CloudImage& ref, const Scene& scene,
                                       double min_elevation_deg = -90) {
  CloudLayerError e;
  const ref::CloudCamera cam = ref::cloudCameraFromScene(scene);
  const ref::CloudSun sun = ref::cloudSunFromScene(scene);
  const double min_z = std::sin(min_elevation_deg * 3.14159265358979323846 / 180.0);
  double num = 0, den = 0, se2 = 0, diff = 0, sum = 0, t2 = 0;
  for (int j = 0; j < ref.height; ++j) {
    for (int i = 0; i < ref.width; ++i) {
      const double T_ref = ref.transmittance[static_cast<size_t>(j) * ref.width + i];
      if (T_ref > 0.95) continue;
      if (min_elevation_deg > -90 && ref::cloudPixelDirection(cam, sun, i, j).z < min_z) continue;
      ++e.cloudy;
      const int gi = std::min(i * gpu.width / ref.width, gpu.width - 1);
      const int gj = std::min(j * gpu.height / ref.height, gpu.height - 1);
      const double dT = gpu.at(gi, gj, 3) - T_ref;
      t2 += dT * dT;
      for (int c = 0; c < 3; ++c) {
        const size_t k = (static_cast<size_t>(j) * ref.width + i) * 3 + c;
        const double d = gpu.at(gi, gj, c) - ref.radiance[k];
        num += d * d;
        diff += d;
        sum += ref.radiance[k];
        den += ref.radiance[k] * ref.radiance[k];
        se2 += ref.radiance_se[k] * ref.radiance_se[k];
      }
    }
  }
  if (e.cloudy == 0 || den <= 0) return e;
  e.rmse_rel = std::sqrt(num / den);
  e.ref_noise_rel = std::sqrt(se2 / den);
  e.t_rmse = std::sqrt(t2 / e.cloudy);
  e.mean_signed = diff / std::max(sum, 1e-30);
  return e;
}

}  // namespace sky::test
