#pragma once
// The GPU atmosphere block (shaders/contract/atmosphere_block.glsl), filled from the model's
// atmosphere description sampled at the channel wavelengths (sky/model/units.h: 680, 550, 440 nm).
#include <string>

#include "contract/contract.h"
#include "sky/model/atmosphere.h"
#include "sky/model/units.h"

namespace sky {

using model::kChannelWavelengthsNm;



// Throws std::invalid_argument when the atmosphere cannot be represented on the GPU (more than
// 4 components, a 3D grid profile, more than 4 layer breakpoints, a phase kind the shader lacks),
// naming the component and field.
contract::AtmosphereBlock toAtmosphereBlock(const model::Atmosphere& atmosphere);

// The atmosphere of a scene: a preset name or a JSON file, at the channel wavelengths.
model::Atmosphere loadChannelAtmosphere(const std::string& preset, const std::string& file);

}  // namespace sky
