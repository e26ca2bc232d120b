#pragma once
// From the engine's three channel samples of spectral radiance (680, 550, 440 nm) to colour.
// Radiance is linear in the samples only if the spectrum is (a reconstruction); colour is a 3x3
// matrix of the samples either way:
//   XYZ = M L,  L = (L680, L550, L440) in W m^-2 sr^-1 nm^-1, XYZ in cd m^-2 (Y = luminance).
// Two matrices:
//   piecewise linear: the spectrum taken as the linear interpolation of the three samples,
//     constant beyond them, integrated against CIE 1931 over 360-830 nm;
//   fitted: to the colour reference (tests/data/sky_colour_reference.csv, written by `sky-ref
//     colour`: the all-orders reference at 48 wavelengths converted through CIE 1931), so that
//     M L matches the full spectrum's colour on sky spectra, by least squares in XYZ or by
//     CIEDE2000 itself; the engine's is fitted to CIEDE2000 per sun zenith angle and camera
//     altitude (ChannelMatrixTable).
// The reference table, its fit and its evaluation (median / p95 / max of the luminance error and
// of CIEDE2000) live here so that the engine, the tests and the docs use one definition.
#include <array>
#include <string>
#include <vector>

#include "sky/model/color.h"

namespace sky::model {

struct ChannelMatrix {
  double m[3][3] = {};  // m[row][col]: row X, Y, Z; col channel 680, 550, 440 nm
};

Xyz applyChannelMatrix(const ChannelMatrix& m, const std::array<double, 3>& channels);
// The piecewise-linear reconstruction's matrix (on the CIE table's 5 nm grid).
ChannelMatrix piecewiseLinearChannelToXyz();

// One row of the colour reference: a view (kind "sky": its radiance; kind "white": a white
// Lambertian horizontal surface at the camera, (E_direct + E_diffuse) / pi) with the XYZ of its
// 48-wavelength spectrum and that spectrum's samples at the channel wavelengths.
struct ColourSample {
  std::string set;   // "fit" or "eval" (disjoint sun angles and directions), "spot" (single views)
  std::string kind;  // "sky" or "white"
  double altitude_m = 0, sun_zenith_deg = 0, view_zenith_deg = 0, view_azimuth_deg = 0;
  Xyz xyz;
  std::array<double, 3> channels{};  // L680, L550, L440
};

// Parses the CSV that `sky-ref colour` writes (tests/data/sky_colour_reference.csv);
// std::runtime_error naming `what` and the line.
std::vector<ColourSample> parseColourReference(const std::string& text, const std::string& what);

// Least squares M minimising sum_i |M L_i - XYZ_i|^2 / Y_i^2 over the samples (each row of M
// alone: 3x3 normal equations): relative error, so the dark twilight sky counts as much as noon.
ChannelMatrix fitChannelToXyz(const std::vector<ColourSample>& samples);
// The p-norm of the CIEDE2000 errors, (mean_i dE_i^p)^(1/p), of converting `samples` with m,
// CIELAB relative to each scene's exposure white among the samples themselves (the brightest sky
// view of that sun zenith and camera altitude; see conversionError).
double ciede2000Norm(const ChannelMatrix& m, const std::vector<ColourSample>& samples, double p);
// The M minimising ciede2000Norm(M, samples, p), by Nelder-Mead from the least-squares matrix
// (fitChannelToXyz). Least squares in relative XYZ weighs a view's luminance and chromaticity
// as it weighs X, Y, Z; CIELAB weighs chromaticity more and dark views' luminance less, so the
// matrix that is best in CIEDE2000 is a different one (p 2: the RMS colour difference).
ChannelMatrix fitChannelToCiede2000(const std::vector<ColourSample>& samples, double p);
// The samples of `all` in set "fit" of kind "sky": what the engine's matrix is fitted to.
std::vector<ColourSample> fitSamples(const std::vector<ColourSample>& all);
// The engine's conversion depends on the scene: one matrix per sun zenith angle (at the camera)
// and camera altitude of the fit set (the sky's spectra at noon and in twilight, and from the
// ground and from 10 km, need different matrices), bilinear in the sun zenith and the altitude
// between the fitted values and held beyond the first and the last of each (sun 15-98 deg,
// camera 0-50 km; the eval set measures sun 0-96 from 0, 1 and 10 km, the altitude set from 4
// and 30 km).
struct ChannelMatrixTable {
  std::vector<double> altitude_m;      // strictly ascending, at least one
  std::vector<double> sun_zenith_deg;  // strictly ascending, at least one
  std::vector<ChannelMatrix> matrix;   // altitude-major: matrix[a * sun_zenith_deg.size() + s]
  const ChannelMatrix& at(size_t altitude, size_t sun) const { return matrix[altitude * sun_zenith_deg.size() + sun]; }
};
// How each matrix is fitted: least squares in relative XYZ (fitChannelToXyz) or the CIEDE2000
// norm (fitChannelToCiede2000 with p = kEngineCiede2000Norm: the engine's).
enum class ColourFitObjective { kRelativeXyzLeastSquares, kCiede2000 };
constexpr double kEngineCiede2000Norm = 2.0;
// One fit per sun zenith and camera altitude of `fit` (the fit set's "sky" views, fitSamples),
// which must hold every sun zenith at every altitude; per_altitude false pools the altitudes
// (one matrix per sun zenith, a table of one altitude, 0 m, held at all).
ChannelMatrixTable fitChannelMatrixTable(const std::vector<ColourSample>& fit, ColourFitObjective objective,
                                         bool per_altitude);
// Bilinear in the sun zenith (deg, at the camera) and the camera altitude (m), held beyond the
// table's ends; NaN takes the first entry.
ChannelMatrix channelMatrixAt(const ChannelMatrixTable& m, double sun_zenith_deg, double altitude_m);
// The matrix file: '#' comment lines (`header`, each line prefixed), then
// "altitude,sun_zenith,row,L680,L550,L440" and per altitude and sun zenith (both ascending,
// altitude-major, every pair present) the rows X, Y, Z at 17 significant digits (round-trips a
// double exactly). Parse errors name `what` and the line.
std::string formatChannelMatrixTable(const ChannelMatrixTable& m, const std::string& header);
ChannelMatrixTable parseChannelMatrixTable(const std::string& text, const std::string& what);
// The engine's conversion: the compiled-in luts/data/sky_colour_matrix.csv, which `sky-ref
// colour --matrix` writes from fitChannelMatrixTable(fitSamples(reference), kCiede2000, true)
// (parsed once; a test refits it from tests/data/sky_colour_reference.csv and compares).
const ChannelMatrixTable& engineChannelToXyz();

// Error of a conversion on a set of samples. CIELAB is taken relative to the scene's exposure
// white: per scene (sun zenith, camera altitude), the D65-chromaticity white whose Y is the
// largest reference Y among that scene's sky views in the set (the brightest sky pixel, which
// the exposure maps near white). Luminance error (Y_conv - Y_ref) / Y_ref per view.
struct Quantiles {
  double median = 0, p95 = 0, max = 0;
};
struct ConversionError {
  size_t count = 0;
  Quantiles luminance;  // of |relative error|
  double luminance_mean = 0;  // signed
  Quantiles ciede2000;
};
// One view against a given white luminance (D65 chromaticity).
struct ViewError {
  double luminance = 0;  // signed relative
  double ciede2000 = 0;
};
ViewError viewError(const ChannelMatrix& m, const ColourSample& s, double white_y);
ConversionError conversionError(const ChannelMatrix& m, const std::vector<ColourSample>& samples);
// Each sample converted with the matrix of its own sun zenith and camera altitude (as the engine
// converts its frame).
ConversionError conversionError(const ChannelMatrixTable& m, const std::vector<ColourSample>& samples);
// Median / p95 / max of values (p95: the nearest-rank 95th percentile).
Quantiles quantiles(std::vector<double> values);

}  // namespace sky::model
