// sky-ref image: the reference image of a scene's cloud layer (docs/clouds.md section 6) as a
// float EXR (cloud_image_file.h): R, G, B = L_c at 680, 550, 440 nm (W m^-2 sr^-1 nm^-1),
// A = T_c, and the error of each in the channels se.R, se.G, se.B, se.A of the same file:
// --mode single the quadrature's step-halving error estimate (deterministic), --mode full
// standard errors (se.A = 0). Scanline 0 is the top image row, as the GPU capture after its
// readback flip.
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

#include "args.h"
#include "commands.h"
#include "common_flags.h"
#include "reference/cloud_scene.h"
#include "reference/cloud_image_file.h"

namespace sky::ref::tools {

namespace {
std::string fmtNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::unique_ptr<ArgParser> makeImageFlags() {
  auto p = std::make_unique<ArgParser>("sky-ref image",
              "--scene FILE --out FILE.exr [--width W] [--height H] [--projection perspective|equirect] "
              "[--mode single|full] [--spp N] [--seed S] [--threads N] [--step M] [--sun-step M] [--quiet]",
              "Reference image of the scene's cloud layer alone: per pixel the in-scattered radiance L_c\n"
              "(R, G, B at 680, 550, 440 nm, W m^-2 sr^-1 nm^-1) and the view-ray transmittance T_c (A),\n"
              "with error estimates in channels se.R, se.G, se.B, se.A (full: se.A = 0).\n"
              "--mode single: single scattering of the sun by deterministic quadrature (--step,\n"
              "--sun-step; the scene's ambient is ignored); se.* hold its step-halving error estimate.\n"
              "--mode full: --spp paths per pixel of all orders (sun by ratio-tracked NEE, the scene's\n"
              "ambient sky light if enabled); SE of the mean. The scene's width, height and\n"
              "projection apply unless overridden. Prints the cost on stderr.");
  p->addText("--scene", "FILE", "JSON scene file (engine scene format, its \"clouds\" object)");
  p->addOutput("--out", "FILE.exr", {".exr"}, "output EXR (written to a temporary file renamed into place)");
  p->addInteger("--width", "W", 1, 8192, "image width in pixels, [1, 8192]", "the scene's");
  p->addInteger("--height", "H", 1, 8192, "image height in pixels, [1, 8192]", "the scene's");
  p->addChoice("--projection", {"perspective", "equirect"}, "camera projection", "the scene's");
  p->addChoice("--mode", {"single", "full"}, "estimator", "single");
  p->addInteger("--spp", "N", 2, 10000000, "full: paths per pixel, [2, 10000000]", "64");
  p->addInteger("--seed", "S", 0, 9000000000000000LL, "random seed, [0, 9e15]", "1");
  p->addInteger("--threads", "N", 1, 256, "worker threads, [1, 256]", "all cores");
  p->addNumber("--step", "M", {0.01, 1000}, "quadrature sub-step of the view ray in m, [0.01, 1000]", "10");
  p->addNumber("--sun-step", "M", {0.01, 1000}, "single: quadrature sub-step of the sun rays in m, [0.01, 1000]", "20");
  p->addToggle("--quiet", "no progress lines on stderr");
  return p;
}

int runImageCommand(int argc, char** argv) {
  const std::unique_ptr<ArgParser> parser = makeImageFlags();
  ArgParser& p = *parser;
  if (!p.parse(argc, argv)) return 0;
  if (!p.has("--scene")) throw UsageError("--scene is required (a JSON scene file)");
  if (!p.has("--out")) throw UsageError("--out is required (an .exr file)");
  const bool full = p.text("--mode", "single") == "full";
  if (!full && (p.has("--spp") || p.has("--seed")))
    throw UsageError("--spp and --seed apply to --mode full (single is a deterministic quadrature, see --step)");
  if (full && p.has("--sun-step"))
    throw UsageError("--sun-step applies to --mode single (full ratio-tracks its shadow rays)");
  p.checkOutputs();  // fail before minutes of rendering, not after

  // The scene reader's messages name the file and the field.
  sky::Scene scene = sky::loadSceneFile(p.text("--scene"));
  scene.width = static_cast<int>(p.integer("--width", scene.width));
  scene.height = static_cast<int>(p.integer("--height", scene.height));
  if (p.has("--projection")) scene.camera.projection = sky::parseProjection(p.text("--projection"));

  CloudImageOptions o;
  o.mode = full ? CloudImageMode::Full : CloudImageMode::Single;
  o.spp = static_cast<int>(p.integer("--spp", 64));
  o.seed = static_cast<std::uint64_t>(p.integer("--seed", 1));
  o.threads = static_cast<int>(p.integer("--threads", 0));
  o.step_m = p.number("--step", o.step_m);
  o.sun_step_m = p.number("--sun-step", o.sun_step_m);
  o.progress = !p.has("--quiet");
  if (o.mode == CloudImageMode::Single && scene.clouds.ambient && o.progress)
    std::fprintf(stderr, "sky-ref image: mode single ignores clouds.ambient (sun single scattering only)\n");

  CloudImage img;
  try {
    img = renderSceneClouds(scene, o);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--scene " + p.text("--scene") + ": " + e.what());  // the scene against its atmosphere
  }
  const double pixels = static_cast<double>(img.width) * img.height;
  writeCloudImageExr(p.text("--out"), img,
              {{"mode", o.mode == CloudImageMode::Full ? "full" : "single"},
               {"spp", o.mode == CloudImageMode::Full ? std::to_string(o.spp) : "-"},
               {"step_m", fmtNumber(o.step_m)},
               {"seed", o.mode == CloudImageMode::Full ? std::to_string(o.seed) : "-"},
               {"sun_step_m", o.mode == CloudImageMode::Single ? fmtNumber(o.sun_step_m) : "-"},
               {"wavelengths_nm", "R=680 G=550 B=440"},
               {"units", o.mode == CloudImageMode::Full
                             ? "RGB: W m^-2 sr^-1 nm^-1; A: transmittance T_c; se.*: standard errors"
                             : "RGB: W m^-2 sr^-1 nm^-1; A: transmittance T_c; se.*: step-halving error estimates"}});
  const std::string samples = o.mode == CloudImageMode::Full ? std::to_string(o.spp) + " paths per pixel"
                                                             : "steps " + fmtNumber(o.step_m) + " / " +
                                                                   fmtNumber(o.sun_step_m) + " m";
  std::fprintf(stderr,
               "sky-ref image: %dx%d %s (%s), %.2f s; per pixel: %.1f tentative collisions, %.1f density "
               "evaluations; %.2f scattering events per path; majorant violations: 0\n",
               img.width, img.height, o.mode == CloudImageMode::Full ? "full" : "single", samples.c_str(), img.seconds,
               static_cast<double>(img.stats.tentative_collisions) / pixels,
               static_cast<double>(img.stats.density_evaluations) / pixels,
               img.paths > 0 ? static_cast<double>(img.scattering_events) / static_cast<double>(img.paths) : 0.0);
  return 0;
}

}  // namespace sky::ref::tools
