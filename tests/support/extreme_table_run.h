#pragma once
// The GPU side of the extreme table (extreme_table.h): each case rendered by the engine, every
// value checked finite and non-negative, and compared with its reference rows. Shared by
// tests/gl/extreme_table_test.cpp and `sky-bench --extremes` (tests/bench/extremes_bench.cpp);
// it links the engine and the reference, so it lives with the tests, never in the engine.
#include <string>
#include <vector>

#include "extreme_table.h"
#include "sky/renderer.h"

namespace sky::test {

// The case's atmosphere as the engine takes it: a preset name, or a JSON file written for the
// variants (in the temporary folder, removed by the destructor).
class ExtremeAtmosphere {
 public:
  explicit ExtremeAtmosphere(const std::string& key);
  ~ExtremeAtmosphere();
  ExtremeAtmosphere(const ExtremeAtmosphere&) = delete;
  ExtremeAtmosphere& operator=(const ExtremeAtmosphere&) = delete;
  const AtmosphereDesc& desc() const { return desc_; }
  // A message of the engine with the temporary file's path replaced by the case's key.
  std::string withoutPath(const std::string& message) const;

 private:
  AtmosphereDesc desc_;
  std::string key_;
};

// The scene of a case: equirect at width x height, or (Horizon / Zenith) a perspective image
// of kPointViewFovDeg looking at `heading_deg` from the sun, pitch 0 or 90.
Scene extremeScene(const ExtremeTableCase& c, const AtmosphereDesc& atmosphere, int width, int height,
                   double heading_deg);

struct ExtremeOutcome {
  std::string refused;  // the engine's message when it refuses the case (nothing else is measured)
  size_t values = 0, non_finite = 0, negative = 0;  // every value of every image of the case
  // Relative error |L - L_ref| / L_ref of the values whose reference exceeds 1e-4 of the case's
  // largest reference value (below that, deep in the planet's shadow, the relative error says
  // nothing); a non-finite or negative GPU value counts as an infinite error.
  ExtremeErrorStats err;
  double ref_max = 0, gpu_max = 0;  // the largest compared-view radiance of each, any channel
};

// Renders the case: equirect kExtremesW x kExtremesH (the first half of the columns compared),
// or one kPointViewSize^2 perspective image per view (the centre pixel compared).
ExtremeOutcome runExtremeCase(Renderer& renderer, const ExtremeTableCase& c,
                              const std::vector<std::vector<double>>& reference);

}  // namespace sky::test
