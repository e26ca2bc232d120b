#pragma once
// sky-ref's subcommands declare and read their flags with the tools' shared parser
// (cli/cli_flags.h, on CLI11): every flag typed and range-checked by parse(), before any work;
// duplicates, unknown flags, empty list items and wrong output extensions are errors; bad input
// exits with status 2 and one line naming the flag (main.cpp runs each subcommand through
// sky::cli::runTool).
//
// A subcommand written for the parser this replaced converts line by line:
//   p.option(F, V, HELP, DEF) read by p.number(F, LO, HI, FB)   ->  p.addNumber(F, V, {LO, HI}, HELP, DEF)
//                                                                    and p.number(F, FB)
//   p.option(F, V, HELP, DEF) read by p.integer(F, LO, HI, FB)  ->  p.addInteger(F, V, LO, HI, HELP, DEF)
//                                                                    and p.integer(F, FB)
//   p.option(F, V, HELP, DEF) read by p.numbers(F, LO, HI, FB)  ->  p.addNumbers(F, V, {LO, HI}, HELP, DEF)
//                                                                    and p.numbers(F, FB)
//   p.option(F, V, HELP, DEF) read by p.choice(F, {A, B}, FB)   ->  p.addChoice(F, {A, B}, HELP, DEF)
//                                                                    and p.text(F, FB)
//   p.option(F, V, HELP, DEF) read by p.text(F, FB)             ->  p.addText(F, V, HELP, DEF) and p.text(F, FB)
//   p.option("--out", "FILE", ...) + writeOutput(path, csv)     ->  p.addOutput("--out", "FILE", {".csv"}, HELP,
//                                                                    true) and writeOutput("--out", path, csv)
//   p.toggle(F, HELP), p.has(F)                                 ->  p.addToggle(F, HELP), p.has(F)
//   if (!p.parse(argc, argv)) return 0;                         ->  the same, then p.checkOutputs() before the work
#include <string>

#include "cli_flags.h"

namespace sky::ref::tools {

using ArgParser = sky::cli::Flags;
using sky::cli::UsageError;

// Writes `content` to `path` through sky/model/output_file.h (a locked temporary renamed into
// place; only a regular file is replaced); "-" or "" writes to stdout. `label` names the flag.
void writeOutput(const std::string& label, const std::string& path, const std::string& content);

}  // namespace sky::ref::tools
