#pragma once
// A strict command-line reader: --flag VALUE pairs, each flag known in advance, numbers parsed
// whole and range-checked, every complaint naming the flag and what it accepts.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sky::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FlagSpec {
  std::string name;  // "--width"
  bool takes_value = true;
  bool repeatable = false;
  std::string help;
};

class Args {
 public:
  Args(int argc, char** argv, const std::vector<FlagSpec>& specs);
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::string str(const std::string& flag) const;
  std::vector<std::string> all(const std::string& flag) const;
  double number(const std::string& flag, double lo, double hi) const;
  int integer(const std::string& flag, int lo, int hi) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
};

std::string helpText(const std::string& usage, const std::vector<FlagSpec>& specs);

// Runs a tool's main body: usage errors (UsageError, std::invalid_argument: bad flags and scene
// fields) exit 2 with "tool: message", any other failure exits 1 with "tool: error: message".
int runTool(const char* tool, int (*body)(int, char**), int argc, char** argv);

}  // namespace sky::cli
