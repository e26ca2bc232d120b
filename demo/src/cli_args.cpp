#include "cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sky::cli {

Args::Args(int argc, char** argv, const std::vector<FlagSpec>& specs) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const FlagSpec* spec = nullptr;
    for (const FlagSpec& s : specs) {
      if (s.name == a) spec = &s;
    }
    if (!spec) throw UsageError("unknown argument '" + a + "' (see --help)");
    if (values_.count(a) && !spec->repeatable) throw UsageError(a + " given twice");
    if (!spec->takes_value) {
      values_[a].push_back("");
      continue;
    }
    if (i + 1 >= argc) throw UsageError(a + " needs a value");
    values_[a].push_back(argv[++i]);
  }
}

std::string Args::str(const std::string& flag) const { return values_.at(flag).back(); }

std::vector<std::string> Args::all(const std::string& flag) const {
  auto it = values_.find(flag);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& flag, double lo, double hi) const {
  const std::string v = str(flag);
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  if (v.empty() || *end != '\0' || errno != 0 || !std::isfinite(x)) {
    throw UsageError(flag + " must be a number in " + range.str() + " (got '" + v + "')");
  }
  if (x < lo || x > hi) throw UsageError(flag + " must be in " + range.str() + " (got " + v + ")");
  return x;
}

int Args::integer(const std::string& flag, int lo, int hi) const {
  const std::string v = str(flag);
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (v.empty() || *end != '\0' || errno != 0) {
    throw UsageError(flag + " must be an integer in " + range + " (got '" + v + "')");
  }
  if (x < lo || x > hi) throw UsageError(flag + " must be in " + range + " (got " + v + ")");
  return static_cast<int>(x);
}

std::string helpText(const std::string& usage, const std::vector<FlagSpec>& specs) {
  std::ostringstream s;
  s << usage << "\n\nOptions:\n";
  for (const FlagSpec& f : specs) {
    std::string left = "  " + f.name + (f.takes_value ? " VALUE" : "");
    if (left.size() < 28) left.resize(28, ' ');
    s << left << " " << f.help << "\n";
  }
  return s.str();
}

int runTool(const char* tool, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return 1;
  }
}

}  // namespace sky::cli
