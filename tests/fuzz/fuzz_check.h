#pragma once
// What every harness asserts about a rejection: one line, no library text. A violation aborts,
// which libFuzzer (and the replay driver) report as a crash with the input saved.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace sky::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

inline void checkMessage(const std::string& m) {
  if (m.empty()) finding("empty message");
  if (m.find('\n') != std::string::npos) finding("message spans lines: " + m);
  for (const char* library : {"json.exception", "basic_filebuf", "filesystem error", "stoi", "stod", "CLI::"}) {
    if (m.find(library) != std::string::npos) finding("library text in message: " + m);
  }
}

}  // namespace sky::fuzz
