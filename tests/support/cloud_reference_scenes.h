#pragma once
// The cloud scenes whose CPU reference images the GL tests and sky-bench compare against, defined
// once, so the ctest fixture reference.cache_fill renders each reference image once per build
// tree (cloud_reference_cache.h) and every reader finds it.
#include <string>
#include <vector>

#include "reference/cloud_image.h"
#include "sky/scene.h"

namespace sky::test {

// Broken cumulus seen from 200 m in the checked configuration of docs/clouds.md section 6:
// single scattering of the sun only (one octave, no ambient, no powder). The GPU quality is the
// caller's to set.
//  "high sun": sun zenith 45 deg, camera heading 30 deg (towards the sun's side: the forward
//    peak lights the edges), pitch 35 deg, fov 60 deg, so every ray rises at least ~4 deg and
//    crosses at most ~40 km of layer: the gated case;
//  "low sun": sun zenith 70 deg, heading 40, pitch 25, fov 80: rays down to the horizon, which
//    cross up to ~100 km of layer, and sun rays through up to 7 km of it: reported, not gated.
inline Scene singleScatteringCloudScene(int width, int height, bool low_sun = false) {
  Scene s;
  s.width = width;
  s.height = height;
  s.sun.zenith_deg = low_sun ? 70 : 45;
  s.sun.azimuth_deg = 0;
  s.camera.altitude_m = 200;
  s.camera.heading_deg = low_sun ? 40 : 30;
  s.camera.pitch_deg = low_sun ? 25 : 35;
  s.camera.fov_deg = low_sun ? 80 : 60;
  s.clouds.enabled = true;
  s.clouds.coverage = 0.4;
  s.clouds.ms_octaves = 1;
  s.clouds.ambient = false;
  s.clouds.powder = false;
  return s;
}

// The reference's single-scattering options for the gates: 20 m view sub-steps (one stratum
// each) and 40 m sun sub-steps; the detail noise's texels are 19 m, the base's 47 m. Measured
// on the 160x90 scene: the reference's own relative noise is printed by each test.
inline ref::CloudImageOptions singleScatteringReferenceOptions() {
  ref::CloudImageOptions o;
  o.mode = ref::CloudImageMode::Single;
  o.step_m = 20;
  o.sun_step_m = 40;
  o.seed = 1;
  return o;
}

struct CloudReferenceCase {
  std::string name;
  Scene scene;
  ref::CloudImageOptions options;
};

inline std::vector<CloudReferenceCase> allCloudReferenceCases() {
  return {{"clouds-single-160x90", singleScatteringCloudScene(160, 90), singleScatteringReferenceOptions()},
          {"clouds-single-low-sun-160x90", singleScatteringCloudScene(160, 90, true), singleScatteringReferenceOptions()}};
}

}  // namespace sky::test
