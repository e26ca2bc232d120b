#pragma once
// Atmospheres as files: a JSON format, the named presets (luts/atmospheres/<name>.json), and the
// validation every Atmosphere passes before an estimator sees it.
//
// Format (every field in SI units; see luts/atmospheres/earth.json for a complete example):
//   { "name": "...", "source": "where the numbers come from",
//     "bottom_radius_m": 6360e3, "top_radius_m": 6420e3, "sun_angular_radius_rad": 0.004675,
//     "solar_irradiance": SPECTRUM, "ground_albedo": SPECTRUM,
//     "components": [ { "name": "...",
//         "sigma_s": SPECTRUM, "sigma_a": SPECTRUM, "sigma_e": SPECTRUM,   (defaults 0)
//         or "extinction": SPECTRUM, "single_scattering_albedo": SPECTRUM,
//         "density": { "type": "exponential", "scale_height_m": 8000 }
//                  | { "type": "constant" }
//                  | { "type": "layers", "altitude_m": [..], "density": [..] }   (0 outside)
//                  | { "type": "grid", "nx":.., "ny":.., "nz":.., "lo_m": [x,y,z],
//                      "hi_m": [x,y,z], "values": [..] },
//         "phase": { "type": "uniform" | "rayleigh" | "henyey-greenstein" | "cornette-shanks"
//                    | "two-lobe-hg" | "jendersie-deon", "g":.., "g_back":.., "weight":..,
//                    "diameter_um":.. } } ] }
//   SPECTRUM is a number (constant) or an object with exactly one of
//     "constant": v
//     "power_law": { "at_reference": v, "reference_nm": l0, "exponent": e }   v (l / l0)^e
//     "table": { "name": "bruneton2017", "column": "...", "hold_nm": [lo, hi] (optional) }
//     "values": { "wavelengths_nm": [..], "values": [..] }   (inline table, linear)
//   and an optional "scale" multiplier (e.g. an ozone number density times a cross-section).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sky/model/atmosphere.h"
#include "sky/model/resources.h"

namespace sky::model {

// A closed interval [lo, hi] of allowed values.
struct Bounds {
  double lo, hi;
};

// The physical limits every atmosphere passes (validateAtmosphere), before any GPU or solver
// work. Each spans every real planet and star with margin, and keeps every intermediate the GPU
// computes in float (max 3.4e38, smallest normal 1.2e-38) finite: tests/gl/atmosphere_limits_test.cpp
// renders atmospheres made of the smallest and the largest accepted values with every sky method
// and checks every pixel finite and non-negative.
namespace limits {
// Ground radius, m: 1 km (the reference's toy geometries) to 1e8 m (1.4 Jupiter radii). The GPU
// forms r^2 mu^2 and (r - R)(r + R) with r <= R_top + 1e8 m (the highest camera): <= 5e16.
inline constexpr Bounds kBottomRadiusM{1e3, 1e8};
// Thickness top_radius_m - bottom_radius_m, m: 100 m to 1e7 m (Earth 60 km, Mars 80 km, Titan's
// haze 600 km). Chords through the shell stay <= 2 sqrt(R_top^2 - R^2) <= 2.2e8 m.
inline constexpr Bounds kThicknessM{100, 1e7};
// Sun angular radius, rad: 1e-5 (the Sun from 470 AU) to 0.5 (a star filling 57 degrees). The
// disc's radiance E / (pi alpha^2) stays <= 1e3 / 3.1e-10 = 3.2e12.
inline constexpr Bounds kSunAngularRadiusRad{1e-5, 0.5};
// Solar irradiance, W m^-2 nm^-1: 0 to 1e3 (the Sun gives 2.0 at Earth, 14 at Mercury's
// perihelion). Radiances stay <= E p_max = 1e3 x 1.6e7 sr^-1 before extinction.
inline constexpr Bounds kSolarIrradiance{0, 1e3};
// Scattering and absorption coefficients at density 1, m^-1: 0 to 1 (Earth's Rayleigh 3.3e-5 at
// 440 nm, the densest fog 0.1). With densities <= 100 and chords <= 2.2e8 m the optical depth
// stays <= 2.2e10 in float: exp(-tau) underflows to 0, never to NaN (0 x inf).
inline constexpr Bounds kCoefficientPerM{0, 1};
// Emission, W m^-3 sr^-1 nm^-1 (the reference only: the GPU path takes 0).
inline constexpr Bounds kEmission{0, 1e3};
// Layer and grid densities (multiply the coefficients): 0 to 100.
inline constexpr Bounds kDensity{0, 100};
// Exponential scale height, m: 1 m to 1e7 m. exp(-h / H) with h / H <= 1e7 in float; H >= 1
// keeps h / H from 0 / 0 at the ground.
inline constexpr Bounds kScaleHeightM{1, 1e7};
// Layer breakpoint altitudes above the ground, m (the ozone tent: 10, 25, 40 km).
inline constexpr Bounds kLayerAltitudeM{-1e7, 1e7};
// Phase asymmetry g (HG, Cornette-Shanks, both lobes of two-lobe HG): |g| <= 0.9999, where the
// HG peak (1 + g) / (4 pi (1 - g)^2) is 1.6e7 sr^-1 and (1 - g)^2 = 1e-8 is still a normal float.
inline constexpr Bounds kAsymmetry{-0.9999, 0.9999};
// Jendersie-d'Eon droplet diameter, um: the published fit's domain.
inline constexpr Bounds kDropletDiameterUm{0.1, 50};
// Wavelengths (of spectra, tables and --wavelengths), nm.
inline constexpr Bounds kWavelengthNm{1, 1e6};
// Power-law exponent e of v (l / l0)^e (Rayleigh -4, Angstrom -alpha with alpha in [0, 3]).
inline constexpr Bounds kPowerLawExponent{-20, 20};
// Grid box corners in the planet-centred frame, m.
inline constexpr Bounds kGridCornerM{-1e9, 1e9};
inline constexpr int kMaxGridSide = 1024;         // nx, ny, nz
inline constexpr size_t kMaxComponents = 16;      // the GPU path takes 4
inline constexpr size_t kMaxLayers = 64;          // breakpoints of a layers profile (the GPU takes 4)
inline constexpr size_t kMaxTableSamples = 4096;  // inline tables and --wavelengths
}  // namespace limits

// Loads the preset <name> (luts/atmospheres/<name>.json, compiled in: sky/model/resources.h;
// "earth", "clear-sky-2016", "hazy-earth", "mars") sampled at the given wavelengths (nm).
Atmosphere loadPreset(const std::string& name, const std::vector<double>& wavelengths_nm);
// Reads the file (sky/model: at most 16 MiB, a regular file) and parses it; every error is a
// std::invalid_argument of one line naming the file and the JSON path of the value, its value
// and the allowed range or type (components[1].sigma_s must be in [0, 1] m^-1 (got 5 at 550 nm)).
Atmosphere loadAtmosphereFile(const std::string& path, const std::vector<double>& wavelengths_nm);
// The same from JSON text; `origin` names it in messages ("" for none).
Atmosphere atmosphereFromJsonText(const std::string& text, const std::vector<double>& wavelengths_nm,
                                  const std::string& origin);
Atmosphere atmosphereFromJson(const nlohmann::json& j, const std::vector<double>& wavelengths_nm);
// Writes the atmosphere with every spectrum resolved to inline "values" at its wavelengths, so
// atmosphereFromJson(atmosphereToJson(a), a.wavelengths_nm) reproduces `a`.
nlohmann::json atmosphereToJson(const Atmosphere& a);

// Throws std::invalid_argument naming the field, its value and the allowed range (limits above).
void validateAtmosphere(const Atmosphere& a);
void validateWavelengths(const std::vector<double>& wavelengths_nm);

}  // namespace sky::model
