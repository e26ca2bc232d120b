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
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sky/model/atmosphere.h"
#include "sky/model/resources.h"

namespace sky::model {

// Loads the preset <name> (luts/atmospheres/<name>.json, compiled in: sky/model/resources.h;
// "earth", "clear-sky-2016", "hazy-earth", "mars") sampled at the given wavelengths (nm).
Atmosphere loadPreset(const std::string& name, const std::vector<double>& wavelengths_nm);
Atmosphere loadAtmosphereFile(const std::string& path, const std::vector<double>& wavelengths_nm);
Atmosphere atmosphereFromJson(const nlohmann::json& j, const std::vector<double>& wavelengths_nm);
// Writes the atmosphere with every spectrum resolved to inline "values" at its wavelengths, so
// atmosphereFromJson(atmosphereToJson(a), a.wavelengths_nm) reproduces `a`.
nlohmann::json atmosphereToJson(const Atmosphere& a);


// Throws std::invalid_argument naming the field and its allowed range.
void validateAtmosphere(const Atmosphere& a);
void validateWavelengths(const std::vector<double>& wavelengths_nm);

}  // namespace sky::model
