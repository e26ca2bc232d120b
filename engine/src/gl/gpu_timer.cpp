#include "gl/gpu_timer.h"

#include <stdexcept>

namespace sky::gl {

void GpuTimers::begin(const std::string& pass) {
  if (!open_.empty()) throw std::logic_error("GpuTimers: " + pass + " begins inside " + open_);
  auto it = queries_.find(pass);
  if (it == queries_.end()) it = queries_.emplace(pass, createQuery(GL_TIME_ELAPSED)).first;
  open_ = pass;
  if (synchronous_) glFinish();  // earlier work must not be billed to this pass
  start_ = std::chrono::steady_clock::now();
  glBeginQuery(GL_TIME_ELAPSED, it->second.id());
}

void GpuTimers::end() {
  if (open_.empty()) throw std::logic_error("GpuTimers::end without begin");
  glEndQuery(GL_TIME_ELAPSED);
  if (synchronous_) glFinish();
  const double cpu_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  frame_.push_back({open_, queries_.at(open_).id(), synchronous_ ? cpu_ms : 0.0});
  open_.clear();
}

std::vector<PassTiming> GpuTimers::collect() {
  std::vector<PassTiming> out;
  for (const Pending& p : frame_) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(p.query, GL_QUERY_RESULT, &ns);  // blocks until available
    out.push_back({p.name, static_cast<double>(ns) * 1e-6, p.cpu_ms});
  }
  frame_.clear();
  return out;
}

}  // namespace sky::gl
