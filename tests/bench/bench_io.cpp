#include "bench_io.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli_args.h"

namespace sky::bench {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string num(double v, int precision) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void writePlot(const std::string& csv, const std::string& png, const std::string& script) {
  const std::string tmp = png + ".tmp" + std::to_string(::getpid()) + ".png";
  const std::string vars = "csv='" + csv + "'; png='" + tmp + "'";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("--plot: fork failed");
  if (pid == 0) {
    const char* argv[] = {SKY_BENCH_GNUPLOT, "-e", vars.c_str(), script.c_str(), nullptr};
    ::execvp(argv[0], const_cast<char* const*>(argv));
    std::fprintf(stderr, "sky-bench: cannot run %s (Debian: apt-get install gnuplot-nox)\n", SKY_BENCH_GNUPLOT);
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("--plot " + png + ": gnuplot failed");
  }
  std::filesystem::rename(tmp, png);
}

void checkWritable(const std::string& flag, const std::string& path, const std::string& ext) {
  const std::filesystem::path p(path);
  if (p.extension() != ext) throw sky::cli::UsageError(flag + " " + path + ": must end in " + ext);
  // gnuplot receives the paths inside single quotes.
  if (path.find('\'') != std::string::npos) throw sky::cli::UsageError(flag + " " + path + ": must not contain a quote");
  const std::filesystem::path dir = p.parent_path().empty() ? "." : p.parent_path();
  if (!std::filesystem::is_directory(dir)) throw sky::cli::UsageError(flag + " " + path + ": directory does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw sky::cli::UsageError(flag + " " + path + ": directory is not writable");
  if (std::filesystem::is_directory(p)) throw sky::cli::UsageError(flag + " " + path + ": is a directory");
}


}  // namespace sky::bench
