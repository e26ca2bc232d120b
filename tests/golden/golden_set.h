#pragma once
// The golden set (tests/golden/golden.json): the named scenes, how each is rendered (size,
// frames, a host composite or not), its tolerance with the reason, and what the CPU reference
// can say about it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sky/scene.h"

namespace sky::golden {

// A pixel counts above the threshold when a channel has |a - b| > floor x max|golden| and
// |a - b| / ((|a| + |b|) / 2) > threshold; a case fails when more than `fraction` of its pixels
// are above it, or any is above hard_max.
struct Tolerance {
  double threshold = 2e-3, fraction = 2e-3, hard_max = 2e-2, floor = 1e-6;
  std::string reason;
};

struct GoldenCase {
  std::string name;
  Scene scene;  // width and height from the set
  int frames = 1;
  bool host_composite = false;
  std::string reference;  // sky | sky_single | clouds_single | clouds_full | none
  std::string why_no_reference, covers;
  Tolerance tolerance;
  // The bound its reference error must meet for a golden to be accepted: metric -> maximum, and
  // the reason.
  nlohmann::json accept = nlohmann::json::object();
  // Perturbations the mutation test does not expect this case to flag: name -> the measured
  // reason (the sensitivity search still reports them).
  nlohmann::json mutations_not_flagged = nlohmann::json::object();
};

struct GoldenSet {
  std::string dir;  // tests/golden
  int width = 0, height = 0;
  std::vector<GoldenCase> cases;
  const GoldenCase& find(const std::string& name) const;  // std::invalid_argument naming the choices
};

GoldenSet loadGoldenSet(const std::string& dir);

// Where a case's golden files are: <dir>/images/<backend>/<name>.exr and .png.
std::string goldenPath(const GoldenSet& set, const std::string& backend, const std::string& name,
                       const std::string& extension);

}  // namespace sky::golden
