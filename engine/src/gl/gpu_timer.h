#pragma once
// Per-pass timing of a frame, by the pass's position in the plan (no names per frame):
//  synchronous: glFinish before and after each pass, so the wall time (cpu_ms) covers the pass's
//    execution, and its GL_TIME_ELAPSED (gpu_ms) of this very frame;
//  queries: GL_TIME_ELAPSED only, never waited for: each frame reports the newest finished
//    frame's times (a few frames old), so an interactive host does not stall.
// llvmpipe's timer queries measure the rasterizer only (docs/llvmpipe.md): both are reported.
// Synchronous mode also counts each pass's fragment and compute shader invocations
// (ARB_pipeline_statistics_query, core in 4.6; -1 where the driver lacks it): the work a pass
// did, measured by the driver rather than derived from the plan.
#include <array>
#include <chrono>
#include <vector>

#include "gl/handles.h"

namespace sky::gl {

enum class TimingMode { Off, Queries, Synchronous };

class GpuTimers {
 public:
  explicit GpuTimers(TimingMode mode) : mode_(mode) {}
  TimingMode mode() const { return mode_; }
  // A new frame of `passes` timed passes (a different count drops the pending queries).
  void beginFrame(size_t passes);
  void begin(size_t pass);
  // Ends pass `pass`; returns its wall time in ms (synchronous mode; 0 otherwise).
  double end(size_t pass);
  // GPU ms of pass `pass`: this frame's (synchronous) or the newest finished frame's (queries).
  // Synchronous: -1 where the driver's result is impossible (longer than the pass's wall time).
  double gpuMs(size_t pass);
  // Fragment and compute shader invocations of pass `pass` in this frame (synchronous mode with
  // pipeline statistics; -1 otherwise).
  long long fragmentInvocations(size_t pass) { return statistic(pass, 0); }
  long long computeInvocations(size_t pass) { return statistic(pass, 1); }

 private:
  static constexpr size_t kFrames = 4;         // frames in flight for queries mode
  static constexpr double kWallSlackMs = 0.5;  // clock granularity between the two clocks
  struct Frame {
    std::vector<Query> queries;
    std::vector<bool> used;
    bool pending = false;
  };
  void harvest();
  long long statistic(size_t pass, size_t which);
  bool statisticsOn() const { return mode_ == TimingMode::Synchronous && statistics_supported_; }
  TimingMode mode_;
  bool statistics_supported_ = false;
  std::vector<std::array<Query, 2>> statistics_;  // synchronous mode: per pass, fragment and compute
  std::array<Frame, kFrames> frames_;
  size_t current_ = 0, passes_ = 0;
  std::vector<double> latest_ms_;
  std::vector<double> wall_ms_;  // synchronous: this frame's wall time per pass
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sky::gl
