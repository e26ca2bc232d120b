#include "gl/gpu_timer.h"

namespace sky::gl {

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
    passes_ = passes;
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
}

double GpuTimers::end(size_t pass) {
  if (mode_ == TimingMode::Off) return 0.0;
  glEndQuery(GL_TIME_ELAPSED);
  Frame& f = frames_[current_];
  f.used[pass] = true;
  f.pending = true;
  if (mode_ != TimingMode::Synchronous) return 0.0;
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

double GpuTimers::gpuMs(size_t pass) {
  if (mode_ == TimingMode::Off) return 0.0;
  if (mode_ == TimingMode::Synchronous) {
    Frame& f = frames_[current_];
    GLuint64 ns = 0;
    if (f.used[pass]) glGetQueryObjectui64v(f.queries[pass].id(), GL_QUERY_RESULT, &ns);
    return static_cast<double>(ns) * 1e-6;
  }
  return latest_ms_[pass];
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
