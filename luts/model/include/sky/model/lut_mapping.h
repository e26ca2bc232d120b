#pragma once
// The LUT parameterizations of lut_mapping.glsl beside this header (and the SH basis of
// sh_basis.glsl) compiled as C++ in double, so
// the CPU bakes and the tests address exactly the texels the GPU passes write.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace sky::model::lut {

using Number = double;
using vec2 = glm::dvec2;
using std::abs;
using std::acos;
using std::asin;
using std::cos;
using std::sin;
using std::clamp;
using std::floor;
using std::max;
using std::min;
using std::sqrt;

#define LUT_FN inline
#include "lut_mapping.glsl"
#include "sh_basis.glsl"
#undef LUT_FN

}  // namespace sky::model::lut
