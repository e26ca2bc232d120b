#pragma once
// The physical tables in luts/data (sky/model/resources.h), parsed once and kept with their source lines, and linear
// interpolation of a tabulated spectrum onto any wavelength list. A wavelength outside a table's
// range is an error (std::invalid_argument naming the field and the allowed range), never a
// silent extrapolation.
#include <string>
#include <vector>

namespace sky::model {

// One tabulated function of wavelength: values[i] at wavelengths_nm[i] (strictly increasing).
struct SampledSpectrum {
  std::string table;   // "bruneton2017", "astm_g173", "clear_sky_2016", "cie1931"
  std::string column;  // e.g. "ozone_cross_section_m2"
  std::vector<double> wavelengths_nm, values;
};

// Parsed tables (cached, thread-safe). Table and column names:
//   bruneton2017:   solar_irradiance_W_m2_nm, ozone_cross_section_m2, rayleigh_sca_sea_level_per_m,
//                   mie_sca_per_m, mie_ext_per_m, ozone_abs_ext_at_peak_per_m   (360..830, 10 nm)
//   astm_g173:      etr, global_tilt, direct_circumsolar                           (280..4000 nm)
//   clear_sky_2016: solar_W_m2_nm (40 bins from 360 nm, value at each bin start, 11.75 nm step),
//                   penndorf_rayleigh_0C_per_m (360..830, 10 nm), grass_albedo (360..800, 10 nm)
//   cie1931:        xbar, ybar, zbar                                               (360..830, 5 nm)
const SampledSpectrum& tabulatedSpectrum(const std::string& table, const std::string& column);
std::vector<std::string> tableNames();
std::vector<std::string> tableColumns(const std::string& table);
// The '#' header lines of the table's file (its source), joined with '\n'.
const std::string& tableSource(const std::string& table);

// Linear interpolation of `s` at each wavelength. Wavelengths in [hold_lo_nm, front) or
// (back, hold_hi_nm] take the end value (some sources define their spectra that way, e.g.
// clear-sky-models holds the grass albedo constant above 800 nm); the hold range defaults to the
// table's own range. Outside it: std::invalid_argument "<what>: wavelength X nm is outside ... ".
std::vector<double> interpolateSpectrum(const SampledSpectrum& s,
                                        const std::vector<double>& wavelengths_nm,
                                        const std::string& what, double hold_lo_nm = 0,
                                        double hold_hi_nm = 0);
// Plain linear interpolation of (x, y) at one point, x strictly increasing, xq inside [x0, xn].
double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq);

}  // namespace sky::model
