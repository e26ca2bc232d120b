#pragma once
// The participating medium of the CPU reference is the model layer's atmosphere description
// (sky/model/atmosphere.h); these names bring it into sky::ref, beside the reference's own query
// type.
#include "phase.h"
#include "sky/model/atmosphere.h"
#include "sky/model/atmosphere_file.h"

namespace sky::ref {

using model::Atmosphere;
using model::Component;
using model::DensityGrid;
using model::DensityProfile;
using model::Spectrum;
using model::Vec3;
using model::atmosphereFromJson;
using model::atmosphereToJson;
using model::loadAtmosphereFile;
using model::loadPreset;
using model::presetNames;
using model::validateAtmosphere;
using model::validateWavelengths;

// A radiance query in the reference's local frame: camera at `altitude_m` above the ground,
// +Z up, the sun in the x-z plane at azimuth 0; angles in radians.
struct ViewQuery {
  double altitude_m = 0;
  double sun_zenith = 0;
  double view_zenith = 0;
  double view_azimuth = 0;  // from the sun's azimuth, 0 = looking towards the sun
};

}  // namespace sky::ref
