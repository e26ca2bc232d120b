// The LUT bakes' plumbing, without the orders precompute: the EXR file round trip (channels come
// back in the order asked for, although EXR stores them sorted by name) and the SH projection of
// the multiple-scattering bake (with order 1 only: a sun at the zenith gives an axially symmetric
// field, so every m > 0 coefficient vanishes -- to the azimuth rule's accuracy: Gauss-Legendre on
// [0, pi] integrates cos(m phi) to 8e-7 of c_0 at 6 nodes (1.4e-3 at 4); the top row sees no sky
// above it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "sky/model/atmosphere_file.h"
#include "reference/lut_file.h"
#include "reference/multiple_scattering_lut.h"

namespace sky::ref {
namespace {

TEST(LutFile, RoundTripsEveryChannelInTheWritersOrder) {
  LutImage lut{3, 2, 3, {}};
  for (int i = 0; i < 18; ++i) lut.values.push_back(1e-12 * (i + 1) * std::pow(10.0, i % 7));
  const std::vector<std::string> names = wavelengthChannelNames({680, 550, 440});
  EXPECT_EQ(names[0], "680nm");
  const std::string path = (std::filesystem::temp_directory_path() / ("lut_file_test_" + std::to_string(::getpid()) + ".exr")).string();
  writeLutExr(path, lut, names, {{"lut", "test"}});
  const LutImage back = readLutExr(path, names);
  std::filesystem::remove(path);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_EQ(back.channels, 3);
  for (size_t i = 0; i < lut.values.size(); ++i) EXPECT_NEAR(back.values[i], lut.values[i], 1e-7 * lut.values[i]) << i;
  EXPECT_THROW(readLutExr(path, names), std::runtime_error);  // removed
  EXPECT_THROW(writeLutExr(path, lut, {"a"}), std::runtime_error);  // one name per channel
}

TEST(MultipleScatteringBake, ZenithSunGivesAnAxiallySymmetricField) {
  const Atmosphere atm = loadPreset("earth", {680, 550, 440});
  OrdersOptions one;
  one.max_orders = 1;
  const ScatteringOrdersSolver solver(atm, one);
  const int n = 4;
  const LutImage c = bakeMultipleScatteringLut(solver, n, {4, 6});
  ASSERT_EQ(c.channels, kShCoefficients * 3);
  for (int y = 0; y < n; ++y) {
    const int x = n - 1;  // mu_s = 1
    for (int w = 0; w < 3; ++w) {
      const double c0 = c.at(x, y, w);
      ASSERT_GT(c0, 0.0) << "row " << y;
      for (int k : {2, 4, 5, 7, 8, 9}) EXPECT_LT(std::abs(c.at(x, y, k * 3 + w)), 1e-5 * c0) << "row " << y << " k " << k;
    }
  }
  // At the top (last row) nothing arrives from above: the field lives in the lower hemisphere, so
  // c_1 (the z-dipole, Y10 ~ cos theta) is negative.
  for (int x = 0; x < n; ++x)
    for (int w = 0; w < 3; ++w) {
      if (c.at(x, n - 1, w) > 1e-12) {
        EXPECT_LT(c.at(x, n - 1, 1 * 3 + w), 0.0) << "column " << x;
      }
    }
}

}  // namespace
}  // namespace sky::ref
