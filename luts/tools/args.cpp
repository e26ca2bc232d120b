#include "args.h"

#include <iostream>

#include "sky/model/output_file.h"

namespace sky::ref::tools {

void writeOutput(const std::string& label, const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    std::cout << content << std::flush;
    if (!std::cout) throw UsageError(label + " -: cannot write to standard output");
    return;
  }
  model::writeOutputFile(label, path, content);
}

}  // namespace sky::ref::tools
