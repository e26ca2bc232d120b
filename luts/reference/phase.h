#pragma once
// Phase functions p(cos theta) of the CPU reference, normalised: integral over the sphere = 1
// (units sr^-1). theta is the scattering angle between the propagation directions of the
// incident and scattered light, so forward scattering is cos theta = 1. Each kind can be
// evaluated, sampled and asked for its pdf (equal to the value: the sampling is exact).
// Stable for |g| up to 0.9999 and for cos theta slightly outside [-1,1] from rounding.
#include <string>

#include "sky/model/atmosphere.h"

namespace sky::ref {

// The description (kind and parameters), its validation and the Jendersie-d'Eon fit belong to
// the model layer; evaluating and sampling it is the reference's own.
using model::JendersieDeonFit;
using model::jendersieDeonFit;
using model::PhaseFunction;
using model::phaseName;
using model::validatePhase;

double evalPhase(const PhaseFunction& p, double cos_theta);
// Samples cos theta with density evalPhase * 2 pi (the azimuth is uniform) from u1 in [0,1);
// u2 in [0,1) picks a lobe where the function is a mixture.
double samplePhaseCos(const PhaseFunction& p, double u1, double u2);
double phasePdf(const PhaseFunction& p, double cos_theta);  // = evalPhase

// Draine's phase function (alpha = 0: HG; alpha = 1: Cornette-Shanks), normalised.
double evalDraine(double g, double alpha, double cos_theta);
// Exact inverse-CDF sample of Draine's function from u in [0,1).
double sampleDraineCos(double g, double alpha, double u);

}  // namespace sky::ref
