#pragma once
// Legendre moments of the atmosphere's phase functions, in closed form: the factor by which
// convolving with the phase scales a spherical harmonic of degree l (Funk-Hecke),
//   lambda_l = 2 pi int_{-1}^{1} p(t) P_l(t) dt.
// The engine's own computation; the reference integrates the same numerically, and a test
// compares the two.
#include <array>

#include "sky/model/atmosphere.h"

namespace sky {

// lambda_0..lambda_3. Throws std::invalid_argument for Jendersie-d'Eon, which the GPU
// atmosphere does not take.
std::array<double, 4> phaseLegendreMoments(const model::PhaseFunction& p);

}  // namespace sky
