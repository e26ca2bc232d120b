#pragma once
// Every pass described once: its driver, its shader programs (per variant), the permutation
// defines the planner may set, and the resources it reads and writes. The planner copies a
// pass's description into the plan; the renderer calls the driver through it; the contract and
// GL-state tests compile every program of every variant and permutation from it.
#include <string>
#include <vector>

#include "sky/frame_plan.h"

namespace sky {

struct PassContext;

struct PassVariant {
  const char* name;   // "" when the pass has one
  const char* stage;  // "fragment" | "compute"
  std::vector<ShaderProgram> programs;
};

struct PassDefine {
  const char* name;
  std::vector<const char*> values;  // the first is the default
};

struct PassDesc {
  PassId id;
  const char* name;
  void (*run)(PassContext& ctx);
  std::vector<PassVariant> variants;
  std::vector<PassDefine> defines;
  std::vector<const char*> inputs, outputs;
  const PassVariant& variant(const std::string& name) const;  // throws std::logic_error if absent
};

const PassDesc& passDesc(PassId id);
const std::vector<PassDesc>& passTable();  // indexed by PassId

// A planned pass of `id` in variant `variant` with `defines` (every define the pass has must be
// given), the variant's programs and the permutation attached.
PlannedPass makePlannedPass(PassId id, const std::string& variant,
                            std::vector<std::pair<std::string, std::string>> defines, PassSchedule schedule,
                            std::string reason, long long samples_per_pixel, long long loop_iterations);

}  // namespace sky
