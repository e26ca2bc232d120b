// sky-render: renders a scene offscreen (EGL or OSMesa) and writes physical float EXR and/or
// tone-mapped PNG, printing where it wrote them and how long each pass took.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "sky/context.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace {

using sky::cli::FlagSpec;
using sky::cli::UsageError;

const std::vector<FlagSpec> kFlags = {
    {"--help", false, false, "print this help"},
    {"--backend", true, false, "egl|osmesa (default egl: EGL surfaceless, device platform as fallback)"},
    {"--preset", true, false, "atmosphere preset name (default earth)"},
    {"--atmosphere", true, false, "JSON atmosphere file (instead of --preset)"},
    {"--scene", true, false, "JSON scene file; the flags below override its fields"},
    {"--width", true, false, "image width in pixels [1, 8192] (default 640)"},
    {"--height", true, false, "image height in pixels [1, 8192] (default 360)"},
    {"--projection", true, false, "perspective|equirect (equirect: column 0 looks towards the sun's azimuth)"},
    {"--camera-altitude", true, false, "camera altitude above the ground, m [0, 1e8]"},
    {"--camera-heading", true, false, "azimuth the camera looks towards, degrees [-360, 360]"},
    {"--camera-pitch", true, false, "elevation of the view axis, degrees [-90, 90]"},
    {"--fov", true, false, "vertical field of view, degrees [1, 179]"},
    {"--sun-zenith", true, false, "sun zenith angle, degrees [0, 180]"},
    {"--sun-azimuth", true, false, "sun azimuth, degrees [-360, 360]"},
    {"--primary-steps", true, false, "brute-force march: steps along the view ray [1, 1024]"},
    {"--light-steps", true, false, "brute-force march: steps towards the sun [1, 256]"},
    {"--ev100", true, false, "exposure value for the PNG, EV100 [-10, 30] (default 14)"},
    {"--frames", true, false, "render this many frames and report the median pass times [1, 1000]"},
    {"--rebuild-luts", false, false, "rebuild every LUT in each timed frame (to time the LUT passes)"},
    {"--method", true, false, "sky method: lut|per_pixel|brute_force (default lut)"},
    {"--multiple-scattering", true, false, "LUT pipeline's model: hillaire|directional (default directional)"},
    {"--quality", true, false, "LUT quality level: low|default|high (docs/bench; default: the scene's)"},
    {"--cloud-pass", true, false, "cloud march as a fragment|compute pass (scenes with clouds.enabled)"},
    {"--cloud-steps", true, false, "cloud march view steps [1, 1024] (clouds.quality.steps)"},
    {"--cloud-light-steps", true, false, "cloud march sun light steps [0, 64] (clouds.quality.light_steps)"},
    {"--cloud-reprojection", true, false,
     "cloud temporal reprojection: 0 off, or march 1 of 1|4|16 pixels per frame (clouds.quality.reprojection)"},
    {"--out", true, true, "output FILE.exr (float, physical) or FILE.png (tone-mapped sRGB); repeatable"},
    {"--stats", true, false, "write FILE.json: renderer, GL version, backend, plan, per-pass times"},
    {"--plan", false, false, "print the frame plan and exit without rendering"},
};

const char* kUsage =
    "usage: sky-render [--backend egl|osmesa] [--preset NAME | --atmosphere FILE | --scene FILE]\n"
    "                  [--width W] [--height H] [--projection perspective|equirect] ...\n"
    "                  --out FILE.exr|FILE.png [--out ...] [--stats FILE.json]\n"
    "Renders the scene offscreen. Radiance in the EXR is W m^-2 sr^-1 nm^-1 at 680/550/440 nm.";

// Checks up front that `path` can be created, so a long render does not end in a lost file.
void checkWritable(const std::string& flag, const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? "." : p.parent_path();
  if (!std::filesystem::is_directory(dir)) throw UsageError(flag + " " + path + ": directory does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw UsageError(flag + " " + path + ": directory is not writable");
  if (std::filesystem::is_directory(p)) throw UsageError(flag + " " + path + ": is a directory");
}

sky::Scene sceneFromArgs(const sky::cli::Args& args) {
  sky::Scene s = args.has("--scene") ? sky::loadSceneFile(args.str("--scene")) : sky::Scene{};
  if (args.has("--preset") && args.has("--atmosphere")) throw UsageError("give --preset or --atmosphere, not both");
  if (args.has("--preset")) s.atmosphere = {args.str("--preset"), ""};
  if (args.has("--atmosphere")) s.atmosphere = {"", args.str("--atmosphere")};
  if (args.has("--width")) s.width = args.integer("--width", 1, 8192);
  if (args.has("--height")) s.height = args.integer("--height", 1, 8192);
  if (args.has("--projection")) {
    try {
      s.camera.projection = sky::parseProjection(args.str("--projection"));
    } catch (const std::invalid_argument&) {
      throw UsageError("--projection must be perspective|equirect (got '" + args.str("--projection") + "')");
    }
  }
  if (args.has("--camera-altitude")) s.camera.altitude_m = args.number("--camera-altitude", 0, 1e8);
  if (args.has("--camera-heading")) s.camera.heading_deg = args.number("--camera-heading", -360, 360);
  if (args.has("--camera-pitch")) s.camera.pitch_deg = args.number("--camera-pitch", -90, 90);
  if (args.has("--fov")) s.camera.fov_deg = args.number("--fov", 1, 179);
  if (args.has("--sun-zenith")) s.sun.zenith_deg = args.number("--sun-zenith", 0, 180);
  if (args.has("--sun-azimuth")) s.sun.azimuth_deg = args.number("--sun-azimuth", -360, 360);
  if (args.has("--primary-steps")) s.sky_march.primary_steps = args.integer("--primary-steps", 1, 1024);
  if (args.has("--light-steps")) s.sky_march.light_steps = args.integer("--light-steps", 1, 256);
  if (args.has("--ev100")) s.exposure.ev100 = args.number("--ev100", -10, 30);
  if (args.has("--multiple-scattering")) {
    try {
      s.sky.multiple_scattering = sky::parseMultipleScattering(args.str("--multiple-scattering"));
    } catch (const std::invalid_argument&) {
      throw UsageError("--multiple-scattering must be hillaire|directional (got '" +
                       args.str("--multiple-scattering") + "')");
    }
  }
  if (args.has("--quality")) {
    try {
      s.sky.quality = sky::atmosphereQualityLevel(args.str("--quality"));
    } catch (const std::invalid_argument&) {
      throw UsageError("--quality must be low|default|high (got '" + args.str("--quality") + "')");
    }
  }
  if (args.has("--cloud-pass")) {
    try {
      s.clouds.quality.pass = sky::parseCloudPass(args.str("--cloud-pass"));
    } catch (const std::invalid_argument&) {
      throw UsageError("--cloud-pass must be fragment|compute (got '" + args.str("--cloud-pass") + "')");
    }
  }
  if (args.has("--cloud-steps")) s.clouds.quality.steps = args.integer("--cloud-steps", 1, 1024);
  if (args.has("--cloud-light-steps")) s.clouds.quality.light_steps = args.integer("--cloud-light-steps", 0, 64);
  if (args.has("--cloud-reprojection")) {
    const int n = args.integer("--cloud-reprojection", 0, 16);
    if (n != 0 && n != 1 && n != 4 && n != 16) throw UsageError("--cloud-reprojection must be 0, 1, 4 or 16");
    s.clouds.quality.reprojection = n != 0;
    if (n != 0) s.clouds.quality.reprojection_pixels = n;
  }
  if (args.has("--method")) {
    try {
      s.sky.method = sky::parseSkyMethod(args.str("--method"));
    } catch (const std::invalid_argument&) {
      throw UsageError("--method must be lut|per_pixel|brute_force (got '" + args.str("--method") + "')");
    }
  }
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

long long samplesPerPixel(const sky::FramePlan& plan, const std::string& name) {
  for (const sky::PlannedPass& p : plan.passes) {
    if (p.name == name) return p.samples_per_pixel;
  }
  return 0;
}

int run(int argc, char** argv) {
  const sky::cli::Args args(argc, argv, kFlags);
  if (args.has("--help")) {
    std::cout << sky::cli::helpText(kUsage, kFlags);
    return 0;
  }
  // parseBackend's std::invalid_argument names the flag; runTool turns it into exit status 2.
  const sky::Backend backend = args.has("--backend") ? sky::parseBackend(args.str("--backend")) : sky::Backend::Egl;
  const sky::Scene scene = sceneFromArgs(args);
  const std::vector<std::string> outs = args.all("--out");
  bool want_png = false;
  for (const std::string& o : outs) {
    const std::string ext = std::filesystem::path(o).extension().string();
    if (ext != ".exr" && ext != ".png") throw UsageError("--out " + o + ": must end in .exr or .png");
    want_png = want_png || ext == ".png";
    checkWritable("--out", o);
  }
  if (args.has("--stats")) checkWritable("--stats", args.str("--stats"));
  if (outs.empty() && !args.has("--stats") && !args.has("--plan")) {
    throw UsageError("nothing to write: give --out FILE.exr|FILE.png and/or --stats FILE.json");
  }
  const int frames = args.has("--frames") ? args.integer("--frames", 1, 1000) : 1;

  auto context = sky::createOffscreenContext(backend);
  sky::Renderer renderer(*context);
  renderer.setScene(scene, sky::OutputRequest{want_png});
  if (args.has("--plan")) {
    std::cout << renderer.plan().toJson() << "\n";
    return 0;
  }

  // A warm-up frame compiles the shaders, builds the LUTs and allocates the targets; llvmpipe's
  // first timer query after context creation is also unreliable. Its wall time is reported on
  // its own; the timed frames then hold only what a steady frame runs (or, with --rebuild-luts,
  // the LUT builds too).
  double first_frame_ms = 0;
  const std::vector<sky::PassTime> warmup = renderer.renderFrame();
  for (const sky::PassTime& t : warmup) first_frame_ms += t.cpu_ms;

  std::map<std::string, std::vector<double>> gpu, cpu;
  std::vector<std::string> order;
  for (int f = 0; f < frames; ++f) {
    if (args.has("--rebuild-luts")) sky::testing::invalidateLuts(renderer);  // a benchmark's hook
    for (const sky::PassTime& t : renderer.renderFrame()) {
      const std::string name(t.name);
      if (f == 0) order.push_back(name);
      gpu[name].push_back(t.gpu_ms);
      cpu[name].push_back(t.cpu_ms);
    }
  }
  const sky::ContextInfo& info = context->info();
  std::printf("sky-render: %s, %s (%s), %dx%d, median of %d frame(s) after a warm-up frame of %.1f ms\n",
              info.backend.c_str(), info.renderer.c_str(), info.version.c_str(), scene.width, scene.height,
              frames, first_frame_ms);
  std::printf("  warm-up frame (compiles shaders, builds the LUTs it needs):\n");
  for (const sky::PassTime& t : warmup) std::printf("    pass %-24s wall %9.3f ms\n", std::string(t.name).c_str(), t.cpu_ms);
  std::printf("  steady frames:\n");
  nlohmann::json passes = nlohmann::json::array();
  for (const std::string& name : order) {
    const double g = median(gpu[name]), c = median(cpu[name]);
    std::printf("  pass %-18s gpu %9.3f ms   wall %9.3f ms   %lld samples/pixel\n", name.c_str(), g, c,
                samplesPerPixel(renderer.plan(), name));
    passes.push_back({{"name", name}, {"gpu_ms", g}, {"wall_ms", c}, {"frames", frames}});
  }
  for (const std::string& o : outs) {
    const bool png = std::filesystem::path(o).extension() == ".png";
    sky::writeImageFile(o, png ? renderer.readTonemapped() : renderer.readRadiance());
    std::printf("  wrote %s (%s)\n", o.c_str(), png ? "tone-mapped sRGB, 8-bit" : "float, W m^-2 sr^-1 nm^-1");
  }
  if (context->glErrorCount() != 0) {
    std::fprintf(stderr, "sky-render: %d GL error(s) during the frame\n", context->glErrorCount());
    return 1;
  }
  if (args.has("--stats")) {
    const nlohmann::json stats = {
        {"renderer", info.renderer}, {"gl_version", info.version}, {"backend", info.backend},
        {"width", scene.width}, {"height", scene.height}, {"frames", frames},
        {"warmup_frame_wall_ms", first_frame_ms},
        {"warmup_passes", [&] {
           nlohmann::json w = nlohmann::json::array();
           for (const sky::PassTime& t : warmup) w.push_back({{"name", std::string(t.name)}, {"wall_ms", t.cpu_ms}});
           return w;
         }()},
        {"method", sky::skyMethodName(scene.sky.method)},
        {"plan", nlohmann::json::parse(renderer.plan().toJson())["passes"]}, {"passes", passes}};
    const std::string path = args.str("--stats");
    const std::string tmp = path + ".tmp";
    {
      std::ofstream f(tmp);
      f << stats.dump(2) << "\n";
      if (!f) throw std::runtime_error("--stats " + path + ": write failed");
    }
    std::filesystem::rename(tmp, path);
    std::printf("  wrote %s\n", path.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sky::cli::runTool("sky-render", run, argc, argv); }
