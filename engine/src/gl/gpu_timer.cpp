#include "gl/gpu_timer.h"

#include <cstring>

namespace sky::gl {
namespace {

constexpr GLenum kStatisticTargets[2] = {GL_FRAGMENT_SHADER_INVOCATIONS, GL_COMPUTE_SHADER_INVOCATIONS};

bool hasPipelineStatistics() {
  GLint major = 0, minor = 0, count = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major > 4 || (major == 4 && minor >= 6)) return true;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e && std::strcmp(e, "GL_ARB_pipeline_statistics_query") == 0) return true;
  }
  return false;
}

}  // namespace

void GpuTimers::beginFrame(size_t passes) {
  if (mode_ == TimingMode::Off) return;
  if (passes != passes_) {
    for (Frame& f : frames_) {
      f.queries.clear();
      f.used.assign(passes, false);
      for (size_t i = 0; i < passes; ++i) f.queries.push_back(createQuery(GL_TIME_ELAPSED));
      f.pending = false;
    }
    latest_ms_.assign(passes, 0.0);
    wall_ms_.assign(passes, 0.0);
    passes_ = passes;
    if (mode_ == TimingMode::Synchronous) {
      statistics_supported_ = hasPipelineStatistics();
      statistics_.clear();
      if (statistics_supported_) {
        for (size_t i = 0; i < passes; ++i) {
          statistics_.push_back({genQuery(), genQuery()});
        }
      }
    }
  }
  harvest();
  current_ = (current_ + 1) % kFrames;
  Frame& f = frames_[current_];
  f.pending = false;  // still in flight after kFrames frames (a slow GPU): its times are dropped
  f.used.assign(passes_, false);
}

void GpuTimers::begin(size_t pass) {
  if (mode_ == TimingMode::Off) return;
  if (mode_ == TimingMode::Synchronous) {
    glFinish();  // earlier work must not be billed to this pass
    start_ = std::chrono::steady_clock::now();
  }
  glBeginQuery(GL_TIME_ELAPSED, frames_[current_].queries[pass].id());
  if (statisticsOn()) {
    for (size_t k = 0; k < 2; ++k) glBeginQuery(kStatisticTargets[k], statistics_[pass][k].id());
  }
}

double GpuTimers::end(size_t pass) {
  if (mode_ == TimingMode::Off) return 0.0;
  glEndQuery(GL_TIME_ELAPSED);
  if (statisticsOn()) {
    for (GLenum target : kStatisticTargets) glEndQuery(target);
  }
  Frame& f = frames_[current_];
  f.used[pass] = true;
  f.pending = true;
  if (mode_ != TimingMode::Synchronous) return 0.0;
  glFinish();
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  wall_ms_[pass] = wall_ms;
  return wall_ms;
}

double GpuTimers::gpuMs(size_t pass) {
  if (mode_ == TimingMode::Off) return 0.0;
  if (mode_ == TimingMode::Synchronous) {
    Frame& f = frames_[current_];
    GLuint64 ns = 0;
    if (f.used[pass]) glGetQueryObjectui64v(f.queries[pass].id(), GL_QUERY_RESULT, &ns);
    const double ms = static_cast<double>(ns) * 1e-6;
    // The pass ran between two glFinish calls, so its GPU time cannot exceed that wall time. llvmpipe
    // breaks this: a draw timed after compute-only passes reads the clock since boot (hours).
    if (f.used[pass] && ms > wall_ms_[pass] + kWallSlackMs) return -1.0;
    return ms;
  }
  return latest_ms_[pass];
}

long long GpuTimers::statistic(size_t pass, size_t which) {
  if (!statisticsOn() || !frames_[current_].used[pass]) return -1;
  GLuint64 n = 0;  // a query never begun (no such pass this frame) was excluded by `used`
  glGetQueryObjectui64v(statistics_[pass][which].id(), GL_QUERY_RESULT, &n);
  return static_cast<long long>(n);
}

// Reads every pending frame whose queries have all finished, oldest first.
void GpuTimers::harvest() {
  for (size_t k = 1; k <= kFrames; ++k) {
    Frame& f = frames_[(current_ + k) % kFrames];
    if (!f.pending) continue;
    bool ready = true;
    for (size_t i = 0; i < passes_ && ready; ++i) {
      if (!f.used[i]) continue;
      GLint available = 0;
      glGetQueryObjectiv(f.queries[i].id(), GL_QUERY_RESULT_AVAILABLE, &available);
      ready = available != 0;
    }
    if (!ready) continue;
    for (size_t i = 0; i < passes_; ++i) {
      if (!f.used[i]) continue;
      GLuint64 ns = 0;
      glGetQueryObjectui64v(f.queries[i].id(), GL_QUERY_RESULT, &ns);
      latest_ms_[i] = static_cast<double>(ns) * 1e-6;
    }
    f.pending = false;
  }
}

}  // namespace sky::gl
