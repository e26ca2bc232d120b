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

// `input` is what the harness was given: a message may echo it (an unknown key, a flag's value,
// followed by our ": "), so a library's signature counts only where the input does not hold it,
// nor all of it but its last character, itself. std::sto*'s messages are their bare names.
inline void checkMessage(const std::string& m, const std::string& input) {
  if (m.empty()) finding("empty message");
  // A line break the input did not bring is ours; an echoed one sky::cli::runTool prints as a
  // space, so the user still sees one line.
  if (m.find_first_of("\n\r") != std::string::npos && input.find_first_of("\n\r") == std::string::npos) {
    finding("message spans lines: " + m);
  }
  for (const std::string library : {"json.exception", "basic_filebuf", "filesystem error", "CLI::"}) {
    if (m.find(library) != std::string::npos && input.find(library.substr(0, library.size() - 1)) == std::string::npos) {
      finding("library text in message: " + m);
    }
  }
  for (const char* bare : {"stoi", "stol", "stoll", "stoul", "stoull", "stod"}) {
    if (m == bare) finding("library text in message: " + m);
  }
}

}  // namespace sky::fuzz
