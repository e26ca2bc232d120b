#include "common_flags.h"

#include <numbers>
#include <stdexcept>

#include "sky/model/atmosphere_file.h"
#include "sky/model/units.h"

namespace sky::ref::tools {

void addAtmosphereFlags(ArgParser& p) {
  p.addText("--preset", "NAME", "atmosphere preset: earth, clear-sky-2016, hazy-earth, mars", "earth");
  p.addText("--atmosphere", "FILE", "JSON atmosphere file (instead of --preset), see luts/atmospheres/");
  p.addNumbers("--wavelengths", "LIST", model::limits::kWavelengthNm,
               "comma-separated wavelengths in nm, within the tables' range", "680,550,440");
}

void addOrdersFlags(ArgParser& p) {
  p.addInteger("--orders", "N|all", 1, 1000, "scattering orders to include, N in [1, 1000], or all", "all", "all");
  p.addInteger("--threads", "N", 1, 256, "worker threads, [1, 256]", "all cores");
  p.addToggle("--quiet", "no progress lines on stderr");
}

double degrees(double deg) { return deg * std::numbers::pi / 180.0; }

Atmosphere atmosphereFromFlags(const ArgParser& p) {
  if (p.has("--preset") && p.has("--atmosphere"))
    throw UsageError("give either --preset or --atmosphere, not both");
  const auto wl = p.numbers("--wavelengths", model::channelWavelengths());
  try {
    if (p.has("--atmosphere")) return loadAtmosphereFile(p.text("--atmosphere"), wl);
    return loadPreset(p.text("--preset", "earth"), wl);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    // Range errors of spectra name the field; say which flag selects the wavelengths.
    if (what.find("wavelength") != std::string::npos && what.find("--") != 0)
      throw UsageError("--wavelengths: " + what);
    throw UsageError(what);
  }
}

int ordersFlag(const ArgParser& p) {
  return static_cast<int>(p.integer("--orders", -1));  // "all": -1
}

OrdersOptions ordersFromFlags(const ArgParser& p) {
  OrdersOptions o;
  o.max_orders = ordersFlag(p);
  o.threads = static_cast<int>(p.integer("--threads", 0));
  o.progress = !p.has("--quiet");
  return o;
}

}  // namespace sky::ref::tools
