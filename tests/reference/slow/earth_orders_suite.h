#pragma once
// A parameterized suite that solves the earth preset's orders (all orders, default grid) once for
// all its cases, since one precompute takes minutes: the orders-vs-path-tracer comparisons.
#include <gtest/gtest.h>

#include <memory>

#include "sky/model/atmosphere_file.h"
#include "reference/scattering_orders.h"

namespace sky::ref {

template <class Case>
class EarthOrdersSuite : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    atm_ = std::make_unique<Atmosphere>(loadPreset("earth", {680, 550, 440}));
    OrdersOptions o;
    o.progress = true;
    solver_ = std::make_unique<ScatteringOrdersSolver>(*atm_, o);
  }
  static void TearDownTestSuite() {
    solver_.reset();
    atm_.reset();
  }
  inline static std::unique_ptr<Atmosphere> atm_;
  inline static std::unique_ptr<ScatteringOrdersSolver> solver_;
};

}  // namespace sky::ref
