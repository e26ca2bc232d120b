#include "bench_io.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sky/model/output_file.h"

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
  sky::model::writeOutputFile("--out", path, text);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void writePlot(const std::string& csv, const std::string& png, const std::string& script) {
  sky::model::OutputFile file("--plot", png);  // gnuplot writes the locked temporary, renamed once it exits 0
  const std::string vars = "csv='" + csv + "'; png='" + file.tempPath() + "'";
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
    throw std::runtime_error("--plot " + png + ": gnuplot failed");
  }
  file.commit();
}

}  // namespace sky::bench
