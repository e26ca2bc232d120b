#pragma once
// Phase functions p(cos theta) of the CPU reference, normalised: integral over the sphere = 1
// (units sr^-1). theta is the scattering angle between the propagation directions of the
// incident and scattered light, so forward scattering is cos theta = 1. Each kind can be
// evaluated, sampled and asked for its pdf (equal to the value: the sampling is exact).
// Stable for |g| up to 0.9999 and for cos theta slightly outside [-1,1] from rounding.
#include <string>

namespace sky::ref {

struct PhaseFunction {
  enum class Kind { Uniform, Rayleigh, HenyeyGreenstein, CornetteShanks, TwoLobeHG, JendersieDeon };
  Kind kind = Kind::Uniform;
  double g = 0;          // HG, Cornette-Shanks: asymmetry; TwoLobeHG: forward lobe g
  double g_back = 0;     // TwoLobeHG: second (usually backward) lobe
  double weight = 1;     // TwoLobeHG: weight of the forward lobe, (1 - weight) of the second
  double diameter_um = 0;  // JendersieDeon: water droplet diameter (valid 0.1..50 um)
};

double evalPhase(const PhaseFunction& p, double cos_theta);
// Samples cos theta with density evalPhase * 2 pi (the azimuth is uniform) from u1 in [0,1);
// u2 in [0,1) picks a lobe where the function is a mixture.
double samplePhaseCos(const PhaseFunction& p, double u1, double u2);
double phasePdf(const PhaseFunction& p, double cos_theta);  // = evalPhase
// Throws std::invalid_argument naming the field and its range (e.g. "g must be in (-1, 1)").
void validatePhase(const PhaseFunction& p);
std::string phaseName(PhaseFunction::Kind k);

// Jendersie & d'Eon 2023, "An Approximate Mie Scattering Function for Fog and Cloud Rendering":
// p = (1 - w_d) HG(g_hg) + w_d Draine(g_d, alpha), with Draine's function
// p_D = 1/(4 pi) (1 - g^2)/(1 + g^2 - 2 g mu)^{3/2} (1 + alpha mu^2)/(1 + alpha (1 + 2 g^2)/3).
// The four parameters are the paper's published fits in the droplet diameter d (um).
struct JendersieDeonFit {
  double g_hg = 0, g_d = 0, alpha = 0, w_d = 0;
};
JendersieDeonFit jendersieDeonFit(double diameter_um);
// Draine's phase function (alpha = 0: HG; alpha = 1: Cornette-Shanks), normalised.
double evalDraine(double g, double alpha, double cos_theta);
// Exact inverse-CDF sample of Draine's function from u in [0,1).
double sampleDraineCos(double g, double alpha, double u);

}  // namespace sky::ref
