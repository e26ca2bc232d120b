#pragma once
// The command-line parser of every tool (sky-render, sky-demo, sky-bench, sky-ref and its
// subcommands), on top of CLI11 (Debian libcli11-dev), with one set of rules:
//   - every flag is declared with its type and allowed values before parse(), and parse() checks
//     every value given, so a bad flag fails before any work;
//   - a flag given twice is an error (unless declared repeatable); unknown flags and stray
//     arguments are errors; a value that looks like a flag ("--out --stats") is missing;
//   - numbers are finite decimal numbers in their range ("inf" only where the range is open to
//     infinity); integers are whole decimal integers in range (no 1e3, no 4.0, no 4294967297 for
//     an int); lists are comma-separated with no empty item; choices are one of their words;
//   - outputs must end in one of their extensions; checkOutputs() then checks, before the work,
//     that each can be created (sky/model/output_file.h) and that no two name one file.
// Every complaint is a UsageError (a std::invalid_argument) of one line naming the flag, the
// value and what is allowed: "--threads must be an integer in [1, 256] (got '4294967297')".
// runTool() turns std::invalid_argument into exit status 2 and any other failure into 1.
//
// A tool declares and reads its flags like this (sky-ref's subcommands, luts/tools):
//   sky::cli::Flags p("sky-ref lut", "NAME [--width W] --out FILE.exr", "Bakes a LUT ...");
//   p.addInteger("--width", "W", 1, 8192, "LUT width in texels", "256");
//   p.addOutput("--out", "FILE.exr", {".exr"}, "output file");
//   if (!p.parse(argc, argv)) return 0;   // --help printed
//   p.checkOutputs();                     // before any work
//   const long w = p.integer("--width", 256);
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sky/model/atmosphere_file.h"  // sky::model::Bounds

namespace sky::cli {

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

using model::Bounds;

class Flags {
 public:
  // `tool` is the name in messages and help ("sky-render", "sky-ref lut").
  Flags(std::string tool, std::string synopsis, std::string description);
  ~Flags();
  Flags(const Flags&) = delete;
  Flags& operator=(const Flags&) = delete;

  // Declarations. `value_name` is shown in the help; `default_text` ("" for none) too.
  void addNumber(const std::string& name, const std::string& value_name, Bounds allowed, const std::string& help,
                 const std::string& default_text = "");
  // `word` ("all") is accepted in place of a number; integer() then returns its fallback.
  void addInteger(const std::string& name, const std::string& value_name, long long lo, long long hi,
                  const std::string& help, const std::string& default_text = "", const std::string& word = "");
  void addNumbers(const std::string& name, const std::string& value_name, Bounds allowed, const std::string& help,
                  const std::string& default_text = "");
  void addChoice(const std::string& name, const std::vector<std::string>& allowed, const std::string& help,
                 const std::string& default_text = "");
  void addText(const std::string& name, const std::string& value_name, const std::string& help,
               const std::string& default_text = "");
  // An output file; `extensions` lists the endings allowed (".exr"; case-insensitive; empty: any).
  // `stdout_allowed`: "-" writes to standard output. `repeatable`: --out a.exr --out b.png.
  void addOutput(const std::string& name, const std::string& value_name, const std::vector<std::string>& extensions,
                 const std::string& help, bool stdout_allowed = false, bool repeatable = false);
  void addToggle(const std::string& name, const std::string& help);

  // Parses and checks every value; returns false when --help was given (the help is printed to
  // stdout). Throws UsageError.
  bool parse(int argc, char** argv);
  std::string help() const;

  // Checks every output path given (creatable, a regular file or absent, no two alike) plus
  // `extra` (label, path) pairs the tool derives itself; throws UsageError. Call after parse(),
  // before the work.
  void checkOutputs(const std::vector<std::pair<std::string, std::string>>& extra = {}) const;

  // Reading the values: the fallback when the flag was not given.
  bool has(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback) const;
  std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback) const;
  std::string text(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> all(const std::string& name) const;  // a repeatable flag's values

  // Whether `path` ends in `extension` (".png"), ignoring case, as addOutput's check does.
  static bool extensionIs(const std::string& path, const std::string& extension);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The value parsers the flags use, for other text input (CSV cells): `what` names it in the message.
double parseNumberText(const std::string& what, const std::string& text, Bounds allowed);
long long parseIntegerText(const std::string& what, const std::string& text, long long lo, long long hi,
                           const std::string& alternative = "");

// Runs a tool's main body: std::invalid_argument (bad flags, files, fields, paths) exits 2 with
// "tool: message", any other failure exits 1 with "tool: internal error: message"; messages are
// printed as one line.
int runTool(const std::string& tool, int (*body)(int, char**), int argc, char** argv);

}  // namespace sky::cli
