#pragma once
// sky-bench --extremes: the extreme table (tests/support/extreme_table.h) as the section
// "Extreme cases" of docs/atmosphere.md, in Markdown on stdout: per case its error against the
// converged all-orders reference, whether every value is finite and non-negative on EGL and on
// OSMesa, and its cost.
//
// Each backend runs in a child process of its own (one GL backend per process, as in ctest),
// one after the other, after the parent computed (or read from the cache) the reference.
// Error: the case's images as the test renders them (tests/gl/extreme_table_test.cpp), EGL's
// numbers (OSMesa's are compared and any difference is noted).
// Cost: the case's scene at kExtremeTimeW x kExtremeTimeH (its own projection and camera), the
// median over N frames of the engine's per-pass wall time after glFinish (PassTime::cpu_ms),
// every LUT rebuilt each frame (Renderer::invalidateLuts): all passes, and the passes that run
// after a sun or camera move (per-view LUTs + per-pixel passes), on EGL.
#include <string>

namespace sky::bench {

inline constexpr int kExtremeTimeW = 256, kExtremeTimeH = 128;

struct ExtremesBenchOptions {
  int frames = 3;
  std::string command;  // the command line, printed with the table
  bool cached_reference_only = false;  // skip the atmospheres whose reference is not cached
};

// Returns the number of problems: cases with a non-finite or negative value on either backend,
// failed children, GL errors (0: all well). A refused case is an outcome, not a problem.
int runExtremesBench(const ExtremesBenchOptions& options);

}  // namespace sky::bench
