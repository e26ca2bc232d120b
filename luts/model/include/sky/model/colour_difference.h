#pragma once
// Perceptual colour difference: CIE XYZ -> CIELAB relative to a white, and CIEDE2000
// (CIE 142-2001; the formulas and test data of Sharma, Wu and Dalal 2005, "The CIEDE2000
// color-difference formula", Color Res. Appl. 30(1)).
#include "sky/model/color.h"

namespace sky::model {

struct Lab {
  double l = 0, a = 0, b = 0;
};

// CIELAB of `c` relative to the white `white` (its X, Y, Z in the same units):
//   L* = 116 f(Y/Yn) - 16, a* = 500 (f(X/Xn) - f(Y/Yn)), b* = 200 (f(Y/Yn) - f(Z/Zn)),
//   f(t) = t^(1/3) for t > (6/29)^3, else t / (3 (6/29)^2) + 4/29.
Lab xyzToLab(const Xyz& c, const Xyz& white);
// The white of luminance `y` with the chromaticity of CIE D65 (x = 0.31271, y = 0.32902), the
// white point of sRGB.
Xyz d65White(double y);
// CIEDE2000 colour difference with the parametric factors kL = kC = kH = 1.
double ciede2000(const Lab& reference, const Lab& sample);

}  // namespace sky::model
