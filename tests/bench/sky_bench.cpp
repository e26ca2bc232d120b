// sky-bench: error against run time for every quality knob of the atmosphere (DESIGN.md section
// 8, item 5; a benchmark, not a test). One row per configuration: the brute-force single-
// scattering march, the LUT pipeline with either multiple-scattering model at low / default /
// high quality and with one knob at a time moved off its default, and the LUT-fed per-pixel march.
//
// Cost of a row: the median over N frames of each pass's wall time after glFinish
// (PassTime::cpu_ms) at 640x360, perspective, default camera and sun, every frame rebuilding every
// LUT (Renderer::invalidateLuts), grouped into "atmosphere LUTs", "per-view LUTs" and "sky pass";
// plus the frame plan's machine-independent density evaluations per texel / pixel.
// GL_TIME_ELAPSED is written too but is not what the tables use: on llvmpipe compute passes read 0
// and fragment passes read a fraction of the wall time (see docs/bench/README.md).
//
// Error of a row: against the converged all-orders CPU reference on the grid of
// tests/gl/sky_accuracy_test.cpp (equirect 18x36, first 9 columns; camera 0 / 1 / 10 km; sun
// zenith 0-80 deg), all three channels, relative |L - L_ref| / L_ref: median, p95, max, and the
// signed mean of (L - L_ref) / L_ref.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "bench_io.h"
#include "cloud_bench.h"
#include "extremes_bench.h"
#include "cli_flags.h"
#include "reference_queries.h"
#include "sky/context.h"
#include "sky/frame_plan.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace {

using namespace sky::bench;
using sky::cli::UsageError;

const char* kUsage =
    "[--backend egl|osmesa] [--clouds | --extremes] [--out FILE.csv] [--plot FILE.png] [--frames N] [--quick]";
const char* kDescription =
    "Measures, for each atmosphere quality knob, the per-pass wall time at 640x360 and the error\n"
    "against the all-orders CPU reference; writes CSV and a PNG plot, prints a Markdown table.\n"
    "--clouds: the same for the cloud knobs (tests/bench/cloud_bench.h).\n"
    "--extremes: the extreme table (tests/support/extreme_table.h) on EGL and OSMesa, as the Markdown\n"
    "section of docs/atmosphere.md on stdout (tests/bench/extremes_bench.h).";

// The timing frame: sky-render's default scene (camera 100 m, heading 30, pitch 10, fov 70; sun
// zenith 60) at 640x360.
constexpr int kTimeWidth = 640, kTimeHeight = 360;

// The error grid, exactly that of tests/gl/sky_accuracy_test.cpp (same queries in the same order,
// so both hit the same reference cache file): equirect 18x36, column i at azimuth
// 360 (i + 0.5) / 18 from the sun (i < 9: 10..170 deg, the sky is symmetric about the sun's
// vertical plane), row j at zenith 180 (j + 0.5) / 36.
constexpr int kGridW = sky::test::kAccuracyW, kGridH = sky::test::kAccuracyH, kGridColumns = sky::test::kAccuracyColumns;
const std::vector<double>& kGridAltitudes = sky::test::kAccuracyAltitudes;
const std::vector<double>& kGridSunZeniths = sky::test::kAccuracySunZeniths;
const char* kReferenceName = "sky-accuracy-earth";

// Accuracy target of the issue (as in the accuracy test): median <= 1%, p95 <= 3%, max <= 6%.
constexpr double kTargetMedian = 0.01, kTargetP95 = 0.03, kTargetMax = 0.06;

struct Row {
  std::string id;      // short label for the plot and the table
  std::string family;  // brute_force | hillaire | directional | hillaire_knob | directional_knob | per_pixel
  std::string knob;    // the knob moved off the family default ("preset": low / default / high)
  sky::Scene scene;    // method, model and knobs; size, camera and sun are set per measurement
};

struct ErrorStats {
  double median = 0, p95 = 0, max = 0, mean_signed = 0;
};

struct Result {
  Row row;
  // Medians over the timed frames, wall ms after glFinish.
  double lut_ms = 0, view_ms = 0, sky_ms = 0;
  double total_ms = 0;   // atmosphere LUTs + per-view LUTs + sky: a frame after the atmosphere changed
  double steady_ms = 0;  // per-view LUTs + sky: a frame after the sun or camera moved
  std::map<std::string, double> pass_ms;
  double lut_gpu_ms = 0, view_gpu_ms = 0, sky_gpu_ms = 0;  // GL_TIME_ELAPSED, medians
  std::map<std::string, long long> samples;                // plan: per texel (LUTs) / pixel (sky)
  double samples_amortized = 0;  // all passes' density evaluations / (640 x 360)
  ErrorStats err;
  bool meets_target = false;
  int gl_errors = 0;
};

// The accuracy test's statistics, unchanged: median = rel[n/2], p95 = rel[floor(0.95 (n-1))].
ErrorStats summarize(std::vector<double> rel, const std::vector<double>& signed_rel) {
  std::sort(rel.begin(), rel.end());
  ErrorStats s;
  s.median = rel[rel.size() / 2];
  s.p95 = rel[static_cast<size_t>(0.95 * static_cast<double>(rel.size() - 1))];
  s.max = rel.back();
  for (double v : signed_rel) s.mean_signed += v / static_cast<double>(signed_rel.size());
  return s;
}

// ---------------------------------------------------------------------------------------------
// Rows

sky::AtmosphereQuality lowQuality() { return sky::atmosphereQualityLevel("low"); }
sky::AtmosphereQuality highQuality() { return sky::atmosphereQualityLevel("high"); }

Row lutRow(sky::MultipleScatteringModel model, const std::string& family, const std::string& knob,
           const std::string& id, const sky::AtmosphereQuality& q) {
  Row r{id, family, knob, {}};
  r.scene.sky.method = sky::SkyMethod::Lut;
  r.scene.sky.multiple_scattering = model;
  r.scene.sky.quality = q;
  return r;
}

Row bruteRow(int primary, int light) {
  Row r{"BF " + std::to_string(primary) + "x" + std::to_string(light), "brute_force", "primary_steps x light_steps", {}};
  r.scene.sky.method = sky::SkyMethod::BruteForce;
  r.scene.sky_march = {primary, light};
  return r;
}

Row perPixelRow(int steps) {
  Row r{"PP " + std::to_string(steps), "per_pixel", "per_pixel_steps", {}};
  r.scene.sky.method = sky::SkyMethod::PerPixel;
  r.scene.sky.multiple_scattering = sky::MultipleScatteringModel::Directional;
  r.scene.sky.quality.per_pixel_steps = steps;
  return r;
}

std::vector<Row> benchRows(bool quick) {
  using M = sky::MultipleScatteringModel;
  const sky::AtmosphereQuality def;
  if (quick) {
    return {bruteRow(32, 8), lutRow(M::Hillaire, "hillaire", "preset", "H def", def),
            lutRow(M::Directional, "directional", "preset", "D def", def),
            lutRow(M::Directional, "directional", "preset", "D low", lowQuality())};
  }
  std::vector<Row> rows;
  // Brute force: 4x the steps per row along both axes (64x16 takes ~13 s a frame here; 128x32
  // would take ~50 s and cannot beat single scattering's missing orders anyway).
  const std::pair<int, int> marches[] = {{8, 2}, {16, 4}, {32, 8}, {64, 16}};
  for (const auto& [n, m] : marches) rows.push_back(bruteRow(n, m));
  const std::tuple<M, const char*, const char*> models[] = {{M::Hillaire, "hillaire", "H"},
                                                            {M::Directional, "directional", "D"}};
  for (const auto& [model, family, letter] : models) {
    rows.push_back(lutRow(model, family, "preset", std::string(letter) + " low", lowQuality()));
    rows.push_back(lutRow(model, family, "preset", std::string(letter) + " def", def));
    rows.push_back(lutRow(model, family, "preset", std::string(letter) + " high", highQuality()));
  }
  // One knob at a time, off the default, for the model it belongs to. Knobs both models share
  // (transmittance, irradiance, sky-view) are swept on the directional model, the default.
  const auto knob = [&](M model, const std::string& name, const std::string& id,
                        const std::function<void(sky::AtmosphereQuality&)>& set) {
    sky::AtmosphereQuality q = def;
    set(q);
    rows.push_back(lutRow(model, model == M::Hillaire ? "hillaire_knob" : "directional_knob", name,
                          (model == M::Hillaire ? "H " : "D ") + id, q));
  };
  for (M model : {M::Hillaire, M::Directional}) {
    knob(model, "multiple_scattering_size", "ms16", [](auto& q) { q.multiple_scattering_size = 16; });
    knob(model, "multiple_scattering_size", "ms64", [](auto& q) { q.multiple_scattering_size = 64; });
    knob(model, "multiple_scattering_steps", "mss8", [](auto& q) { q.multiple_scattering_steps = 8; });
    knob(model, "multiple_scattering_steps", "mss64", [](auto& q) { q.multiple_scattering_steps = 64; });
    knob(model, "multiple_scattering_sqrt_directions", "msd3",
         [](auto& q) { q.multiple_scattering_sqrt_directions = 3; });
    knob(model, "multiple_scattering_sqrt_directions", "msd12",
         [](auto& q) { q.multiple_scattering_sqrt_directions = 12; });
  }
  const M d = M::Directional;
  knob(d, "multiple_scattering_orders", "ord1", [](auto& q) { q.multiple_scattering_orders = 1; });
  knob(d, "multiple_scattering_orders", "ord2", [](auto& q) { q.multiple_scattering_orders = 2; });
  knob(d, "multiple_scattering_orders", "ord5", [](auto& q) { q.multiple_scattering_orders = 5; });
  knob(d, "multiple_scattering_higher_steps", "hs4", [](auto& q) { q.multiple_scattering_higher_steps = 4; });
  knob(d, "multiple_scattering_higher_steps", "hs48", [](auto& q) { q.multiple_scattering_higher_steps = 48; });
  knob(d, "multiple_scattering_higher_sqrt_directions", "hd2",
       [](auto& q) { q.multiple_scattering_higher_sqrt_directions = 2; });
  knob(d, "multiple_scattering_higher_sqrt_directions", "hd8",
       [](auto& q) { q.multiple_scattering_higher_sqrt_directions = 8; });
  knob(d, "transmittance_size", "T64x16", [](auto& q) { q.transmittance_width = 64, q.transmittance_height = 16; });
  knob(d, "transmittance_size", "T1024x256",
       [](auto& q) { q.transmittance_width = 1024, q.transmittance_height = 256; });
  knob(d, "transmittance_segments", "Tseg1", [](auto& q) { q.transmittance_segments = 1; });
  knob(d, "transmittance_segments", "Tseg16", [](auto& q) { q.transmittance_segments = 16; });
  knob(d, "irradiance_size", "E16x4", [](auto& q) { q.irradiance_width = 16, q.irradiance_height = 4; });
  knob(d, "irradiance_size", "E256x64", [](auto& q) { q.irradiance_width = 256, q.irradiance_height = 64; });
  knob(d, "irradiance_steps", "Es4", [](auto& q) { q.irradiance_steps = 4; });
  knob(d, "irradiance_steps", "Es64", [](auto& q) { q.irradiance_steps = 64; });
  knob(d, "irradiance_sqrt_directions", "Ed3", [](auto& q) { q.irradiance_sqrt_directions = 3; });
  knob(d, "irradiance_sqrt_directions", "Ed16", [](auto& q) { q.irradiance_sqrt_directions = 16; });
  knob(d, "sky_view_size", "SV48x72", [](auto& q) { q.sky_view_width = 48, q.sky_view_height = 72; });
  knob(d, "sky_view_size", "SV192x288", [](auto& q) { q.sky_view_width = 192, q.sky_view_height = 288; });
  knob(d, "sky_view_steps", "SVs10", [](auto& q) { q.sky_view_steps = 10; });
  knob(d, "sky_view_steps", "SVs90", [](auto& q) { q.sky_view_steps = 90; });
  for (int steps : {8, 16, 32, 64}) rows.push_back(perPixelRow(steps));
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Measurements

sky::Scene timingScene(const Row& row) {
  sky::Scene s = row.scene;
  s.width = kTimeWidth;
  s.height = kTimeHeight;
  return s;  // camera and sun: the Scene defaults (sky-render's default scene)
}

// Which passes of a frame rebuild the atmosphere LUTs, which the per-view LUTs and which draw the
// sky, from the planner itself: the passes scheduled on an atmosphere change are the atmosphere
// LUTs, those on a sky-view change per-view, the rest run every frame. (Passes the engine adds
// later are classified the same way.)
struct PassGroups {
  std::set<std::string, std::less<>> lut, view, sky;
};

PassGroups classifyPasses(const sky::Scene& s) {
  PassGroups g;
  for (const sky::PlannedPass& p : sky::planFrame(s, {}).passes) {
    switch (p.schedule) {
      case sky::PassSchedule::AtmosphereChange: g.lut.insert(p.name); break;
      case sky::PassSchedule::SkyViewChange: g.view.insert(p.name); break;
      case sky::PassSchedule::CloudSeedChange:
      case sky::PassSchedule::EveryFrame: g.sky.insert(p.name); break;
    }
  }
  return g;
}

// Invocations a pass runs per frame, for the amortized sample count: one per texel of the LUT it
// writes, one per pixel for the sky. The directional multiple-scattering pass dispatches once per
// order, but its planned samples_per_pixel already sums the orders, so one size^2 is right.
// A pass name added later counts 0 here (its time still lands in its group's column).
double invocations(const std::string& pass, const sky::Scene& s) {
  const sky::AtmosphereQuality& q = s.sky.quality;
  const auto area = [](int w, int h) { return static_cast<double>(w) * static_cast<double>(h); };
  if (pass == "transmittance_lut") return area(q.transmittance_width, q.transmittance_height);
  if (pass == "multiple_scattering_lut") return area(q.multiple_scattering_size, q.multiple_scattering_size);
  if (pass == "irradiance_lut") return area(q.irradiance_width, q.irradiance_height);
  if (pass == "sky_view_lut") return area(q.sky_view_width, q.sky_view_height);
  if (pass == "sky" || pass == "brute_force_sky") return area(s.width, s.height);
  return 0;
}

void timeRow(sky::Renderer& renderer, Result& res, int frames) {
  const sky::Scene s = timingScene(res.row);
  const PassGroups groups = classifyPasses(s);
  renderer.setScene(s);
  // Warm-up: shader compilation, target and LUT allocation; llvmpipe's first timer query after
  // a context is created is also unreliable (docs/llvmpipe.md).
  sky::testing::invalidateLuts(renderer);
  renderer.renderFrame();
  std::vector<double> lut, view, sky, total, steady, lut_gpu, view_gpu, sky_gpu;
  std::map<std::string, std::vector<double>> per_pass;
  for (int f = 0; f < frames; ++f) {
    sky::testing::invalidateLuts(renderer);
    double l = 0, v = 0, k = 0, lg = 0, vg = 0, kg = 0;
    for (const sky::PassTime& t : renderer.renderFrame()) {
      per_pass[std::string(t.name)].push_back(t.cpu_ms);
      // An impossible GPU time (-1) makes its group's sum for this frame unavailable (NaN).
      const double g = t.gpu_ms < 0 ? std::nan("") : t.gpu_ms;
      if (groups.lut.count(t.name)) l += t.cpu_ms, lg += g;
      else if (groups.view.count(t.name)) v += t.cpu_ms, vg += g;
      else if (groups.sky.count(t.name)) k += t.cpu_ms, kg += g;
      else throw std::logic_error("pass " + std::string(t.name) + " ran but is not in the plan of an uncached frame");
    }
    lut.push_back(l), view.push_back(v), sky.push_back(k);
    total.push_back(l + v + k), steady.push_back(v + k);
    for (auto [sum, list] : {std::pair{lg, &lut_gpu}, std::pair{vg, &view_gpu}, std::pair{kg, &sky_gpu}}) {
      if (!std::isnan(sum)) list->push_back(sum);
    }
  }
  res.lut_ms = median(lut), res.view_ms = median(view), res.sky_ms = median(sky);
  res.total_ms = median(total), res.steady_ms = median(steady);
  // Medians of the frames whose GPU times were possible; NaN (an empty CSV field) if none was.
  const auto gpuMedian = [](const std::vector<double>& v) { return v.empty() ? std::nan("") : median(v); };
  res.lut_gpu_ms = gpuMedian(lut_gpu), res.view_gpu_ms = gpuMedian(view_gpu), res.sky_gpu_ms = gpuMedian(sky_gpu);
  for (const auto& [name, v] : per_pass) res.pass_ms[name] = median(v);
  // The plan of the last frame: every pass, since the LUTs were invalidated before it.
  double evaluations = 0;
  for (const sky::PlannedPass& p : renderer.plan().passes) {
    res.samples[p.name] = p.samples_per_pixel;
    evaluations += static_cast<double>(p.samples_per_pixel) * invocations(p.name, s);
  }
  res.samples_amortized = evaluations / (static_cast<double>(kTimeWidth) * kTimeHeight);
}


ErrorStats errorRow(sky::Renderer& renderer, const Row& row, const std::vector<std::vector<double>>& ref) {
  std::vector<double> rel, signed_rel;
  size_t qi = 0;
  for (double alt : kGridAltitudes) {
    for (double sun : kGridSunZeniths) {
      sky::Scene s = row.scene;
      s.width = kGridW;
      s.height = kGridH;
      s.camera.projection = sky::Projection::Equirect;
      s.camera.altitude_m = alt;
      s.sun.zenith_deg = sun;
      renderer.setScene(s);
      renderer.renderFrame();
      const sky::Image img = renderer.readRadiance();
      for (int j = 0; j < kGridH; ++j) {
        for (int i = 0; i < kGridColumns; ++i, ++qi) {
          for (int c = 0; c < 3; ++c) {
            const double want = ref[qi][static_cast<size_t>(c)];
            const double got = img.at(i, j, c);
            // A NaN or negative pixel must not look accurate: it becomes an infinite error.
            const bool valid = std::isfinite(got) && got >= 0.0;
            signed_rel.push_back(valid ? (got - want) / want : INFINITY);
            rel.push_back(valid ? std::abs(got - want) / want : INFINITY);
          }
        }
      }
    }
  }
  return summarize(rel, signed_rel);
}

// ---------------------------------------------------------------------------------------------
// Output

std::string csvText(const std::vector<Result>& results, const sky::ContextInfo& info, int frames) {
  std::ostringstream o;
  o << "id,family,method,multiple_scattering,knob,"
       "transmittance_width,transmittance_height,transmittance_segments,multiple_scattering_size,"
       "multiple_scattering_steps,multiple_scattering_sqrt_directions,multiple_scattering_orders,"
       "multiple_scattering_higher_steps,multiple_scattering_higher_sqrt_directions,irradiance_width,"
       "irradiance_height,irradiance_steps,irradiance_sqrt_directions,sky_view_width,sky_view_height,"
       "sky_view_steps,per_pixel_steps,primary_steps,light_steps,width,height,frames,"
       "lut_ms,view_ms,sky_ms,total_ms,steady_ms,transmittance_lut_ms,multiple_scattering_lut_ms,"
       "irradiance_lut_ms,lut_gpu_ms,view_gpu_ms,sky_gpu_ms,transmittance_samples,"
       "multiple_scattering_samples,irradiance_samples,sky_view_samples,sky_samples,"
       "samples_per_pixel_amortized,err_median,err_p95,err_max,err_mean_signed,meets_accuracy_target,"
       "gl_errors,backend,gl_renderer\n";
  for (const Result& r : results) {
    const sky::Scene& s = r.row.scene;
    const sky::AtmosphereQuality& q = s.sky.quality;
    const bool brute = s.sky.method == sky::SkyMethod::BruteForce;
    const bool directional = s.sky.multiple_scattering == sky::MultipleScatteringModel::Directional;
    const bool sky_view = s.sky.method == sky::SkyMethod::Lut;
    // A knob is written only where it is in effect (brute force uses no LUT knob, the LUT rows
    // no march knob, Hillaire no order knob, the sky-view path no per-pixel steps and v.v.).
    const auto k = [](bool used, int v) { return used ? std::to_string(v) : std::string(); };
    const bool lut = !brute;
    o << csvField(r.row.id) << "," << r.row.family << "," << sky::skyMethodName(s.sky.method) << ","
      << (lut ? sky::multipleScatteringName(s.sky.multiple_scattering) : "") << "," << r.row.knob << ","
      << k(lut, q.transmittance_width) << "," << k(lut, q.transmittance_height) << ","
      << k(lut, q.transmittance_segments) << "," << k(lut, q.multiple_scattering_size) << ","
      << k(lut, q.multiple_scattering_steps) << "," << k(lut, q.multiple_scattering_sqrt_directions) << ","
      << k(lut && directional, q.multiple_scattering_orders) << ","
      << k(lut && directional, q.multiple_scattering_higher_steps) << ","
      << k(lut && directional, q.multiple_scattering_higher_sqrt_directions) << ","
      << k(lut, q.irradiance_width) << "," << k(lut, q.irradiance_height) << "," << k(lut, q.irradiance_steps)
      << "," << k(lut, q.irradiance_sqrt_directions) << "," << k(sky_view, q.sky_view_width) << ","
      << k(sky_view, q.sky_view_height) << "," << k(sky_view, q.sky_view_steps) << ","
      << k(lut && !sky_view, q.per_pixel_steps) << "," << k(brute, s.sky_march.primary_steps) << ","
      << k(brute, s.sky_march.light_steps) << "," << kTimeWidth << "," << kTimeHeight << "," << frames << ","
      << num(r.lut_ms) << "," << num(r.view_ms) << "," << num(r.sky_ms) << "," << num(r.total_ms) << ","
      << num(r.steady_ms) << ",";
    for (const char* p : {"transmittance_lut", "multiple_scattering_lut", "irradiance_lut"}) {
      const auto it = r.pass_ms.find(p);
      o << num(it == r.pass_ms.end() ? 0.0 : it->second) << ",";
    }
    const auto gpu = [](double ms) { return std::isnan(ms) ? std::string() : num(ms); };  // empty: unavailable
    o << gpu(r.lut_gpu_ms) << "," << gpu(r.view_gpu_ms) << "," << gpu(r.sky_gpu_ms) << ",";
    for (const char* p : {"transmittance_lut", "multiple_scattering_lut", "irradiance_lut", "sky_view_lut"}) {
      const auto it = r.samples.find(p);
      o << (it == r.samples.end() ? 0 : it->second) << ",";
    }
    const auto sky_it = r.samples.find(brute ? "brute_force_sky" : "sky");
    o << (sky_it == r.samples.end() ? 0 : sky_it->second) << "," << num(r.samples_amortized) << ","
      << num(r.err.median) << "," << num(r.err.p95) << "," << num(r.err.max) << "," << num(r.err.mean_signed)
      << "," << (r.meets_target ? 1 : 0) << "," << r.gl_errors << "," << csvField(info.backend) << ","
      << csvField(info.renderer) << "\n";
  }
  return o.str();
}

void printMarkdown(const std::vector<Result>& results, const sky::ContextInfo& info, int frames) {
  std::printf("\nsky-bench: %s, %s; %dx%d perspective, default camera; wall ms after glFinish, median of %d "
              "frame(s), every LUT rebuilt each frame; error against the all-orders reference (%d directions "
              "x 3 channels)\n\n",
              info.backend.c_str(), info.renderer.c_str(), kTimeWidth, kTimeHeight, frames,
              kGridColumns * kGridH * 15);
  std::printf("| configuration | LUT ms | per-view ms | sky ms | view+sky ms | samples/px (sky) | samples/px (all) "
              "| median | p95 | max | mean |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Result& r : results) {
    const bool brute = r.row.scene.sky.method == sky::SkyMethod::BruteForce;
    const auto sky_it = r.samples.find(brute ? "brute_force_sky" : "sky");
    const std::string what = r.row.knob == "preset" || r.row.family == "brute_force" || r.row.family == "per_pixel"
                                 ? r.row.id
                                 : r.row.id + " (" + r.row.knob + ")";
    std::printf("| %s | %s | %s | %s | %s | %lld | %s | %s%% | %s%% | %s%% | %+.2f%% |\n", what.c_str(),
                fixed(r.lut_ms, 1).c_str(), fixed(r.view_ms, 1).c_str(), fixed(r.sky_ms, 1).c_str(),
                fixed(r.steady_ms, 1).c_str(), sky_it == r.samples.end() ? 0LL : sky_it->second,
                fixed(r.samples_amortized, 0).c_str(), fixed(100 * r.err.median, 2).c_str(),
                fixed(100 * r.err.p95, 2).c_str(), fixed(100 * r.err.max, 2).c_str(), 100 * r.err.mean_signed);
  }
}

// The targets against this run's numbers (rows missing in --quick are skipped).
void printHeadlines(const std::vector<Result>& results) {
  const auto find = [&](const std::string& id) -> const Result* {
    for (const Result& r : results) {
      if (r.row.id == id) return &r;
    }
    return nullptr;
  };
  const auto yes = [](bool b) { return b ? "met" : "NOT met"; };
  std::printf("\nHeadlines:\n");
  const Result* d = find("D def");
  if (!d) return;
  std::printf("- accuracy (directional, default knobs): median %.2f%%, p95 %.2f%%, max %.2f%% "
              "(target 1 / 3 / 6%%): %s\n",
              100 * d->err.median, 100 * d->err.p95, 100 * d->err.max, yes(d->meets_target));
  std::printf("- all atmosphere LUTs rebuilt: %.1f ms (target < 50 ms): %s\n", d->lut_ms, yes(d->lut_ms < 50));
  std::printf("- per-view LUT + sky pass: %.1f ms + %.1f ms = %.1f ms (target < 15 ms): %s\n", d->view_ms,
              d->sky_ms, d->steady_ms, yes(d->steady_ms < 15));
  std::printf("- LUT-path sky pass: %.1f ms (Bruneton's per-pixel sky term here: 4.1 ms): %s\n", d->sky_ms,
              yes(d->sky_ms <= 4.1));
  if (const Result* pp = find("PP 32")) {
    std::printf("- per-pixel march sky pass (32 steps): %.1f ms (vs 4.1 ms): %s\n", pp->sky_ms,
                yes(pp->sky_ms <= 4.1));
  }
  for (const Result& b : results) {
    if (b.row.family != "brute_force") continue;
    const bool not_worse = d->err.median <= b.err.median && d->err.p95 <= b.err.p95 && d->err.max <= b.err.max;
    std::printf("- vs %s (%.0f ms, p95 %.1f%%): LUT frame view+sky %.1fx cheaper, with every LUT rebuilt "
                "%.1fx; error %s (target >= 10x at equal or lower error): %s\n",
                b.row.id.c_str(), b.sky_ms, 100 * b.err.p95, b.sky_ms / d->steady_ms, b.sky_ms / d->total_ms,
                not_worse ? "equal or lower" : "HIGHER", yes(not_worse && b.sky_ms >= 10 * d->steady_ms));
  }
  if (const Result* b = find("BF 32x8")) {
    std::printf("- all LUTs rebuilt (%.1f ms) vs one 640x360 sky frame: brute force 32x8 %.1f ms: %s; "
                "LUT path view+sky %.1f ms: %s\n",
                d->lut_ms, b->sky_ms, yes(d->lut_ms < b->sky_ms), d->steady_ms, yes(d->lut_ms < d->steady_ms));
  }
  const Result* cheapest = nullptr;
  for (const Result& r : results) {
    if (r.meets_target && r.row.scene.sky.method == sky::SkyMethod::Lut && (!cheapest || r.total_ms < cheapest->total_ms)) {
      cheapest = &r;
    }
  }
  if (cheapest) {
    std::printf("- cheapest LUT-path row at the accuracy target (frame with every LUT rebuilt): %s, LUTs %.1f ms, "
                "view %.1f ms, sky %.1f ms, p95 %.2f%%\n",
                cheapest->row.id.c_str(), cheapest->lut_ms, cheapest->view_ms, cheapest->sky_ms, 100 * cheapest->err.p95);
    for (const Result& b : results) {
      if (b.row.family != "brute_force") continue;
      std::printf("  vs %s (%.0f ms): view+sky %.1fx cheaper, with every LUT rebuilt %.1fx\n", b.row.id.c_str(),
                  b.sky_ms, b.sky_ms / cheapest->steady_ms, b.sky_ms / cheapest->total_ms);
    }
  }
}

int run(int argc, char** argv) {
  sky::cli::Flags args("sky-bench", kUsage, kDescription);
  args.addChoice("--backend", {"egl", "osmesa"}, "EGL surfaceless (device platform as fallback) or OSMesa", "egl");
  args.addOutput("--out", "FILE.csv", {".csv"}, "CSV file to write", false);
  args.addOutput("--plot", "FILE.png", {".png"}, "PNG plot to write: error p95 against frame time", false);
  args.addInteger("--frames", "N", 1, 1000, "timed frames per row; medians are reported [1, 1000]", "5, --quick 2");
  args.addToggle("--quick", "4 rows (BF 32x8, H def, D def, D low; --clouds: 3), 2 frames each");
  args.addToggle("--clouds", "the cloud knobs instead (default --out docs/bench/clouds.csv)");
  args.addToggle("--extremes", "the extreme table on both backends, Markdown on stdout (default --frames 3)");
  args.addToggle("--cached-reference-only",
                 "--extremes: report the cases whose reference is not cached yet without computing it");
  if (!args.parse(argc, argv)) return 0;
  if (args.has("--cached-reference-only") && !args.has("--extremes")) {
    throw UsageError("--cached-reference-only applies to --extremes only");
  }
  if (args.has("--extremes")) {
    for (const char* f : {"--clouds", "--out", "--plot", "--quick", "--backend"}) {
      if (args.has(f)) throw UsageError(std::string(f) + " cannot be combined with --extremes (it runs both backends)");
    }
    std::string command = "sky-bench";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    const int problems =
        runExtremesBench({static_cast<int>(args.integer("--frames", 3)), command, args.has("--cached-reference-only")});
    if (problems) std::fprintf(stderr, "sky-bench --extremes: %d problem(s): non-finite values, GL errors or failed runs\n", problems);
    return problems ? 1 : 0;
  }
  const sky::Backend backend = sky::parseBackend(args.text("--backend", "egl"));
  const bool quick = args.has("--quick");
  const bool clouds = args.has("--clouds");
  const std::string out = args.text("--out", clouds ? SKY_BENCH_CLOUD_OUT : SKY_BENCH_DEFAULT_OUT);
  const std::string plot = args.text("--plot", std::filesystem::path(out).replace_extension(".png").string());
  // gnuplot receives the paths inside single quotes.
  for (const std::string& p : {out, plot}) {
    if (p.find('\'') != std::string::npos) throw UsageError(p + ": must not contain a quote");
  }
  std::vector<std::pair<std::string, std::string>> defaults;  // the outputs not named by a flag
  if (!args.has("--out")) defaults.emplace_back("--out (default)", out);
  if (!args.has("--plot")) defaults.emplace_back("--plot (default)", plot);
  args.checkOutputs(defaults);
  const int frames = static_cast<int>(args.integer("--frames", quick ? 2 : 5));

  auto context = sky::createOffscreenContext(backend);
  const sky::ContextInfo& info = context->info();
  std::fprintf(stderr, "sky-bench: %s, %s (%s)\n", info.backend.c_str(), info.renderer.c_str(), info.version.c_str());
  if (clouds) {
    const int problems = runCloudBench(*context, {quick, frames, out, plot});
    if (problems) std::fprintf(stderr, "sky-bench --clouds: %d failed row(s) or GL error(s)\n", problems);
    return problems ? 1 : 0;
  }
  const auto ref = sky::test::referenceRadiance(sky::loadChannelAtmosphere("earth", ""), sky::test::accuracyQueries(), kReferenceName);

  sky::Renderer renderer(*context);
  const std::vector<Row> rows = benchRows(quick);
  std::vector<Result> results;
  int failed = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    Result res;
    res.row = rows[i];
    const int errors_before = context->glErrorCount();
    try {
      timeRow(renderer, res, frames);
      res.err = errorRow(renderer, res.row, ref);
    } catch (const std::exception& e) {
      // One bad row (a plan the driver refuses, say) must not lose the others' minutes.
      std::fprintf(stderr, "sky-bench: row '%s' failed: %s\n", rows[i].id.c_str(), e.what());
      ++failed;
      continue;
    }
    res.gl_errors = context->glErrorCount() - errors_before;
    res.meets_target = res.err.median <= kTargetMedian && res.err.p95 <= kTargetP95 && res.err.max <= kTargetMax;
    std::fprintf(stderr,
                 "[%2zu/%zu] %-12s LUTs %8.1f ms  view %7.1f ms  sky %8.1f ms | error median %6.2f%%  p95 %6.2f%%  "
                 "max %6.2f%%%s\n",
                 i + 1, rows.size(), res.row.id.c_str(), res.lut_ms, res.view_ms, res.sky_ms, 100 * res.err.median,
                 100 * res.err.p95, 100 * res.err.max, res.gl_errors ? "  GL ERRORS" : "");
    results.push_back(std::move(res));
  }
  if (results.empty()) throw std::runtime_error("every row failed");
  writeFileAtomically(out, csvText(results, info, frames));
  writePlot(out, plot, SKY_BENCH_PLOT_SCRIPT);
  printMarkdown(results, info, frames);
  printHeadlines(results);
  std::printf("\nwrote %s and %s\n", out.c_str(), plot.c_str());
  int gl_errors = 0;
  for (const Result& r : results) gl_errors += r.gl_errors;
  if (gl_errors || failed) {
    std::fprintf(stderr, "sky-bench: %d GL error(s), %d failed row(s)\n", gl_errors, failed);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sky::cli::runTool("sky-bench", run, argc, argv); }
