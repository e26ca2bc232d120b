#include "golden_compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <Imath/half.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "sky/model/output_file.h"

namespace sky::golden {
namespace {

OIIO::ImageBuf toBuf(const Image& img) {
  OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
  return buf;
}

Image fromBuf(const OIIO::ImageBuf& buf, int channels) {
  const OIIO::ImageSpec& spec = buf.spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = channels;
  img.pixels.resize(static_cast<size_t>(spec.width) * spec.height * channels);
  OIIO::ROI roi = buf.roi();
  roi.chbegin = 0;
  roi.chend = channels;
  buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, img.pixels.data());
  return img;
}

double maxAbs(const Image& img) {
  double m = 0;
  for (float v : img.pixels) m = std::max(m, static_cast<double>(std::abs(v)));
  return m;
}

// Through the model's output file: a locked temporary beside the target (its extension last, as
// OpenImageIO picks the format from it), renamed into place, so the file is complete or absent.
void writeOrThrow(const OIIO::ImageBuf& buf, const std::string& path, OIIO::TypeDesc type) {
  model::OutputFile out("golden", path);
  if (!buf.write(out.tempPath(), type)) throw std::runtime_error(path + ": " + buf.geterror());
  out.commit();
}

}  // namespace

Image roundedLikeGolden(const Image& radiance, double scale) {
  Image out = radiance;
  for (float& v : out.pixels) v = static_cast<float>(static_cast<float>(half(static_cast<float>(v * scale))) / scale);
  return out;
}

GoldenImage writeGolden(const std::string& exr_path, const std::string& png_path, const Image& radiance,
                        const Image& tonemapped) {
  const double m = maxAbs(radiance);
  // The largest value at 2^14..2^15 (half's maximum is 65504).
  const double scale = m > 0 ? std::exp2(std::floor(std::log2(32768.0 / m)) - 1.0) : 1.0;
  Image scaled = radiance;
  for (float& v : scaled.pixels) v = static_cast<float>(v * scale);
  OIIO::ImageBuf exr = toBuf(scaled);
  exr.specmod().attribute("compression", "zip");
  exr.specmod().attribute("sky:scale", static_cast<float>(scale));
  exr.specmod().attribute("sky:units", "W m^-2 sr^-1 nm^-1 at 680, 550, 440 nm, times sky:scale");
  std::filesystem::create_directories(std::filesystem::path(exr_path).parent_path());
  writeOrThrow(exr, exr_path, OIIO::TypeDesc::HALF);
  writeOrThrow(toBuf(tonemapped), png_path, OIIO::TypeDesc::UINT8);
  return readGolden(exr_path);
}

GoldenImage readGolden(const std::string& exr_path) {
  OIIO::ImageBuf buf(exr_path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    throw std::runtime_error("cannot read golden " + exr_path + ": " + buf.geterror());
  }
  GoldenImage g;
  g.scale = buf.spec().get_float_attribute("sky:scale", 1.0f);
  g.radiance = fromBuf(buf, 3);
  for (float& v : g.radiance.pixels) v = static_cast<float>(v / g.scale);
  return g;
}

Comparison compareToGolden(const Image& fresh, const GoldenImage& golden, const Tolerance& t) {
  Comparison c;
  const Image a = roundedLikeGolden(fresh, golden.scale);
  const Image& b = golden.radiance;
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    throw std::runtime_error("the render and the golden differ in size");
  }
  // A render beyond the golden's half range (|v| x scale > 65504: inf) or with NaN cannot be
  // compared by value; every such pixel counts above the hard maximum.
  c.pixels = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
  for (size_t p = 0; p < c.pixels; ++p) {
    for (int k = 0; k < a.channels; ++k) {
      if (std::isfinite(a.pixels[p * static_cast<size_t>(a.channels) + static_cast<size_t>(k)])) continue;
      ++c.above_hard_max;
      c.max_relative = std::numeric_limits<double>::infinity();
      c.worst_x = static_cast<int>(p % static_cast<size_t>(a.width));
      c.worst_y = static_cast<int>(p / static_cast<size_t>(a.width));
      break;
    }
  }
  if (c.above_hard_max > 0) {
    c.above_threshold = c.above_hard_max;
    c.rmse_relative = std::numeric_limits<double>::infinity();
    return c;
  }
  const OIIO::ImageBuf A = toBuf(a), B = toBuf(b);
  const float floor_abs = static_cast<float>(t.floor * maxAbs(b));
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(
      A, B, floor_abs, floor_abs, static_cast<float>(t.hard_max), static_cast<float>(t.threshold));
  // r.error is not an internal error: OpenImageIO 2.4 sets it whenever a value fails (nfail > 0).
  c.above_threshold = static_cast<size_t>(std::max(r.nwarn, r.nfail));  // nwarn counts the failed pixels too
  c.above_hard_max = static_cast<size_t>(r.nfail);
  double num = 0, den = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double va = a.pixels[i], vb = b.pixels[i];
    const double d = std::abs(va - vb), mean = 0.5 * (std::abs(va) + std::abs(vb));
    num += d * d;
    den += vb * vb;
    if (d > floor_abs && mean > 0 && d / mean > c.max_relative) {
      c.max_relative = d / mean;
      const size_t pixel = i / static_cast<size_t>(a.channels);
      c.worst_x = static_cast<int>(pixel % static_cast<size_t>(a.width));
      c.worst_y = static_cast<int>(pixel / static_cast<size_t>(a.width));
    }
  }
  c.rmse_relative = den > 0 ? std::sqrt(num / den) : 0;
  c.pass = c.above_hard_max == 0 &&
           static_cast<double>(c.above_threshold) <= t.fraction * static_cast<double>(c.pixels);
  return c;
}

std::string writeFailureArtifacts(const std::string& dir, const std::string& name, const Image& fresh_tonemapped,
                                  const std::string& golden_png, const Image& fresh, const GoldenImage& golden) {
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/" + name;
  const Image a = roundedLikeGolden(fresh, golden.scale);
  Image diff = a, heat = a;
  heat.channels = 1;
  heat.pixels.assign(static_cast<size_t>(a.width) * a.height, 0.0f);
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double va = a.pixels[i], vb = golden.radiance.pixels[i];
    diff.pixels[i] = static_cast<float>(va - vb);
    const double mean = 0.5 * (std::abs(va) + std::abs(vb));
    const double rel = mean > 0 ? std::abs(va - vb) / mean : 0.0;
    // log10(rel) from -6 to -1 onto [0, 1].
    const double shade = std::clamp((std::log10(std::max(rel, 1e-12)) + 6.0) / 5.0, 0.0, 1.0);
    float& h = heat.pixels[i / static_cast<size_t>(a.channels)];
    h = std::max(h, static_cast<float>(shade));
  }
  writeOrThrow(toBuf(diff), base + ".diff.exr", OIIO::TypeDesc::FLOAT);
  const OIIO::ImageBuf heat_rgb = OIIO::ImageBufAlgo::color_map(toBuf(heat), 0, "inferno");
  writeOrThrow(heat_rgb, base + ".heat.png", OIIO::TypeDesc::UINT8);
  writeOrThrow(toBuf(fresh_tonemapped), base + ".new.png", OIIO::TypeDesc::UINT8);
  // golden | new | heat.
  const OIIO::ImageBuf g(golden_png);
  const int w = a.width, h = a.height;
  OIIO::ImageBuf side(OIIO::ImageSpec(3 * w, h, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::paste(side, 0, 0, 0, 0, g);
  OIIO::ImageBufAlgo::paste(side, w, 0, 0, 0, toBuf(fresh_tonemapped));
  OIIO::ImageBufAlgo::paste(side, 2 * w, 0, 0, 0, heat_rgb);
  writeOrThrow(side, base + ".side_by_side.png", OIIO::TypeDesc::UINT8);
  return base + ".side_by_side.png, " + base + ".heat.png, " + base + ".diff.exr";
}

}  // namespace sky::golden
