#pragma once
// Renders a golden case deterministically: a fresh renderer, the scene set once, `frames` frames
// (seeded noise, the reprojection's fixed sample sequence), the physical radiance and the
// tone-mapped image of the last. A host-composite case renders its scene's camera as a host
// View (reversed-Z infinite projection, a floating origin 35 km from the world's) over a
// procedural host target: colour varying across the image, depth of planes at 0.3-30 km in the
// lower three fifths (tests/golden/golden_render.cpp).
#include "golden_set.h"
#include "sky/image.h"
#include "sky/model/atmosphere.h"
#include "sky/renderer.h"

namespace sky::golden {

struct GoldenFrame {
  Image radiance;    // RGB, W m^-2 sr^-1 nm^-1
  Image tonemapped;  // RGB in [0, 1], sRGB-encoded
  Image cloud_layer;  // L_c, T_c (clouds.enabled), else empty
};

// `atmosphere`, when given, replaces the scene's (a perturbed copy, for the mutation tests).
GoldenFrame renderGolden(Context& context, const GoldenCase& c, const model::Atmosphere* atmosphere = nullptr);

}  // namespace sky::golden
