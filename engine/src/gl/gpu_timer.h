#pragma once
// Per-pass GPU timing with GL_TIME_ELAPSED queries, plus CPU wall time of the same span
// measured after glFinish (llvmpipe's timer queries measure the rasterizer only, so both are
// reported). One query object per pass name, reused frame after frame.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "gl/handles.h"

namespace sky::gl {

struct PassTiming {
  std::string name;
  double gpu_ms = 0;
  double cpu_ms = 0;
};

class GpuTimers {
 public:
  // When `synchronous`, end() calls glFinish so cpu_ms covers the pass's execution; the
  // interactive demo turns that off and reads the GPU time only.
  explicit GpuTimers(bool synchronous) : synchronous_(synchronous) {}
  void begin(const std::string& pass);
  void end();
  // Waits for this frame's queries and returns the timings in pass order; starts a new frame.
  std::vector<PassTiming> collect();

 private:
  struct Pending {
    std::string name;
    GLuint query;
    double cpu_ms;
  };
  bool synchronous_;
  std::map<std::string, Query> queries_;
  std::vector<Pending> frame_;
  std::string open_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sky::gl
