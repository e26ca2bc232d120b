// SCRATCH (not to be committed): twilight diagnostics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "reference/single_scattering.h"
#include "reference/gauss_legendre.h"
#include "reference_queries.h"
#include "sky/renderer.h"
#include "gl/gl.h"

namespace sky::test {
namespace {

class ScratchTwilight : public GlTest {};

std::vector<std::pair<double, double>> casesFromEnv() {
  std::vector<std::pair<double, double>> out;
  const char* e = std::getenv("CASES");
  std::string s = e ? e : "0:96";
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double a, b;
    std::sscanf(item.c_str(), "%lf:%lf", &a, &b);
    out.push_back({a, b});
  }
  return out;
}

TEST_F(ScratchTwilight, Report) {
  const int W = std::getenv("W") ? std::atoi(std::getenv("W")) : 36, H = std::getenv("H") ? std::atoi(std::getenv("H")) : 36;
  const bool ss_only = std::getenv("SS") != nullptr;
  const bool rows = std::getenv("ROWS") != nullptr;
  const auto cases = casesFromEnv();
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  Renderer renderer(glContext());
  std::vector<std::vector<double>> all_ref;
  if (!ss_only) {
    std::vector<ReferenceQuery> q;
    std::string name = "scratch";
    for (auto [alt, sun] : cases) {
      for (int j = 0; j < H; ++j)
        for (int i = 0; i < W / 2; ++i) q.push_back({alt, sun, 180.0 * (j + 0.5) / H, 360.0 * (i + 0.5) / W});
      name += "-" + std::to_string(static_cast<int>(alt)) + "_" + std::to_string(static_cast<int>(sun));
    }
    all_ref = referenceRadiance(atm, q, name);
  }
  size_t case_index = 0;
  for (auto [alt, sun] : cases) {
    std::vector<ReferenceQuery> q;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W / 2; ++i) q.push_back({alt, sun, 180.0 * (j + 0.5) / H, 360.0 * (i + 0.5) / W});
    std::vector<std::vector<double>> ref;
    const size_t n_case = q.size();
    if (ss_only) {
      char name[256];
      std::snprintf(name, sizeof name, "/tmp/i11/ss-%g-%g-%dx%d.txt", alt, sun, W, H);
      std::ifstream in(name);
      if (in) {
        for (size_t k = 0; k < q.size(); ++k) {
          std::vector<double> v(3);
          in >> v[0] >> v[1] >> v[2];
          ref.push_back(v);
        }
      } else {
        std::ofstream o(name);
        o.precision(17);
        constexpr double kDeg = std::numbers::pi / 180;
        for (auto& r : q) {
          auto s = ref::singleScattering(atm, {r.altitude_m, r.sun_zenith_deg * kDeg, r.view_zenith_deg * kDeg, r.view_azimuth_deg * kDeg});
          ref.push_back(s.radiance);
          o << s.radiance[0] << " " << s.radiance[1] << " " << s.radiance[2] << "\n";
        }
      }
    } else {
      ref.assign(all_ref.begin() + static_cast<long>(case_index * n_case), all_ref.begin() + static_cast<long>((case_index + 1) * n_case));
    }
    ++case_index;
    Scene s;
    s.width = W;
    s.height = H;
    s.camera.projection = Projection::Equirect;
    s.camera.altitude_m = alt;
    s.sun.zenith_deg = sun;
    s.sky.sun_disc = false;
    if (std::getenv("MS")) s.sky.quality.multiple_scattering_size = std::atoi(std::getenv("MS"));
    if (std::getenv("SVW")) s.sky.quality.sky_view_width = std::atoi(std::getenv("SVW"));
    if (std::getenv("SVH")) s.sky.quality.sky_view_height = std::atoi(std::getenv("SVH"));
    if (std::getenv("SVS")) s.sky.quality.sky_view_steps = std::atoi(std::getenv("SVS"));
    if (std::getenv("PPS")) s.sky.quality.per_pixel_steps = std::atoi(std::getenv("PPS"));
    if (std::getenv("PP")) s.sky.method = SkyMethod::PerPixel;
    if (std::getenv("MSS")) s.sky.quality.multiple_scattering_steps = std::atoi(std::getenv("MSS"));
    if (std::getenv("MSD")) s.sky.quality.multiple_scattering_sqrt_directions = std::atoi(std::getenv("MSD"));
    if (std::getenv("MSHS")) s.sky.quality.multiple_scattering_higher_steps = std::atoi(std::getenv("MSHS"));
    if (std::getenv("MSHD")) s.sky.quality.multiple_scattering_higher_sqrt_directions = std::atoi(std::getenv("MSHD"));
    if (std::getenv("MSO")) s.sky.quality.multiple_scattering_orders = std::atoi(std::getenv("MSO"));
    if (std::getenv("IRW")) s.sky.quality.irradiance_width = std::atoi(std::getenv("IRW"));
    if (std::getenv("IRD")) s.sky.quality.irradiance_sqrt_directions = std::atoi(std::getenv("IRD"));
    if (std::getenv("IRS")) s.sky.quality.irradiance_steps = std::atoi(std::getenv("IRS"));
    renderer.setScene(s);
    renderer.renderFrame();
    const Image img = renderer.readRadiance();
    double ref_max = 0;
    for (auto& v : ref) for (double x : v) ref_max = std::max(ref_max, x);
    std::vector<double> rel_sky, rel_ground, all;
    double ch_signed[2][3] = {{0, 0, 0}, {0, 0, 0}};
    int ch_n[2][3] = {{0, 0, 0}, {0, 0, 0}};
    const double R = atm.bottom_radius_m;
    const double horizon_zenith = 90 + std::acos(R / (R + alt)) * 180 / std::numbers::pi;
    size_t qi = 0;
    for (int j = 0; j < H; ++j) {
      const double zen = 180.0 * (j + 0.5) / H;
      const bool ground = zen > horizon_zenith;
      double row_max = 0, row_sum = 0, row_signed = 0;
      int row_n = 0;
      for (int i = 0; i < W / 2; ++i, ++qi) {
        for (int c = 0; c < 3; ++c) {
          const double want = ref[qi][static_cast<size_t>(c)];
          if (!(want > 1e-4 * ref_max)) continue;
          if (ss_only && ground) continue;
          const double got = img.at(i, j, c);
          const double e = std::abs(got - want) / want;
          (ground ? rel_ground : rel_sky).push_back(e);
          ch_signed[ground][c] += (got - want) / want;
          ++ch_n[ground][c];
          all.push_back(e);
          row_max = std::max(row_max, e);
          row_sum += e;
          row_signed += (got - want) / want;
          ++row_n;
        }
      }
      if (std::getenv("PIX") && j % 4 == 0) {
        for (int i = 0; i < W / 2; i += 3) {
          const size_t k = static_cast<size_t>(j * (W / 2) + i);
          std::printf("    pix j %d i %d: gpu %.4e %.4e %.4e ref %.4e %.4e %.4e\n", j, i, img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2), ref[k][0], ref[k][1], ref[k][2]);
        }
      }
      if (rows && row_n)
        std::printf("   row %2d zen %6.2f %s: mean %7.2f%% signed %+7.2f%% max %7.2f%%\n", j, zen, ground ? "G" : "S",
                    100 * row_sum / row_n, 100 * row_signed / row_n, 100 * row_max);
    }
    auto pr = [](const char* what, std::vector<double> v) {
      if (v.empty()) return;
      std::sort(v.begin(), v.end());
      std::printf("  %-6s n %4zu median %7.2f%% p95 %7.2f%% max %7.2f%%\n", what, v.size(), 100 * v[v.size() / 2],
                  100 * v[static_cast<size_t>(0.95 * static_cast<double>(v.size() - 1))], 100 * v.back());
    };
    std::printf("camera %g m sun %g%s\n", alt, sun, ss_only ? " (single scattering)" : "");
    pr("all", all);
    for (int g = 0; g < 2; ++g)
      std::printf("  %s signed mean per channel: %+.2f%% %+.2f%% %+.2f%%\n", g ? "ground" : "sky", 100 * ch_signed[g][0] / std::max(ch_n[g][0], 1),
                  100 * ch_signed[g][1] / std::max(ch_n[g][1], 1), 100 * ch_signed[g][2] / std::max(ch_n[g][2], 1));
    pr("sky", rel_sky);
    pr("ground", rel_ground);
  }
}

}  // namespace
}  // namespace sky::test
namespace sky::test {
namespace {
TEST_F(ScratchTwilight, DumpIrradiance) {
  Renderer renderer(glContext());
  Scene s;
  s.width = s.height = 4;
  s.sun.zenith_deg = 60;
  if (std::getenv("IRD")) s.sky.quality.irradiance_sqrt_directions = std::atoi(std::getenv("IRD"));
  if (std::getenv("IRS")) s.sky.quality.irradiance_steps = std::atoi(std::getenv("IRS"));
  renderer.setScene(s);
  renderer.renderFrame();
  const int w = s.sky.quality.irradiance_width, h = s.sky.quality.irradiance_height;
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(renderer.lutTexture("irradiance_lut"), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * 4), px.data());
  for (int x = 0; x < w; x += 4) std::printf("irr row0 x=%d: %g %g %g\n", x, px[x * 4], px[x * 4 + 1], px[x * 4 + 2]);
}
}  // namespace
}  // namespace sky::test
#include "reference/lut_mapping.h"
namespace sky::test {
namespace {
TEST_F(ScratchTwilight, SunLut) {
  Renderer renderer(glContext());
  Scene s;
  s.width = s.height = 4;
  if (std::getenv("TW")) s.sky.quality.transmittance_width = std::atoi(std::getenv("TW"));
  if (std::getenv("TH")) s.sky.quality.transmittance_height = std::atoi(std::getenv("TH"));
  if (std::getenv("TSEG")) s.sky.quality.transmittance_segments = std::atoi(std::getenv("TSEG"));
  renderer.setScene(s);
  renderer.renderFrame();
  const int w = s.sky.quality.transmittance_width, h = s.sky.quality.transmittance_height;
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(renderer.lutTexture("sun_transmittance_lut"), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * 4), px.data());
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m, al = atm.sun_angular_radius_rad;
  for (size_t k = 0; k < px.size(); ++k) if (k % 4 != 3) px[k] = std::exp(-px[k]);
  auto bilinear0 = [&](double u, double v, int c) {
    const double x = u * w - 0.5, y = v * h - 0.5;
    const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, w - 2), y0 = std::clamp(static_cast<int>(std::floor(y)), 0, h - 2);
    const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
    auto at = [&](int i, int j) { return std::log(std::max(static_cast<double>(px[(static_cast<size_t>(j) * w + i) * 4 + c]), 1e-35)); };
    return std::exp((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1)));
  };
  auto bilinear = bilinear0;
  for (int j : {40, 53}) for (int i : {0, 2, 5, 10, 20, 40}) {
    const glm::dvec2 rm = ref::lut::sunTransmittanceRMuSFromUv(Rg, Rt, al, glm::dvec2((i + 0.5) / w, (j + 0.5) / h), glm::dvec2(w, h));
    const auto exact = ref::sunTransmittanceOverDisc(atm, rm.x, rm.y);
    const size_t k = (static_cast<size_t>(j) * w + i) * 4;
    std::printf("texel %d,%d alt %.0f mu_s %.5f: exact %.4e %.4e %.4e gpu/exact-1 %+.2e %+.2e %+.2e\n", i, j, rm.x - Rg, rm.y, exact[0], exact[1], exact[2],
                px[k] / exact[0] - 1, px[k + 1] / exact[1] - 1, px[k + 2] / exact[2] - 1);
  }
  for (double alt : {0.0, 5000.0, 20000.0, 40000.0}) {
    const double r = Rg + alt;
    const double cos_h = -std::sqrt(std::max(1 - (Rg / r) * (Rg / r), 0.0));
    for (double off : {-0.003, 0.0, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.3}) {
      const double mu_s = cos_h + off;
      const auto exact = ref::sunTransmittanceOverDisc(atm, r, mu_s);
      const glm::dvec2 uv = ref::lut::sunTransmittanceUvFromRMuS(Rg, Rt, al, r, mu_s, glm::dvec2(w, h));
      std::printf("alt %6.0f off %+.3f: exact %.4e %.4e %.4e  lut/exact-1 %+.2e %+.2e %+.2e\n", alt, off, exact[0], exact[1], exact[2],
                  bilinear(uv.x, uv.y, 0) / exact[0] - 1, bilinear(uv.x, uv.y, 1) / exact[1] - 1, bilinear(uv.x, uv.y, 2) / exact[2] - 1);
    }
  }
}
}  // namespace
}  // namespace sky::test
namespace sky::test {
namespace {
// The MS LUT's order-1 field (run with MSO=1 so total = order 1) against the projection of the
// reference order 1 at a few texels.
TEST_F(ScratchTwilight, MsOrder1Texels) {
  Renderer renderer(glContext());
  Scene s;
  s.width = s.height = 4;
  s.sky.quality.multiple_scattering_orders = 1;
  if (std::getenv("MSS")) s.sky.quality.multiple_scattering_steps = std::atoi(std::getenv("MSS"));
  if (std::getenv("MSD")) s.sky.quality.multiple_scattering_sqrt_directions = std::atoi(std::getenv("MSD"));
  renderer.setScene(s);
  renderer.renderFrame();
  const int n = s.sky.quality.multiple_scattering_size;
  std::vector<float> px(static_cast<size_t>(n) * n * 10 * 4);
  glGetTextureImage(renderer.lutTexture("multiple_scattering_lut"), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * 4), px.data());
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m;
  constexpr double kDeg = std::numbers::pi / 180;
  const ref::GaussLegendreRule gl = ref::gaussLegendre(std::getenv("NGL") ? std::atoi(std::getenv("NGL")) : 12);
  for (int y : {1, 6, 16}) for (int x : {15, 12, 9}) {
    const glm::dvec2 hm = ref::lut::multipleScatteringHMuSFromUv(Rg, Rt, glm::dvec2((x + 0.5) / n, (y + 0.5) / n), glm::dvec2(n, n));
    const double h = hm.x, mu_s = hm.y, r = Rg + h;
    const double mu_h = -std::sqrt(std::max(1 - (Rg / r) * (Rg / r), 0.0));
    double c[10][3] = {};
    for (int side = 0; side < 2; ++side) {

      for (size_t a = 0; a < gl.x.size(); ++a) {
        // clustered at the horizon: mu = mu_h +- span v^2, v in [0, 1]
        const double v = 0.5 * (1 + gl.x[a]);
        const double span = side == 0 ? (mu_h + 1) : (1 - mu_h);
        const double ct = side == 0 ? mu_h - span * v * v : mu_h + span * v * v;
        const double jac = 2 * span * v * 0.5 * gl.w[a];
        for (size_t b = 0; b < gl.x.size(); ++b) {
          const double phi = 0.5 * std::numbers::pi * (1 + gl.x[b]);
          const double w = jac * 0.5 * std::numbers::pi * gl.w[b] * 2;
          const auto L = ref::singleScattering(atm, {h, std::acos(mu_s), std::acos(ct), phi}).radiance;
          const double st = std::sqrt(std::max(1 - ct * ct, 0.0));
          for (int k = 0; k < 10; ++k)
            for (int ch = 0; ch < 3; ++ch) c[k][ch] += w * L[ch] / atm.solar_irradiance[ch] * ref::lut::shBasis(k, ct, st * std::cos(phi), st * st);
        }
      }
    }
    auto gpu = [&](int k, int ch) {
      const float v = px[((static_cast<size_t>(k) * n + y) * n + x) * 4 + ch];
      const double c0 = std::exp(static_cast<double>(px[((static_cast<size_t>(0) * n + y) * n + x) * 4 + ch]));
      return k == 0 ? c0 : c0 * v;
    };
    std::printf("texel %d,%d h %.0f mu_s %.4f (sun %.2f deg below horizon %.2f)\n", x, y, h, mu_s, -std::asin(mu_s) / kDeg, std::acos(-mu_h) / kDeg - 90);
    for (int k : {0, 1, 2, 3}) std::printf("   c%d ref %.3e %.3e %.3e  gpu/ref %.3f %.3f %.3f\n", k, c[k][0], c[k][1], c[k][2], gpu(k, 0) / c[k][0], gpu(k, 1) / c[k][1], gpu(k, 2) / c[k][2]);
  }
}
}  // namespace
}  // namespace sky::test
