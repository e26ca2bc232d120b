// The extreme table (tests/support/extreme_table.h; issue 11 part 4), on the backend of this
// process (ctest runs it on EGL and on OSMesa): every case renders finite and non-negative
// values, a case the atmosphere's validation refuses is refused by the engine and by the
// reference alike with a message naming the field, and every gated case stays within its gate
// (its error measured against the converged all-orders reference by `sky-bench --extremes`,
// + 25%). Cases not gated say why in the table (the reference is 0, or the case is refused).
//
// Default suite: every case's finiteness; the earth cases' error (their reference is one solver
// precompute, made by the reference.cache_fill fixture). Slow: the error of the gated cases of
// the other atmospheres (one solver precompute each, minutes on 2 cores, then cached).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "extreme_table_run.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

class ExtremeTableTest : public GlTest {};

void expectWithinGate(const ExtremeTableCase& c, const ExtremeOutcome& o) {
  ASSERT_GT(o.err.count, 0u) << c.name << ": no value compared (reference max " << o.ref_max << ")";
  EXPECT_LE(o.err.median, c.gate.median) << c.name;
  EXPECT_LE(o.err.p95, c.gate.p95) << c.name;
  EXPECT_LE(o.err.max, c.gate.max) << c.name;
}

void print(const ExtremeTableCase& c, const ExtremeOutcome& o, bool with_reference) {
  if (!o.refused.empty()) {
    std::printf("%-48s refused: %s\n", c.name.c_str(), o.refused.c_str());
  } else if (!with_reference) {
    std::printf("%-48s %zu values checked (error: the slow test)\n", c.name.c_str(), o.values);
  } else if (o.err.count == 0) {
    std::printf("%-48s %zu values checked; none compared (reference max %.3g, GPU max %.3g)\n",
                c.name.c_str(), o.values, o.ref_max, o.gpu_max);
  } else {
    std::printf("%-48s %zu values checked; error median %.4g%% p95 %.4g%% max %.4g%% of %zu%s\n",
                c.name.c_str(), o.values, 100 * o.err.median, 100 * o.err.p95, 100 * o.err.max, o.err.count,
                c.not_gated.empty() ? "" : " (not gated)");
  }
}

// Runs the table; the reference only for the atmospheres in `gated_atmospheres` (the others
// are checked for finiteness alone).
void runTable(const std::vector<std::string>& gated_atmospheres, bool finite_for_the_rest) {
  const std::vector<ExtremeTableCase>& table = extremeTable();
  const ExtremeReference ref = extremeTableReference(table, gated_atmospheres);
  Renderer renderer(glContext());
  for (size_t k = 0; k < table.size(); ++k) {
    const ExtremeTableCase& c = table[k];
    const bool with_reference = std::find(gated_atmospheres.begin(), gated_atmospheres.end(), c.atmosphere) !=
                                gated_atmospheres.end();
    if (!with_reference && !finite_for_the_rest) continue;
    SCOPED_TRACE(c.name);
    const ExtremeOutcome o = runExtremeCase(renderer, c, with_reference ? ref.radiance[k] : std::vector<std::vector<double>>{});
    print(c, o, with_reference);
    // Refused by the model's validation exactly when refused by the engine, naming the field.
    ASSERT_EQ(o.refused.empty(), ref.refusals[k].empty()) << "engine: '" << o.refused << "', model: '"
                                                          << ref.refusals[k] << "'";
    if (!o.refused.empty()) {
      EXPECT_NE(o.refused.find("top_radius_m"), std::string::npos) << o.refused;
      EXPECT_NE(ref.refusals[k].find("top_radius_m"), std::string::npos) << ref.refusals[k];
      continue;
    }
    EXPECT_GT(o.values, 0u);
    EXPECT_EQ(o.non_finite, 0u) << "of " << o.values << " values";
    EXPECT_EQ(o.negative, 0u) << "of " << o.values << " values";
    if (with_reference && c.not_gated.empty()) {
      EXPECT_TRUE(ref.unreferenced[k].empty()) << "a gated case without a reference: " << ref.unreferenced[k];
      expectWithinGate(c, o);
    }
  }
}

TEST_F(ExtremeTableTest, EveryCaseFiniteOrRefusedAndTheEarthCasesWithinTheirGates) {
  runTable({"earth"}, true);
}

TEST_F(ExtremeTableTest, SlowTheOtherAtmospheresWithinTheirGates) {
  // The atmospheres other than earth with a gated case (the reference serves only the gates).
  std::vector<std::string> others;
  for (const ExtremeTableCase& c : extremeTable()) {
    if (c.atmosphere != "earth" && c.not_gated.empty() &&
        std::find(others.begin(), others.end(), c.atmosphere) == others.end()) {
      others.push_back(c.atmosphere);
    }
  }
  ASSERT_FALSE(others.empty());
  runTable(others, false);
}

}  // namespace
}  // namespace sky::test
