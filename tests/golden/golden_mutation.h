#pragma once
// Perturbations of one physical input at a time, to prove the golden comparison can fail: the
// Rayleigh scattering coefficient scaled by 1 + a, the clouds' extinction by 1 + a, the sun's
// zenith moved by a degrees, and one permutation define flipped (SKY_MS_DIRECTIONAL: the
// multiple-scattering model swapped).
#include <optional>
#include <string>
#include <vector>

#include "golden_set.h"
#include "sky/model/atmosphere.h"

namespace sky::golden {

enum class Perturbation { Rayleigh, CloudExtinction, SunZenith, DefineFlip };

struct PerturbationInfo {
  Perturbation kind;
  const char* name;
  double test_amount;      // what the mutation test applies
  double lo, hi;           // the sensitivity search's range of amounts
};
const std::vector<PerturbationInfo>& perturbations();

// The case with one input perturbed by `amount`, and (Rayleigh) the perturbed atmosphere; empty
// when the perturbation does not apply to the case (no clouds, no Rayleigh component, brute force).
struct Perturbed {
  GoldenCase c;
  std::optional<model::Atmosphere> atmosphere;
};
std::optional<Perturbed> perturb(const GoldenCase& c, Perturbation p, double amount);

}  // namespace sky::golden
