#include "cloud_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bench_io.h"
#include "cloud_layer_error.h"
#include "cloud_reference_cache.h"
#include "cloud_reference_scenes.h"
#include "sky/renderer.h"

namespace sky::bench {
namespace {

constexpr int kErrorWidth = 160, kErrorHeight = 90;  // the reference image's size
constexpr int kTimeWidth = 320, kTimeHeight = 180;   // the timing frame
const char* kReferenceName = "clouds-single-160x90";

struct CloudRow {
  std::string id, knob;
  CloudQuality quality;
  int accumulate = 1;  // static frames before the error is read (reprojection: >= N)
};

struct CloudResult {
  CloudRow row;
  double cloud_ms = 0, march_ms = 0, shadow_ms = 0, resolve_ms = 0;  // medians per frame
  long long samples = 0;  // density samples per full-resolution pixel per frame (plan)
  test::CloudLayerError err;
  int gl_errors = 0;
};

std::vector<CloudRow> cloudRows(bool quick) {
  const CloudQuality def;  // 64 view steps, 6 light steps, light march, full resolution
  std::vector<CloudRow> rows;
  const auto row = [&](const std::string& id, const std::string& knob, const std::function<void(CloudQuality&)>& set,
                       int accumulate = 1) {
    CloudQuality q = def;
    set(q);
    rows.push_back({id, knob, q, accumulate});
  };
  row("C def", "default", [](CloudQuality&) {});
  row("C rp16 x16", "reprojection", [](CloudQuality& q) { q.reprojection = true, q.reprojection_pixels = 16; }, 16);
  row("C s32", "steps", [](CloudQuality& q) { q.steps = 32; });
  if (quick) return rows;
  row("C rp16 x1", "reprojection", [](CloudQuality& q) { q.reprojection = true, q.reprojection_pixels = 16; }, 1);
  row("C rp16 x32", "reprojection", [](CloudQuality& q) { q.reprojection = true, q.reprojection_pixels = 16; }, 32);
  row("C rp4 x4", "reprojection", [](CloudQuality& q) { q.reprojection = true, q.reprojection_pixels = 4; }, 4);
  for (int steps : {16, 128, 256, 512}) row("C s" + std::to_string(steps), "steps", [=](CloudQuality& q) { q.steps = steps; });
  for (int light : {2, 12, 24, 48})
    row("C l" + std::to_string(light), "light_steps", [=](CloudQuality& q) { q.light_steps = light; });
  row("C s512 l48", "steps x light_steps", [](CloudQuality& q) { q.steps = 512, q.light_steps = 48; });
  row("C shadow256", "shadow_map", [](CloudQuality& q) { q.shadow_map = true, q.shadow_map_size = 256; });
  row("C shadow512", "shadow_map", [](CloudQuality& q) { q.shadow_map = true, q.shadow_map_size = 512; });
  row("C half", "resolution_scale", [](CloudQuality& q) { q.resolution_scale = 0.5; });
  row("C compute", "pass", [](CloudQuality& q) { q.pass = CloudPass::Compute; });
  return rows;
}

Scene rowScene(const CloudRow& row, int width, int height) {
  Scene s = test::singleScatteringCloudScene(width, height);
  s.clouds.quality = row.quality;
  return s;
}

bool perFrameCloudPass(std::string_view name) {
  return name.rfind("cloud_", 0) == 0 && name != "cloud_noise" && name != "cloud_weather";
}

void timeCloudRow(Renderer& renderer, CloudResult& res, int frames) {
  renderer.setScene(rowScene(res.row, kTimeWidth, kTimeHeight));
  renderer.renderFrame();  // warm-up: shaders, volumes, targets
  std::vector<double> total, march, shadow, resolve;
  for (int f = 0; f < frames; ++f) {
    double t = 0, m = 0, sh = 0, r = 0;
    for (const PassTime& p : renderer.renderFrame()) {
      if (!perFrameCloudPass(p.name)) continue;
      t += p.cpu_ms;
      if (p.name == "cloud_march") m += p.cpu_ms;
      else if (p.name == "cloud_shadow_map") sh += p.cpu_ms;
      else if (p.name == "cloud_reprojection") r += p.cpu_ms;
    }
    total.push_back(t), march.push_back(m), shadow.push_back(sh), resolve.push_back(r);
  }
  res.cloud_ms = median(total), res.march_ms = median(march);
  res.shadow_ms = median(shadow), res.resolve_ms = median(resolve);
  res.samples = 0;
  for (const PlannedPass& p : renderer.plan().passes) {
    if (perFrameCloudPass(p.name)) res.samples += p.samples_per_pixel;
  }
}

void errorCloudRow(Renderer& renderer, CloudResult& res, const ref::CloudImage& ref) {
  const Scene s = rowScene(res.row, kErrorWidth, kErrorHeight);
  renderer.setScene(s);
  for (int f = 0; f < res.row.accumulate; ++f) renderer.renderFrame();
  res.err = test::cloudLayerError(renderer.readCloudLayer(), ref, s);
}

std::string cloudCsv(const std::vector<CloudResult>& results, const ContextInfo& info, int frames) {
  std::ostringstream o;
  o << "id,knob,steps,light_steps,shadow_map,shadow_map_size,resolution_scale,reprojection_pixels,pass,"
       "accumulated_frames,time_width,time_height,frames,cloud_ms,march_ms,shadow_ms,resolve_ms,samples_per_pixel,"
       "error_width,error_height,err_rmse,err_mean_signed,t_rmse,cloudy_pixels,gl_errors,backend,gl_renderer\n";
  for (const CloudResult& r : results) {
    const CloudQuality& q = r.row.quality;
    o << csvField(r.row.id) << "," << r.row.knob << "," << q.steps << "," << q.light_steps << ","
      << (q.shadow_map ? 1 : 0) << "," << (q.shadow_map ? std::to_string(q.shadow_map_size) : "") << ","
      << num(q.resolution_scale) << "," << (q.reprojection ? q.reprojection_pixels : 1) << ","
      << (q.pass == CloudPass::Compute ? "compute" : "fragment") << "," << r.row.accumulate << "," << kTimeWidth
      << "," << kTimeHeight << "," << frames << "," << num(r.cloud_ms) << "," << num(r.march_ms) << ","
      << num(r.shadow_ms) << "," << num(r.resolve_ms) << "," << r.samples << "," << kErrorWidth << ","
      << kErrorHeight << "," << num(r.err.rmse_rel) << "," << num(r.err.mean_signed) << "," << num(r.err.t_rmse)
      << "," << r.err.cloudy << "," << r.gl_errors << "," << csvField(info.backend) << ","
      << csvField(info.renderer) << "\n";
  }
  return o.str();
}

void printCloudTable(const std::vector<CloudResult>& results, const ContextInfo& info, int frames) {
  std::printf("\nsky-bench --clouds: %s, %s; cost at %dx%d (wall ms after glFinish, median of %d frame(s), per-frame "
              "cloud passes); error at %dx%d against the single-scattering CPU reference\n\n",
              info.backend.c_str(), info.renderer.c_str(), kTimeWidth, kTimeHeight, frames, kErrorWidth, kErrorHeight);
  std::printf("| configuration | cloud ms | march ms | shadow ms | resolve ms | samples/px | frames | rel. RMSE | mean "
              "| T_c RMSE |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const CloudResult& r : results) {
    std::printf("| %s | %s | %s | %s | %s | %lld | %d | %s%% | %+.2f%% | %.4f |\n", r.row.id.c_str(),
                fixed(r.cloud_ms, 1).c_str(), fixed(r.march_ms, 1).c_str(), fixed(r.shadow_ms, 1).c_str(),
                fixed(r.resolve_ms, 1).c_str(), r.samples, r.row.accumulate, fixed(100 * r.err.rmse_rel, 2).c_str(),
                100 * r.err.mean_signed, r.err.t_rmse);
  }
  const CloudResult *full = nullptr, *rp = nullptr;
  for (const CloudResult& r : results) {
    if (r.row.id == "C def") full = &r;
    if (r.row.id == "C rp16 x16") rp = &r;
  }
  if (full && rp && rp->cloud_ms > 0 && full->err.rmse_rel > 0) {
    const double cheaper = full->cloud_ms / rp->cloud_ms, ratio = rp->err.rmse_rel / full->err.rmse_rel;
    std::printf("\nHeadline: reprojected 1/16 march at %dx%d %.1fx cheaper per frame than the full-resolution march "
                "(target >= 8x): %s; its error after 16 static frames %.2f%% vs %.2f%%, %.2fx (target <= 1.5x): %s\n",
                kTimeWidth, kTimeHeight, cheaper, cheaper >= 8 ? "met" : "NOT met", 100 * rp->err.rmse_rel,
                100 * full->err.rmse_rel, ratio, ratio <= 1.5 ? "met" : "NOT met");
  }
}

// ---------------------------------------------------------------------------------------------
// The approximations of orders >= 2 and of the sky light (octaves, powder, ambient) against the
// full multiple-scattering reference (all orders, sun and ambient sky; unbiased path tracing).
// Reported, not gated. The reference is a Monte Carlo image, so the metrics average it: the
// signed error of the image mean (with its standard error), and the relative RMSE over 4x4-pixel
// blocks with the reference's noise variance subtracted.

constexpr int kFullWidth = 80, kFullHeight = 45, kFullSpp = 64;

struct ApproxRow {
  std::string id;
  int octaves = 1;
  double a = 0.5, b = 0.5, c = 0.5;
  bool ambient = true, powder = false;
};

struct ApproxError {
  double mean_rel = 0, mean_rel_se = 0, block_rmse_rel = 0;
};

Scene fullScene(const ApproxRow& r) {
  Scene s = test::singleScatteringCloudScene(kFullWidth, kFullHeight);
  s.clouds.ambient = r.ambient;
  s.clouds.ms_octaves = r.octaves;
  s.clouds.ms_attenuation = r.a, s.clouds.ms_contribution = r.b, s.clouds.ms_eccentricity = r.c;
  s.clouds.powder = r.powder;
  s.clouds.quality.steps = 128;
  s.clouds.quality.light_steps = 12;
  return s;
}

ApproxError approxError(const Image& gpu, const ref::CloudImage& ref) {
  ApproxError e;
  double sum_g = 0, sum_r = 0, var_r = 0;
  for (size_t k = 0; k < ref.radiance.size(); ++k) {
    sum_r += ref.radiance[k];
    var_r += ref.radiance_se[k] * ref.radiance_se[k];
  }
  for (int j = 0; j < ref.height; ++j)
    for (int i = 0; i < ref.width; ++i)
      for (int c = 0; c < 3; ++c) sum_g += gpu.at(i, j, c);
  e.mean_rel = (sum_g - sum_r) / sum_r;
  e.mean_rel_se = std::sqrt(var_r) / sum_r;
  double num = 0, den = 0, noise = 0;
  for (int bj = 0; bj + 4 <= ref.height; bj += 4) {
    for (int bi = 0; bi + 4 <= ref.width; bi += 4) {
      for (int c = 0; c < 3; ++c) {
        double g = 0, r = 0, v = 0;
        for (int j = bj; j < bj + 4; ++j) {
          for (int i = bi; i < bi + 4; ++i) {
            const size_t k = (static_cast<size_t>(j) * ref.width + i) * 3 + c;
            g += gpu.at(i, j, c) / 16, r += ref.radiance[k] / 16;
            v += ref.radiance_se[k] * ref.radiance_se[k] / 256;
          }
        }
        num += (g - r) * (g - r), den += r * r, noise += v;
      }
    }
  }
  e.block_rmse_rel = std::sqrt(std::max(num - noise, 0.0) / den);
  return e;
}

std::vector<ApproxRow> approxRows() {
  std::vector<ApproxRow> rows = {{"single, no ambient", 1, 0.5, 0.5, 0.5, false, false},
                                 {"single + ambient", 1},
                                 {"3 octaves (0.5, 0.5, 0.5)", 3},
                                 {"3 octaves + powder", 3, 0.5, 0.5, 0.5, true, true},
                                 {"5 octaves (0.5, 0.5, 0.5)", 5}};
  // The same cost (3 octaves), Wrenninge's a (extinction) and b (contribution) refitted.
  for (double a : {0.25, 0.5}) {
    for (double b : {0.7, 0.85}) {
      char id[64];
      std::snprintf(id, sizeof id, "3 octaves (%.2f, %.2f, 0.5)", a, b);
      rows.push_back({id, 3, a, b, 0.5});
    }
  }
  return rows;
}

void approximationTable(Renderer& renderer) {
  ref::CloudImageOptions o;
  o.mode = ref::CloudImageMode::Full;
  o.spp = kFullSpp;
  const ApproxRow base;
  const Scene ref_scene = fullScene(base);  // the reference reads the model, not the GPU knobs
  const ref::CloudImage ref = test::cloudReferenceImage(ref_scene, o, "clouds-full-80x45");
  std::printf("\nApproximations against the full multiple-scattering reference (%dx%d, %d paths per pixel, %.0f s; "
              "sun + ambient sky; GPU 128 x 12 steps):\n\n"
              "| approximation | image mean | block RMSE (4x4, noise removed) |\n|---|---:|---:|\n",
              kFullWidth, kFullHeight, kFullSpp, ref.seconds);
  for (const ApproxRow& r : approxRows()) {
    renderer.setScene(fullScene(r));
    renderer.renderFrame();
    const ApproxError e = approxError(renderer.readCloudLayer(), ref);
    std::printf("| %s | %+.1f%% +- %.1f%% | %.1f%% |\n", r.id.c_str(), 100 * e.mean_rel, 100 * e.mean_rel_se,
                100 * e.block_rmse_rel);
  }
}

}  // namespace

int runCloudBench(Context& context, const CloudBenchOptions& options) {
  const ref::CloudImage ref = test::cloudReferenceImage(test::singleScatteringCloudScene(kErrorWidth, kErrorHeight),
                                                        test::singleScatteringReferenceOptions(), kReferenceName);
  Renderer renderer(context);
  const std::vector<CloudRow> rows = cloudRows(options.quick);
  std::vector<CloudResult> results;
  int failed = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    CloudResult res;
    res.row = rows[i];
    const int errors_before = context.glErrorCount();
    try {
      timeCloudRow(renderer, res, options.frames);
      errorCloudRow(renderer, res, ref);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sky-bench --clouds: row '%s' failed: %s\n", rows[i].id.c_str(), e.what());
      ++failed;
      continue;
    }
    res.gl_errors = context.glErrorCount() - errors_before;
    std::fprintf(stderr, "[%2zu/%zu] %-12s clouds %8.1f ms  %5lld samples/px | RMSE %6.2f%%%s\n", i + 1, rows.size(),
                 res.row.id.c_str(), res.cloud_ms, res.samples, 100 * res.err.rmse_rel,
                 res.gl_errors ? "  GL ERRORS" : "");
    results.push_back(std::move(res));
  }
  if (results.empty()) throw std::runtime_error("every cloud row failed");
  if (!options.quick) approximationTable(renderer);
  writeFileAtomically(options.csv, cloudCsv(results, context.info(), options.frames));
  writePlot(options.csv, options.png, SKY_BENCH_CLOUD_PLOT_SCRIPT);
  printCloudTable(results, context.info(), options.frames);
  std::printf("\nwrote %s and %s\n", options.csv.c_str(), options.png.c_str());
  int gl_errors = 0;
  for (const CloudResult& r : results) gl_errors += r.gl_errors;
  return failed + gl_errors;
}

}  // namespace sky::bench
