#pragma once
// The small argument parser shared by the sky-ref subcommands: "--flag value" pairs and boolean
// "--flag"s declared up front with their help text. Unknown flags, missing values and values out
// of range throw UsageError with a message naming the flag and the allowed range; the dispatcher
// prints it and exits with status 2.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sky::ref::tools {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  ArgParser(std::string command, std::string synopsis, std::string description);
  // A flag with a value; `default_text` is shown in the help ("" = no default / required).
  void option(const std::string& name, const std::string& value_name, const std::string& help,
              const std::string& default_text = "");
  void toggle(const std::string& name, const std::string& help);
  // Returns false if --help was given (the help has been printed to stdout).
  bool parse(int argc, char** argv);
  std::string help() const;

  bool has(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback = "") const;
  // Number in [lo, hi] (the message names the flag and the range).
  double number(const std::string& name, double lo, double hi, double fallback) const;
  long integer(const std::string& name, long lo, long hi, long fallback) const;
  std::vector<double> numbers(const std::string& name, double lo, double hi,
                              const std::vector<double>& fallback) const;
  // One of the allowed words.
  std::string choice(const std::string& name, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;

 private:
  struct Spec {
    std::string name, value_name, help, default_text;
    bool takes_value = true;
  };
  std::string command_, synopsis_, description_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  const Spec* find(const std::string& name) const;
};

// Parses "a,b,c" into numbers; throws UsageError naming `flag`.
std::vector<double> parseNumberList(const std::string& flag, const std::string& text);
double parseNumber(const std::string& flag, const std::string& text);

// Writes `content` to `path` through a temporary file renamed into place, so the file is never
// seen half-written; "-" or "" writes to stdout.
void writeOutput(const std::string& path, const std::string& content);

}  // namespace sky::ref::tools
