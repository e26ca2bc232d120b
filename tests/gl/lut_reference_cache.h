#pragma once
// CPU reference bakes of the runtime LUTs for the GL LUT tests (multiple_scattering_lut_test,
// irradiance_lut_test, sky_view_lut_test), cached on disk in the build tree like
// tests/support/reference_cache: the first of the three test processes to run builds one
// converged orders solver (~75 s precompute on 2 shared cores), bakes all three LUTs of the
// spec with it and writes them as EXR (the `sky-ref lut` files); the others, the second backend
// and reruns read the files. An flock on a lock file serialises concurrent test processes
// (ctest -j), so the precompute runs once per build tree and spec. The key hashes the
// atmosphere (as JSON), the solver options, the LUT sizes, the quadrature and a bake version.
//
// Quality: SKY_LUT_TEST_QUALITY=default compares at the engine's default LUT sizes (slow: the
// first run bakes for 13 min on 2 shared cores, see docs/luts.md); otherwise the small test sizes.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glad/gl.h>

#include "sky/model/atmosphere_file.h"
#include "sky/model/lut_mapping.h"
#include "reference/irradiance_lut.h"
#include "reference/lut_file.h"
#include "reference/multiple_scattering_lut.h"
#include "reference/scattering_orders.h"
#include "reference/sky_view_lut.h"
#include "sky/scene.h"

namespace sky::test {

struct SkyViewCase {
  double altitude_m, sun_zenith_deg;
};

struct LutTestSpec {
  bool default_quality = false;
  AtmosphereQuality gpu;  // the Renderer's LUT quality; the bakes use its sizes
  ref::ShQuadrature ms_quadrature;
  std::vector<SkyViewCase> sky_views;
};

inline LutTestSpec lutTestSpec() {
  const char* q = std::getenv("SKY_LUT_TEST_QUALITY");
  LutTestSpec s;
  s.default_quality = q && std::string(q) == "default";
  s.sky_views = {{100.0, 30.0}, {1000.0, 80.0}, {10000.0, 94.0}};
  s.ms_quadrature = {8, 12};  // 2 x 8 cosines x 12 azimuths: 2e-4 of c_0 at noon (docs/luts.md)
  if (!s.default_quality) {
    s.gpu.multiple_scattering_size = 8;
    s.gpu.irradiance_width = 8;
    s.gpu.irradiance_height = 4;
    s.gpu.sky_view_width = 48;
    s.gpu.sky_view_height = 28;  // even: no texel row sits exactly on the horizon (v = 0.5)
  }
  return s;
}

struct LutReference {
  ref::LutImage multiple_scattering, irradiance;
  std::vector<ref::LutImage> sky_view;
  bool from_cache = false;
};

inline uint64_t lutCacheHash(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The converged solver (all orders to 0.1%, the default grid) with a coarser quadrature along each
// query's own ray: 4 Gauss-Legendre points between levels 0.5 scale heights (<= 4 km) apart, pieces
// <= 20 km (defaults: 8 points, 0.25 H, 2 km, 10 km). Measured over 400 random queries
// (h in [0, 60 km], sun zenith [0, 99 deg], any direction): 3.7x faster, max relative difference
// 3.6e-4 where L > 1e-6 (docs/luts.md) -- far below the GPU errors these tests measure.
inline ref::OrdersOptions lutReferenceSolverOptions() {
  ref::OrdersOptions o;
  o.query.gauss_points = 4;
  o.query.level_fraction = 0.5;
  o.query.max_level_step_m = 4000;
  o.query.max_segment_m = 20000;
  return o;
}

inline LutReference lutReference(const ref::Atmosphere& atm, const LutTestSpec& spec) {
  const AtmosphereQuality& q = spec.gpu;
  std::ostringstream key;
  key.precision(17);
  const ref::GridResolution grid = lutReferenceSolverOptions().grid;  // the solver's grid is part of the key
  key << ref::atmosphereToJson(atm).dump() << "|lut-bake-v3|orders-all-query-4gl-0.5H r" << ref::kOrdersSolverRevision << "|grid " << grid.n_r << ","
      << grid.n_mu_s << "," << grid.n_mu_half << "," << grid.n_phi << "," << grid.twilight_node_share << ","
      << grid.twilight_knee_deg << "," << grid.mu_distance_share << "|ms " << q.multiple_scattering_size
      << " quad " << spec.ms_quadrature.cosines_per_side << "x" << spec.ms_quadrature.azimuths << "|irr "
      << q.irradiance_width << "x" << q.irradiance_height << "|sky " << q.sky_view_width << "x" << q.sky_view_height;
  for (const SkyViewCase& c : spec.sky_views) key << ";" << c.altitude_m << "," << c.sun_zenith_deg;
  // The texels' coordinates through the LUT maps (lut_mapping.glsl) are part of the key too, so a
  // change of a map re-bakes instead of comparing the GPU's texels with stale positions.
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m;
  // Sum over the texel centres of a map's (x, y) from uv; x weighted by `x_weight` (radii in m).
  auto mapPrint = [](int w, int h, double x_weight, auto map) {
    double sum = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const model::lut::vec2 p = map(model::lut::vec2{(x + 0.5) / w, (y + 0.5) / h}, model::lut::vec2{w, h});
        sum += p.x * x_weight + p.y * (x + 1);
      }
    return sum;
  };
  const double r_sky = Rg + (spec.sky_views.empty() ? 0.0 : spec.sky_views[0].altitude_m);  // first case's camera
  auto skyView = [&](model::lut::vec2 uv, model::lut::vec2 size) {
    return model::lut::skyViewZenithAzimuthFromUv(Rg, r_sky, uv, size);
  };
  auto multipleScattering = [&](model::lut::vec2 uv, model::lut::vec2 size) {
    return model::lut::multipleScatteringHMuSFromUv(Rg, Rt, uv, size);
  };
  auto transmittance = [&](model::lut::vec2 uv, model::lut::vec2 size) {
    return model::lut::transmittanceRMuFromUv(Rg, Rt, uv, size);
  };
  key << "|maps " << mapPrint(q.sky_view_width, q.sky_view_height, 1.0, skyView) << ","
      << mapPrint(q.multiple_scattering_size, q.multiple_scattering_size, 1e-6, multipleScattering) << ","
      << mapPrint(q.irradiance_width, q.irradiance_height, 1e-6, multipleScattering) << ","
      << mapPrint(q.transmittance_width, q.transmittance_height, 1e-6, transmittance);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(lutCacheHash(key.str())));
  const std::filesystem::path dir(SKY_REFERENCE_CACHE_DIR);
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / ("lut-" + atm.name + "-" + hex)).string();
  const std::vector<std::string> wl = ref::wavelengthChannelNames(atm.wavelengths_nm);
  const std::vector<std::string> sh = ref::multipleScatteringChannelNames(atm.wavelengths_nm);
  auto skyPath = [&](size_t i) { return stem + "-sky_view" + std::to_string(i) + ".exr"; };

  const int lock = ::open((stem + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);  // released when the process closes it
  LutReference out;
  bool complete = std::filesystem::exists(stem + "-irradiance.exr") &&
                  std::filesystem::exists(stem + "-multiple_scattering.exr");
  for (size_t i = 0; i < spec.sky_views.size(); ++i) complete = complete && std::filesystem::exists(skyPath(i));
  if (complete) {
    out.multiple_scattering = ref::readLutExr(stem + "-multiple_scattering.exr", sh);
    out.irradiance = ref::readLutExr(stem + "-irradiance.exr", wl);
    for (size_t i = 0; i < spec.sky_views.size(); ++i) out.sky_view.push_back(ref::readLutExr(skyPath(i), wl));
    out.from_cache = true;
  } else {
    const ref::ScatteringOrdersSolver solver(atm, lutReferenceSolverOptions());
    std::printf("reference: %d orders, precompute %.1f s\n", solver.report().orders,
                solver.report().precompute_seconds);
    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&](const char* what) {
      const auto t1 = std::chrono::steady_clock::now();
      std::printf("reference: %s baked in %.1f s\n", what, std::chrono::duration<double>(t1 - t0).count());
      t0 = t1;
    };
    out.multiple_scattering = ref::bakeMultipleScatteringLut(solver, q.multiple_scattering_size, spec.ms_quadrature);
    lap("multiple_scattering_lut");
    out.irradiance = ref::bakeIrradianceLut(solver, q.irradiance_width, q.irradiance_height);
    lap("irradiance_lut");
    for (const SkyViewCase& c : spec.sky_views)
      out.sky_view.push_back(ref::bakeSkyViewLut(solver, q.sky_view_width, q.sky_view_height, c.altitude_m,
                                                 c.sun_zenith_deg * 3.14159265358979323846 / 180.0));
    lap("sky_view_lut (all cases)");
    ref::writeLutExr(stem + "-multiple_scattering.exr", out.multiple_scattering, sh, {{"lut", "multiple_scattering"}});
    ref::writeLutExr(stem + "-irradiance.exr", out.irradiance, wl, {{"lut", "irradiance"}});
    for (size_t i = 0; i < spec.sky_views.size(); ++i)
      ref::writeLutExr(skyPath(i), out.sky_view[i], wl, {{"lut", "sky_view"}});
  }
  if (lock >= 0) ::close(lock);
  return out;
}

// The GPU LUT texture as floats: all layers, layer-major, rows from texel row 0, RGBA.
inline std::vector<float> readLutTexture(GLuint texture, int width, int height, int layers = 1) {
  std::vector<float> px(static_cast<size_t>(width) * height * layers * 4);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)), px.data());
  return px;
}

// The irradiance LUT holds ln E per channel (shaders/atmosphere/irradiance_lut.comp): E = exp(rgb).
inline std::vector<float> decodeLogLut(std::vector<float> px) {
  for (size_t i = 0; i < px.size(); ++i) {
    if (i % 4 != 3) px[i] = static_cast<float>(std::exp(static_cast<double>(px[i])));
  }
  return px;
}

// The directional multiple-scattering LUT holds per texel ln c_0 in layer 0 and c_k / c_0 in
// layers 1..9 (shaders/atmosphere/sh_encoding.glsl): back to the coefficients c_k.
inline std::vector<float> decodeShLut(std::vector<float> px, int width, int height, int layers) {
  const size_t layer = static_cast<size_t>(width) * height * 4;
  for (size_t i = 0; i < layer; ++i) {
    if (i % 4 == 3) continue;
    const double c0 = std::exp(static_cast<double>(px[i]));
    px[i] = static_cast<float>(c0);
    for (int k = 1; k < layers; ++k) px[k * layer + i] = static_cast<float>(c0 * px[k * layer + i]);
  }
  return px;
}

struct ErrorStats {
  double median = 0, p95 = 0, max = 0;
  size_t count = 0;
};

inline ErrorStats summarizeErrors(std::vector<double> e) {
  ErrorStats s;
  s.count = e.size();
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  s.median = e[e.size() / 2];
  s.p95 = e[static_cast<size_t>(0.95 * static_cast<double>(e.size() - 1))];
  s.max = e.back();
  return s;
}

inline void printErrors(const char* what, const ErrorStats& s) {
  std::printf("%s: %zu values, relative error median %.2e, p95 %.2e, max %.2e\n", what, s.count, s.median, s.p95,
              s.max);
}

}  // namespace sky::test
