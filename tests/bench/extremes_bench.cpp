#include "extremes_bench.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_io.h"
#include "extreme_table_run.h"
#include "sky/context.h"
#include "sky/frame_plan.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::bench {
namespace {

using test::ExtremeOutcome;
using test::ExtremeTableCase;

// One case on one backend: the outcome, its cost and the GL errors it raised.
struct CaseResult {
  ExtremeOutcome outcome;
  double total_ms = 0, steady_ms = 0;
  int gl_errors = 0;
};

struct BackendRun {
  std::string backend, renderer;
  std::vector<CaseResult> cases;
  bool ok = false;
  std::string failure;
};

// The case's scene at the timing size; medians over `frames` frames with every LUT rebuilt.
void timeCase(Renderer& r, const ExtremeTableCase& c, int frames, CaseResult& out) {
  const test::ExtremeAtmosphere atmosphere(c.atmosphere);
  const Scene s = test::extremeScene(c, atmosphere.desc(), kExtremeTimeW, kExtremeTimeH, 0.0);
  // The atmosphere LUTs are the passes the planner schedules on an atmosphere change; the rest
  // run after a sun or camera move (per-view LUTs) or every frame.
  std::set<std::string, std::less<>> lut;
  for (const PlannedPass& p : planFrame(s, {}).passes) {
    if (p.schedule == PassSchedule::AtmosphereChange) lut.insert(p.name);
  }
  r.setScene(s);
  testing::invalidateLuts(r);
  r.renderFrame();  // warm-up: shader compilation, targets
  std::vector<double> total, steady;
  for (int f = 0; f < frames; ++f) {
    testing::invalidateLuts(r);
    double all = 0, view = 0;
    for (const PassTime& t : r.renderFrame()) {
      all += t.cpu_ms;
      if (!lut.count(t.name)) view += t.cpu_ms;
    }
    total.push_back(all);
    steady.push_back(view);
  }
  out.total_ms = median(total);
  out.steady_ms = median(steady);
}

std::string oneLine(std::string s) {
  for (char& ch : s) {
    if (ch == '\n' || ch == '\t') ch = ' ';
  }
  return s;
}

// The child's report, one line per case (tab-separated), read back by the parent.
std::string serialize(const BackendRun& run) {
  std::ostringstream o;
  o.precision(17);
  o << oneLine(run.backend) << "\t" << oneLine(run.renderer) << "\n";
  for (const CaseResult& r : run.cases) {
    const ExtremeOutcome& x = r.outcome;
    o << "case\t" << (x.refused.empty() ? "-" : "R" + oneLine(x.refused)) << "\t" << x.values << "\t"
      << x.non_finite << "\t" << x.negative << "\t" << x.err.count << "\t" << x.err.median << "\t" << x.err.p95
      << "\t" << x.err.max << "\t" << x.ref_max << "\t" << x.gpu_max << "\t" << r.total_ms << "\t" << r.steady_ms
      << "\t" << r.gl_errors << "\n";
  }
  return o.str();
}

BackendRun parse(const std::string& text, size_t cases) {
  BackendRun run;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return run;
  const size_t tab = line.find('\t');
  run.backend = line.substr(0, tab);
  run.renderer = tab == std::string::npos ? "" : line.substr(tab + 1);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() != 14 || f[0] != "case") throw std::runtime_error("sky-bench --extremes: bad child line: " + line);
    CaseResult r;
    ExtremeOutcome& x = r.outcome;
    if (f[1] != "-") x.refused = f[1].substr(1);
    x.values = std::stoul(f[2]), x.non_finite = std::stoul(f[3]), x.negative = std::stoul(f[4]);
    x.err.count = std::stoul(f[5]);
    x.err.median = std::stod(f[6]), x.err.p95 = std::stod(f[7]), x.err.max = std::stod(f[8]);
    x.ref_max = std::stod(f[9]), x.gpu_max = std::stod(f[10]);
    r.total_ms = std::stod(f[11]), r.steady_ms = std::stod(f[12]);
    r.gl_errors = std::stoi(f[13]);
    run.cases.push_back(r);
  }
  run.ok = run.cases.size() == cases;
  if (!run.ok) run.failure = std::to_string(run.cases.size()) + " of " + std::to_string(cases) + " cases reported";
  return run;
}

// The child: every case on `backend`, reported on `fd`.
int child(Backend backend, const std::vector<ExtremeTableCase>& table, const test::ExtremeReference& ref,
          int frames, int fd) {
  BackendRun run;
  auto context = createOffscreenContext(backend);
  run.backend = context->info().backend;
  run.renderer = context->info().renderer;
  Renderer renderer(*context);
  for (size_t k = 0; k < table.size(); ++k) {
    const ExtremeTableCase& c = table[k];
    CaseResult r;
    const int errors_before = context->glErrorCount();
    r.outcome = test::runExtremeCase(renderer, c, ref.radiance[k]);
    if (r.outcome.refused.empty()) timeCase(renderer, c, frames, r);
    r.gl_errors = context->glErrorCount() - errors_before;
    std::fprintf(stderr, "[%s %2zu/%zu] %-50s %s\n", run.backend.c_str(), k + 1, table.size(), c.name.c_str(),
                 r.outcome.refused.empty() ? (r.outcome.non_finite || r.outcome.negative ? "NON-FINITE OR NEGATIVE" : "finite")
                                           : "refused");
    run.cases.push_back(std::move(r));
  }
  const std::string text = serialize(run);
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return 1;
    done += static_cast<size_t>(n);
  }
  return 0;
}

BackendRun runBackend(Backend backend, const std::vector<ExtremeTableCase>& table, const test::ExtremeReference& ref,
                      int frames) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("sky-bench --extremes: pipe failed");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("sky-bench --extremes: fork failed");
  if (pid == 0) {
    ::close(fds[0]);
    int rc = 1;
    try {
      rc = child(backend, table, ref, frames, fds[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sky-bench --extremes (%s): %s\n", backendName(backend).c_str(), e.what());
    }
    ::close(fds[1]);
    std::fflush(nullptr);
    ::_exit(rc);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  BackendRun run = parse(text, table.size());
  if (run.backend.empty()) run.backend = backendName(backend);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    run.ok = false;
    run.failure = "the child process failed (status " + std::to_string(status) + ")";
  }
  return run;
}

// Three significant digits (at least one decimal), so that a gate 25% above is never below it.
std::string percent(double v) {
  if (std::isinf(v)) return "inf";
  const double p = 100 * v;
  if (p == 0) return "0%";
  const int decimals = std::max(1, 2 - static_cast<int>(std::floor(std::log10(p))));
  return fixed(p, decimals) + "%";
}

std::string finiteCell(const BackendRun& run, size_t k) {
  if (!run.ok) return "run failed";
  const ExtremeOutcome& x = run.cases[k].outcome;
  if (!x.refused.empty()) return "refused";
  std::string s = x.non_finite || x.negative
                      ? "**NO**: " + std::to_string(x.non_finite) + " non-finite, " + std::to_string(x.negative) + " < 0"
                      : "yes";
  if (run.cases[k].gl_errors) s += ", " + std::to_string(run.cases[k].gl_errors) + " GL errors";
  return s;
}

std::string camera(double m) {
  if (m > 0 && m < 1) return fixed(1000 * m, 0) + " mm";
  if (m < 1000) return fixed(m, 0) + " m";
  return fixed(m / 1000, 0) + " km";
}

const char* viewsName(test::ExtremeViews v) {
  switch (v) {
    case test::ExtremeViews::Equirect: return "equirect";
    case test::ExtremeViews::Horizon: return "horizon";
    case test::ExtremeViews::Zenith: return "zenith";
  }
  return "";
}

std::string runText(const char* cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd, "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

void printTable(const std::vector<ExtremeTableCase>& table, const test::ExtremeReference& ref, const BackendRun& egl,
                const BackendRun& osmesa, const ExtremesBenchOptions& o) {
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const std::string commit = runText("git -C " SKY_BENCH_SOURCE_DIR " rev-parse --short HEAD 2>/dev/null");
  const bool dirty = !runText("git -C " SKY_BENCH_SOURCE_DIR " status --porcelain --untracked-files=no 2>/dev/null").empty();
  const std::string load = runText("cut -d' ' -f1-3 /proc/loadavg 2>/dev/null");
  std::printf("## Extreme cases\n\n");
  std::printf("The stiff and degenerate cases in one table (`extremeTable()` in tests/support/extreme_table.cpp), "
              "each rendered by the default LUT sky and compared with the converged all-orders reference "
              "(successive orders, 0.1%%). Error: relative |L - L_ref| / L_ref per channel (680 / 550 / 440 nm) of "
              "the values whose reference exceeds 1e-4 of the case's largest (below that, in the planet's shadow, a "
              "relative error says nothing); `equirect` compares the %dx%d equirect half grid of "
              "sky_extremes_test (%d directions), `horizon` the view zenith exactly 90 deg at %zu azimuths from the "
              "sun, `zenith` exactly 0 deg (the centre pixel of a %dx%d perspective image). Finite: every value of "
              "every image finite and >= 0 on that backend. Cost: the case's scene at %dx%d = %d pixels on EGL, "
              "median of %d frames of the engine's per-pass wall time after glFinish, every LUT rebuilt (all "
              "passes) and the passes after a sun or camera move (per-view LUTs + per-pixel passes). "
              "Gated in ctest by tests/gl/extreme_table_test.cpp on both backends at the measured error + 25%%.\n\n",
              test::kExtremesW, test::kExtremesH, test::kExtremesW / 2 * test::kExtremesH,
              test::kHorizonHeadingsDeg.size(), test::kPointViewSize, test::kPointViewSize, kExtremeTimeW,
              kExtremeTimeH, kExtremeTimeW * kExtremeTimeH, o.frames);
  std::printf("Measured %s, commit %s%s, EGL: %s, OSMesa: %s; load average (1, 5, 15 min) at the end %s on 2 cores. Command: `%s`\n\n",
              date, commit.empty() ? "unknown" : commit.c_str(), dirty ? " + uncommitted changes" : "",
              egl.renderer.c_str(), osmesa.renderer.c_str(), load.c_str(), o.command.c_str());
  std::printf("| case | atmosphere | camera | sun | views | values | median | p95 | max | finite EGL | finite OSMesa "
              "| all LUTs ms | view+pixel ms | notes |\n");
  std::printf("|---|---|---:|---:|---|---:|---:|---:|---:|---|---|---:|---:|---|\n");
  for (size_t k = 0; k < table.size(); ++k) {
    const ExtremeTableCase& c = table[k];
    std::string values = "-", med = "-", p95 = "-", max = "-", all = "-", view = "-", notes = c.not_gated;
    const auto note = [&](const std::string& s) { notes += (notes.empty() ? "" : "; ") + s; };
    if (egl.ok) {
      const CaseResult& r = egl.cases[k];
      const ExtremeOutcome& x = r.outcome;
      if (!x.refused.empty()) {
        note("message: `" + x.refused + "`");
      } else {
        all = fixed(r.total_ms, 1), view = fixed(r.steady_ms, 1);
        values = std::to_string(x.err.count);
        if (ref.uncached[k]) {
          values = "-";
          note("reference not in the cache, not computed in this run (--cached-reference-only)");
        } else if (!ref.unreferenced[k].empty()) {
          values = "-";
          note("the reference refuses it: `" + ref.unreferenced[k] + "`");
        } else if (x.err.count) {
          med = percent(x.err.median), p95 = percent(x.err.p95), max = percent(x.err.max);
        } else {
          note("reference max " + num(x.ref_max, 3) + ", GPU max " + num(x.gpu_max, 3) + " W m^-2 sr^-1 nm^-1");
        }
      }
      if (osmesa.ok) {
        const ExtremeOutcome& y = osmesa.cases[k].outcome;
        if (y.refused != x.refused) note("OSMesa: `" + y.refused + "`");
        else if (y.err.count != x.err.count || std::abs(y.err.max - x.err.max) > 1e-6 * std::max(1.0, x.err.max)) {
          note("OSMesa " + percent(y.err.median) + " / " + percent(y.err.p95) + " / " + percent(y.err.max));
        }
      }
    }
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", c.name.c_str(),
                c.atmosphere.c_str(), camera(c.altitude_m).c_str(), fixed(c.sun_zenith_deg, 0).c_str(),
                viewsName(c.views), values.c_str(), med.c_str(), p95.c_str(), max.c_str(), finiteCell(egl, k).c_str(),
                finiteCell(osmesa, k).c_str(), all.c_str(), view.c_str(), notes.c_str());
  }
  for (const BackendRun* run : {&egl, &osmesa}) {
    if (!run->ok) std::printf("\n%s: %s\n", run->backend.c_str(), run->failure.c_str());
  }
}

}  // namespace

int runExtremesBench(const ExtremesBenchOptions& options) {
  const std::vector<ExtremeTableCase>& table = test::extremeTable();
  std::fprintf(stderr, "sky-bench --extremes: the reference (cached in the build tree after the first run)\n");
  // The reference cache reports its precomputes on stdout; stdout is the doc's text here, so
  // they go to stderr.
  std::fflush(stdout);
  const int saved_stdout = ::dup(1);
  ::dup2(2, 1);
  const test::ExtremeReference ref = test::extremeTableReference(table, {}, options.cached_reference_only);
  std::fflush(stdout);
  ::dup2(saved_stdout, 1);
  ::close(saved_stdout);
  const BackendRun egl = runBackend(Backend::Egl, table, ref, options.frames);
  const BackendRun osmesa = runBackend(Backend::OSMesa, table, ref, options.frames);
  printTable(table, ref, egl, osmesa, options);
  // Full precision, for the gates of extreme_table.cpp (measured x 1.25).
  if (egl.ok) {
    for (size_t k = 0; k < table.size(); ++k) {
      const test::ExtremeErrorStats& e = egl.cases[k].outcome.err;
      std::fprintf(stderr, "measured %-50s median %.6g p95 %.6g max %.6g (%zu values)\n", table[k].name.c_str(),
                   e.median, e.p95, e.max, e.count);
    }
  }
  int problems = 0;
  for (const BackendRun* run : {&egl, &osmesa}) {
    if (!run->ok) {
      ++problems;
      continue;
    }
    for (const CaseResult& r : run->cases) {
      problems += (r.outcome.non_finite || r.outcome.negative ? 1 : 0) + r.gl_errors;
    }
  }
  return problems;
}

}  // namespace sky::bench
