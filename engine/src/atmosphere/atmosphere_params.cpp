#include "atmosphere/atmosphere_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "atmosphere/phase_moments.h"
#include "sky/model/atmosphere_file.h"

namespace sky {
namespace {

void copy3(contract::vec4& dst, const std::vector<double>& src, const std::string& what) {
  if (src.size() != 3) throw std::invalid_argument(what + " must have 3 channel values");
  for (size_t c = 0; c < 3; ++c) dst[c] = static_cast<float>(src[c]);
  dst[3] = 0.0f;
}

int phaseKind(const model::PhaseFunction& p, const std::string& where) {
  using K = model::PhaseFunction::Kind;
  switch (p.kind) {
    case K::Uniform: return contract::PHASE_UNIFORM;
    case K::Rayleigh: return contract::PHASE_RAYLEIGH;
    case K::HenyeyGreenstein: return contract::PHASE_HG;
    case K::CornetteShanks: return contract::PHASE_CORNETTE_SHANKS;
    case K::TwoLobeHG: return contract::PHASE_TWO_LOBE_HG;
    case K::JendersieDeon: break;
  }
  throw std::invalid_argument(where + ".phase: the GPU atmosphere supports uniform, rayleigh, hg, "
                              "cornette-shanks and two-lobe-hg");
}

// The directional model's Mie table takes the scattering component with the most forward-peaked
// phase, the largest |lambda_1 / lambda_0| > 0 (the mean cosine): a phase that degree-3 SH cannot carry
// through the planet's shadow (shaders/atmosphere/ms_directions.glsl). Rayleigh and uniform
// phases (lambda_1 = 0) are exact in SH; an atmosphere without another keeps no table.
int mieTableComponent(const contract::AtmosphereBlock& g) {
  int best = -1;
  float best_g = 0.0f;
  for (int i = 0; i < g.component_count; ++i) {
    const contract::MediumComponent& c = g.components[i];
    const bool scatters = c.sigma_s[0] > 0.0f || c.sigma_s[1] > 0.0f || c.sigma_s[2] > 0.0f;
    const float mean_cosine = std::fabs(c.phase_moments[1] / c.phase_moments[0]);
    if (scatters && mean_cosine > best_g) {
      best = i;
      best_g = mean_cosine;
    }
  }
  return best;
}

}  // namespace

contract::AtmosphereBlock toAtmosphereBlock(const model::Atmosphere& a) {
  contract::AtmosphereBlock g{};
  if (a.components.size() > 4) {
    throw std::invalid_argument("atmosphere.components: the GPU path holds at most 4 (got " +
                                std::to_string(a.components.size()) + ")");
  }
  copy3(g.solar_irradiance, a.solar_irradiance, "atmosphere.solar_irradiance");
  copy3(g.ground_albedo, a.ground_albedo, "atmosphere.ground_albedo");
  g.bottom_radius = static_cast<float>(a.bottom_radius_m);
  g.top_radius = static_cast<float>(a.top_radius_m);
  g.sun_angular_radius = static_cast<float>(a.sun_angular_radius_rad);
  g.component_count = static_cast<int>(a.components.size());
  for (size_t i = 0; i < a.components.size(); ++i) {
    const model::Component& c = a.components[i];
    const std::string where = "atmosphere.components[" + std::to_string(i) + "] (" + c.name + ")";
    contract::MediumComponent& o = g.components[i];
    copy3(o.sigma_s, c.sigma_s, where + ".sigma_s");
    copy3(o.sigma_a, c.sigma_a, where + ".sigma_a");
    for (double e : c.sigma_e) {
      if (e != 0.0) throw std::invalid_argument(where + ".sigma_e: emission is not on the GPU path; must be 0");
    }
    o.phase[0] = static_cast<float>(c.phase.g);
    o.phase[1] = static_cast<float>(c.phase.g_back);
    o.phase[2] = static_cast<float>(c.phase.weight);
    o.kind[1] = phaseKind(c.phase, where);
    const std::array<double, 4> moments = phaseLegendreMoments(c.phase);
    for (size_t l = 0; l < 4; ++l) o.phase_moments[l] = static_cast<float>(moments[l]);
    using PK = model::DensityProfile::Kind;
    switch (c.density.kind) {
      case PK::Constant: o.kind[0] = contract::PROFILE_CONSTANT; break;
      case PK::Exponential:
        o.kind[0] = contract::PROFILE_EXPONENTIAL;
        o.profile[0] = static_cast<float>(c.density.scale_height_m);
        break;
      case PK::Layers: {
        const auto& alt = c.density.layer_altitude_m;
        const auto& rho = c.density.layer_density;
        if (alt.size() < 2 || alt.size() > 4 || rho.size() != alt.size()) {
          throw std::invalid_argument(where + ".density.layers: the GPU path takes 2 to 4 breakpoints");
        }
        o.kind[0] = contract::PROFILE_LAYERS;
        o.kind[2] = static_cast<int>(alt.size());
        for (size_t k = 0; k < 4; ++k) {
          const size_t j = k < alt.size() ? k : alt.size() - 1;
          o.layer_altitude[k] = static_cast<float>(alt[j]);
          o.layer_density[k] = static_cast<float>(rho[j]);
        }
        break;
      }
      case PK::Grid:
        throw std::invalid_argument(where + ".density: 3D grids are cloud media, not atmosphere layers, "
                                    "on the GPU path");
    }
  }
  // Quadratures split rays where a layer profile has a kink (optical_depth.glsl).
  std::vector<double> kinks;
  for (const model::Component& c : a.components) {
    if (c.density.kind != model::DensityProfile::Kind::Layers) continue;
    kinks.insert(kinks.end(), c.density.layer_altitude_m.begin(), c.density.layer_altitude_m.end());
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  if (kinks.size() > 8) throw std::invalid_argument("atmosphere: the GPU path takes at most 8 distinct layer breakpoints");
  g.kink_count = static_cast<int>(kinks.size());
  for (size_t i = 0; i < kinks.size(); ++i) g.kink_altitude[i / 4][i % 4] = static_cast<float>(kinks[i]);
  g.mie_table_component = mieTableComponent(g);
  return g;
}

model::Atmosphere loadChannelAtmosphere(const std::string& preset, const std::string& file) {
  const std::vector<double> wl(kChannelWavelengthsNm.begin(), kChannelWavelengthsNm.end());
  return file.empty() ? model::loadPreset(preset, wl) : model::loadAtmosphereFile(file, wl);
}

}  // namespace sky
