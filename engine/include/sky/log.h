#pragma once
// The engine's log: one sink (stderr by default) that GL debug output is routed to as well.
#include <functional>
#include <string>

namespace sky {

enum class LogLevel { Debug, Info, Warning, Error };
using LogSink = std::function<void(LogLevel, const std::string&)>;

void setLogSink(LogSink sink);  // nullptr restores the stderr sink
void setLogLevel(LogLevel min_level);
void log(LogLevel level, const std::string& message);

}  // namespace sky
