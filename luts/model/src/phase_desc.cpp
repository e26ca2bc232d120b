#include "sky/model/atmosphere.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sky::model {

JendersieDeonFit jendersieDeonFit(double d) {
  // Jendersie & d'Eon 2023, eqs. (7)-(10) for 5 <= d <= 50 um, eqs. (19)-(22) for
  // 1.5 <= d < 5 um, eqs. (15)-(18) for 0.1 < d < 1.5 um (also used at d = 0.1 exactly).
  JendersieDeonFit f;
  if (d >= 5) {
    f.g_hg = std::exp(-0.0990567 / (d - 1.67154));
    f.g_d = std::exp(-2.20679 / (d + 3.91029) - 0.428934);
    f.alpha = std::exp(3.62489 - 8.29288 / (d + 5.52825));
    f.w_d = std::exp(-0.599085 / (d - 0.641583) - 0.665888);
  } else if (d >= 1.5) {
    const double ld = std::log(d);
    const double lld = std::log(ld);
    f.g_hg = 0.0604931 * lld + 0.940256;
    f.g_d = 0.500411 - 0.081287 / (-2 * ld + std::tan(ld) + 1.27551);
    f.alpha = 7.30354 * ld + 6.31675;
    f.w_d = 0.026914 * (ld - std::cos(5.68947 * (lld - 0.0292149))) + 0.376475;
  } else {
    const double ld = std::log(d);
    const double a = (ld - 0.238604) * (ld + 1.00667);
    const double b = 0.507522 - 0.15677 * ld;
    const double c = 1.19692 * std::cos(a / b) + 1.37932 * ld + 0.0625835;
    f.g_hg = 0.862 - 0.143 * ld * ld;
    f.g_d = 0.379685 * std::cos(c) + 0.344213;
    f.alpha = 250;
    f.w_d = 0.146209 * std::cos(3.38707 * ld + 2.11193) + 0.316072 + 0.0778917 * ld;
  }
  return f;
}

void validatePhase(const PhaseFunction& p) {
  auto open_unit = [](double x) { return x > -1 && x < 1; };  // false for NaN too
  switch (p.kind) {
    case PhaseFunction::Kind::Uniform:
    case PhaseFunction::Kind::Rayleigh:
      return;
    case PhaseFunction::Kind::HenyeyGreenstein:
    case PhaseFunction::Kind::CornetteShanks:
      if (!open_unit(p.g))
        throw std::invalid_argument(phaseName(p.kind) + ": g must be in (-1, 1), got " +
                                    std::to_string(p.g));
      return;
    case PhaseFunction::Kind::TwoLobeHG:
      if (!open_unit(p.g))
        throw std::invalid_argument("two-lobe HG: g must be in (-1, 1), got " +
                                    std::to_string(p.g));
      if (!open_unit(p.g_back))
        throw std::invalid_argument("two-lobe HG: g_back must be in (-1, 1), got " +
                                    std::to_string(p.g_back));
      if (!(p.weight >= 0 && p.weight <= 1))
        throw std::invalid_argument("two-lobe HG: weight must be in [0, 1], got " +
                                    std::to_string(p.weight));
      return;
    case PhaseFunction::Kind::JendersieDeon:
      if (!(p.diameter_um >= 0.1 && p.diameter_um <= 50))
        throw std::invalid_argument("Jendersie-d'Eon: diameter_um must be in [0.1, 50], got " +
                                    std::to_string(p.diameter_um));
      return;
  }
  throw std::invalid_argument("phase: unknown kind");
}

std::string phaseName(PhaseFunction::Kind k) {
  switch (k) {
    case PhaseFunction::Kind::Uniform: return "uniform";
    case PhaseFunction::Kind::Rayleigh: return "rayleigh";
    case PhaseFunction::Kind::HenyeyGreenstein: return "henyey-greenstein";
    case PhaseFunction::Kind::CornetteShanks: return "cornette-shanks";
    case PhaseFunction::Kind::TwoLobeHG: return "two-lobe-hg";
    case PhaseFunction::Kind::JendersieDeon: return "jendersie-deon";
  }
  return "unknown";
}

}  // namespace sky::model
