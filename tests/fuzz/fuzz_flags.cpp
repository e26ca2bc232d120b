// libFuzzer harness: the tools' flag parser (luts/tools/cli) with the real flag tables of
// sky-render and of each sky-ref subcommand. The input's first byte picks the table, the rest is
// split at NUL bytes into arguments. A parse either succeeds (then every value reads back, and
// sky-render's flags make a scene that validates) or throws std::invalid_argument of one line;
// anything else is a finding. Nothing is read or written: --scene is not loaded and the outputs
// are not checked on disk (that is checkOutputs(), tested by the CLI tests).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "fuzz_check.h"
#if SKY_FUZZ_RENDER_FLAGS
#include "render_flags.h"
#endif

namespace {

std::unique_ptr<sky::cli::Flags> table(uint8_t which) {
  using namespace sky::ref::tools;
  switch (which % 6) {
#if SKY_FUZZ_RENDER_FLAGS
    case 0: {
      auto f = std::make_unique<sky::cli::Flags>("sky-render", sky::render::kUsage, sky::render::kDescription);
      sky::render::declareFlags(*f);
      return f;
    }
#endif
    case 1: return makeRadianceFlags();
    case 2: return makeIrradianceFlags();
    case 3: return makeSlabFlags();
    case 4: return makeLutFlags();
    default: return makeImageFlags();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::vector<std::string> args{"tool"};
  std::string current;
  for (size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty()) args.push_back(current);
  // --help prints the help and stops: not a finding, and no output wanted.
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") return 0;
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::unique_ptr<sky::cli::Flags> flags = table(data[0]);
  try {
    if (!flags->parse(static_cast<int>(args.size()), argv.data())) return 0;
#if SKY_FUZZ_RENDER_FLAGS
    if (data[0] % 6 == 0 && !flags->has("--scene")) sky::render::sceneFromFlags(*flags);
#endif
  } catch (const std::invalid_argument& e) {
    sky::fuzz::checkMessage(e.what(), std::string(reinterpret_cast<const char*>(data), size));
  }
  return 0;
}
