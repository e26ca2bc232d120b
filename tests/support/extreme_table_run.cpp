#include "extreme_table_run.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "reference_queries.h"

namespace sky::test {

ExtremeAtmosphere::ExtremeAtmosphere(const std::string& key) : key_(key) {
  desc_.preset = extremePresetName(key);
  if (!desc_.preset.empty()) return;
  desc_.preset = "earth";  // unused: the file wins
  desc_.file = (std::filesystem::temp_directory_path() /
                ("sky-extreme-" + std::to_string(::getpid()) + "-" + extremeCacheName(key) + ".json"))
                   .string();
  std::ofstream(desc_.file) << extremeAtmosphereJson(key).dump(2);
}

ExtremeAtmosphere::~ExtremeAtmosphere() {
  if (!desc_.file.empty()) {
    std::error_code ec;
    std::filesystem::remove(desc_.file, ec);
  }
}

std::string ExtremeAtmosphere::withoutPath(const std::string& message) const {
  if (desc_.file.empty()) return message;
  std::string out = message;
  for (size_t at = out.find(desc_.file); at != std::string::npos; at = out.find(desc_.file, at)) {
    out.replace(at, desc_.file.size(), key_ + ".json");
  }
  return out;
}

Scene extremeScene(const ExtremeTableCase& c, const AtmosphereDesc& atmosphere, int width, int height,
                   double heading_deg) {
  Scene s;
  s.atmosphere = atmosphere;
  s.width = width;
  s.height = height;
  s.camera.altitude_m = c.altitude_m;
  s.sun.zenith_deg = c.sun_zenith_deg;
  if (c.views == ExtremeViews::Equirect) {
    s.camera.projection = Projection::Equirect;
  } else {
    s.camera.projection = Projection::Perspective;
    s.camera.fov_deg = kPointViewFovDeg;
    s.camera.heading_deg = heading_deg;  // the sun's azimuth is 0
    s.camera.pitch_deg = c.views == ExtremeViews::Zenith ? 90.0 : 0.0;
  }
  return s;
}

namespace {

// Every value of the image: finite and non-negative, or counted.
void check(const Image& img, ExtremeOutcome& out) {
  for (float v : img.pixels) {
    ++out.values;
    if (!std::isfinite(v)) ++out.non_finite;
    else if (v < 0.0f) ++out.negative;
  }
}

}  // namespace

ExtremeOutcome runExtremeCase(Renderer& renderer, const ExtremeTableCase& c,
                              const std::vector<std::vector<double>>& reference) {
  ExtremeOutcome out;
  const ExtremeAtmosphere atmosphere(c.atmosphere);
  // The GPU values in the reference's query order (extremeCaseQueries).
  std::vector<std::array<double, 3>> got;
  try {
    if (c.views == ExtremeViews::Equirect) {
      renderer.setScene(extremeScene(c, atmosphere.desc(), kExtremesW, kExtremesH, 0.0));
      renderer.renderFrame();
      const Image img = renderer.readRadiance();
      check(img, out);
      for (int j = 0; j < kExtremesH; ++j) {
        for (int i = 0; i < kExtremesW / 2; ++i) got.push_back({img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2)});
      }
    } else {
      const std::vector<double> headings =
          c.views == ExtremeViews::Horizon ? kHorizonHeadingsDeg : std::vector<double>{0.0};
      for (double heading : headings) {
        renderer.setScene(extremeScene(c, atmosphere.desc(), kPointViewSize, kPointViewSize, heading));
        renderer.renderFrame();
        const Image img = renderer.readRadiance();
        check(img, out);
        constexpr int m = kPointViewSize / 2;  // the centre pixel: its ray is the camera's axis
        got.push_back({img.at(m, m, 0), img.at(m, m, 1), img.at(m, m, 2)});
      }
    }
  } catch (const std::invalid_argument& e) {
    out.refused = atmosphere.withoutPath(e.what());
    return out;
  }
  if (reference.empty()) return out;  // finiteness only
  if (reference.size() != got.size()) {
    throw std::logic_error("extreme table '" + c.name + "': " + std::to_string(got.size()) + " GPU values for " +
                           std::to_string(reference.size()) + " reference rows");
  }
  for (size_t q = 0; q < got.size(); ++q) {
    for (size_t ch = 0; ch < 3; ++ch) {
      out.ref_max = std::max(out.ref_max, reference[q][ch]);
      if (std::isfinite(got[q][ch])) out.gpu_max = std::max(out.gpu_max, got[q][ch]);
    }
  }
  std::vector<double> rel;
  for (size_t q = 0; q < got.size(); ++q) {
    for (size_t ch = 0; ch < 3; ++ch) {
      const double want = reference[q][ch], have = got[q][ch];
      if (!(want > 1e-4 * out.ref_max)) continue;
      const bool valid = std::isfinite(have) && have >= 0.0;
      rel.push_back(valid ? std::abs(have - want) / want : std::numeric_limits<double>::infinity());
    }
  }
  out.err = extremeErrorStats(std::move(rel));
  return out;
}

}  // namespace sky::test
