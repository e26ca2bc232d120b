// Fast agreement case of the two independent estimators: scattering orders (deterministic) and
// the unbiased path tracer, at orders 1..2 (the grid's L_1, its exact phase integral and the
// query-side lookup are all exercised; all orders and the spread of cases are in slow/).
// Agreement: |orders - pathtrace| <= 3 sigma_pt and <= 0.5% of the path tracer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sky/model/atmosphere_file.h"
#include "reference/path_tracer.h"
#include "reference/scattering_orders.h"

namespace sky::ref {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(OrdersVsPathTrace, EarthNoonishOrdersOneAndTwo) {
  const Atmosphere a = loadPreset("earth", {680, 550, 440});
  const ViewQuery q{0, 30 * kDeg, 60 * kDeg, 90 * kDeg};
  OrdersOptions oo;
  oo.max_orders = 2;
  // Daytime: 32 sun-angle nodes suffice (the default 64 are for twilight; measured difference
  // at this query 0.012-0.013%), which halves the test's cost.
  oo.grid.n_mu_s = 32;
  const SkyRadiance orders = ScatteringOrdersSolver(a, oo).radiance(q);
  PathTraceOptions po;
  po.samples = 150000;
  po.seed = 7;
  po.max_orders = 2;
  const RadianceEstimate pt = pathTraceRadiance(a, q, po);
  for (size_t w = 0; w < 3; ++w) {
    const double diff = orders.radiance[w] - pt.radiance[w];
    RecordProperty("diff_percent_" + std::to_string(static_cast<int>(a.wavelengths_nm[w])),
                   std::to_string(100 * diff / pt.radiance[w]));
    EXPECT_LE(std::abs(diff), 3 * pt.std_error[w]) << a.wavelengths_nm[w] << " nm";
    EXPECT_LE(std::abs(diff), 5e-3 * pt.radiance[w]) << a.wavelengths_nm[w] << " nm";
    EXPECT_LT(pt.std_error[w], 1.5e-3 * pt.radiance[w]);  // the comparison has teeth
    EXPECT_NEAR(orders.transmittance[w], pt.transmittance[w], 1e-3 * pt.transmittance[w]);
  }
}

}  // namespace
}  // namespace sky::ref
