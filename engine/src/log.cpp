#include "sky/log.h"

#include <cstdio>
#include <mutex>

namespace sky {
namespace {
std::mutex g_mutex;
LogSink g_sink;
LogLevel g_min = LogLevel::Info;

const char* levelName(LogLevel l) {
  switch (l) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}
}  // namespace

void setLogSink(LogSink sink) {
  std::lock_guard lock(g_mutex);
  g_sink = std::move(sink);
}

void setLogLevel(LogLevel min_level) {
  std::lock_guard lock(g_mutex);
  g_min = min_level;
}

void log(LogLevel level, const std::string& message) {
  std::lock_guard lock(g_mutex);
  if (g_sink) {
    g_sink(level, message);  // the sink decides what to keep; tests count errors here
    return;
  }
  if (level < g_min) return;
  std::fprintf(stderr, "sky %s: %s\n", levelName(level), message.c_str());
}

}  // namespace sky
