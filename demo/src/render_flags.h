#pragma once
// sky-render's flags (declared on the tools' shared parser, luts/tools/cli/cli_flags.h) and the
// scene they describe: the --scene file (or the defaults) with every flag given laid over it.
// GL-free, so the flag fuzzer (tests/fuzz) runs the same table.
#include "cli_flags.h"
#include "sky/scene.h"

namespace sky::render {

extern const char* const kUsage;
extern const char* const kDescription;

void declareFlags(sky::cli::Flags& flags);
// The scene: loadSceneFile(--scene) or the defaults, then the flags. Throws
// std::invalid_argument (a UsageError for flags) naming the flag or the file and field.
sky::Scene sceneFromFlags(const sky::cli::Flags& flags);

}  // namespace sky::render
