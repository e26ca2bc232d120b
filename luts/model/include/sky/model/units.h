#pragma once
// Units and the channel wavelengths, written once. SI everywhere: metres, radians in code;
// degrees only in flags and scene files.
#include <array>
#include <numbers>
#include <vector>

namespace sky::model {

inline constexpr double kDegree = std::numbers::pi / 180.0;  // radians per degree

// The engine's three radiance channels: channel c holds spectral radiance in W m^-2 sr^-1 nm^-1
// at kChannelWavelengthsNm[c] (red, green, blue).
inline constexpr std::array<double, 3> kChannelWavelengthsNm{680.0, 550.0, 440.0};
inline std::vector<double> channelWavelengths() { return {kChannelWavelengthsNm.begin(), kChannelWavelengthsNm.end()}; }

}  // namespace sky::model
