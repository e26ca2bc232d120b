#include "golden_mutation.h"

#include "sky/model/atmosphere_file.h"
#include "sky/model/units.h"

namespace sky::golden {

const std::vector<PerturbationInfo>& perturbations() {
  static const std::vector<PerturbationInfo> p{
      {Perturbation::Rayleigh, "rayleigh_scattering", 0.01, 1e-5, 0.1},
      {Perturbation::CloudExtinction, "cloud_extinction", 0.02, 1e-5, 0.2},
      {Perturbation::SunZenith, "sun_zenith_deg", 0.2, 1e-5, 2.0},
      {Perturbation::DefineFlip, "SKY_MS_DIRECTIONAL_flipped", 1.0, 1.0, 1.0},
  };
  return p;
}

std::optional<Perturbed> perturb(const GoldenCase& c, Perturbation p, double amount) {
  Perturbed out{c, std::nullopt};
  Scene& s = out.c.scene;
  switch (p) {
    case Perturbation::Rayleigh: {
      model::Atmosphere atm =
          s.atmosphere.file.empty() ? model::loadPreset(s.atmosphere.preset, model::channelWavelengths())
                                    : model::loadAtmosphereFile(s.atmosphere.file, model::channelWavelengths());
      bool found = false;
      for (model::Component& comp : atm.components) {
        if (comp.phase.kind != model::PhaseFunction::Kind::Rayleigh) continue;
        for (double& v : comp.sigma_s) v *= 1.0 + amount;
        found = true;
      }
      if (!found) return std::nullopt;
      out.atmosphere = std::move(atm);
      return out;
    }
    case Perturbation::CloudExtinction:
      if (!s.clouds.enabled) return std::nullopt;
      s.clouds.extinction_per_m *= 1.0 + amount;
      return out;
    case Perturbation::SunZenith:
      s.sun.zenith_deg += amount;
      return out;
    case Perturbation::DefineFlip:
      if (s.sky.method == SkyMethod::BruteForce) return std::nullopt;
      s.sky.multiple_scattering = s.sky.multiple_scattering == MultipleScatteringModel::Directional
                                      ? MultipleScatteringModel::Hillaire
                                      : MultipleScatteringModel::Directional;
      return out;
  }
  return std::nullopt;
}

}  // namespace sky::golden
