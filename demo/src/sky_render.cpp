// sky-render: renders a scene offscreen (EGL or OSMesa) and writes physical float EXR and/or
// tone-mapped PNG, printing where it wrote them and how long each pass took.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_flags.h"
#include "render_flags.h"
#include "sky/context.h"
#include "sky/model/output_file.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace {

using sky::cli::UsageError;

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
  sky::cli::Flags args("sky-render", sky::render::kUsage, sky::render::kDescription);
  sky::render::declareFlags(args);
  if (!args.parse(argc, argv)) return 0;
  const sky::Backend backend = sky::parseBackend(args.text("--backend", "egl"));
  const sky::Scene scene = sky::render::sceneFromFlags(args);
  const std::vector<std::string> outs = args.all("--out");
  bool want_png = false;
  for (const std::string& o : outs) want_png = want_png || sky::cli::Flags::extensionIs(o, ".png");
  if (outs.empty() && !args.has("--stats") && !args.has("--plan")) {
    throw UsageError("nothing to write: give --out FILE.exr|FILE.png and/or --stats FILE.json");
  }
  // Every output can be written, is a regular file or absent, and names a file of its own,
  // before the context is made.
  args.checkOutputs();
  const int frames = static_cast<int>(args.integer("--frames", 1));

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
      if (t.gpu_ms >= 0) gpu[name].push_back(t.gpu_ms);  // -1: the driver's time was impossible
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
    const double c = median(cpu[name]);
    const std::vector<double>& g = gpu[name];
    char gpu_text[32] = "      n/a";
    if (!g.empty()) std::snprintf(gpu_text, sizeof gpu_text, "%9.3f", median(g));
    std::printf("  pass %-18s gpu %s ms   wall %9.3f ms   %lld samples/pixel\n", name.c_str(), gpu_text, c,
                samplesPerPixel(renderer.plan(), name));
    // gpu_ms: the median of the frames whose GPU time the driver gave plausibly (gpu_frames of
    // them); null when none did.
    passes.push_back({{"name", name},
                      {"gpu_ms", g.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(g))},
                      {"gpu_frames", g.size()}, {"wall_ms", c}, {"frames", frames}});
  }
  for (const std::string& o : outs) {
    const bool png = sky::cli::Flags::extensionIs(o, ".png");
    try {
      sky::writeImageFile(o, png ? renderer.readTonemapped() : sky::withDisplayColour(renderer.readRadiance(), renderer.radianceToLinearSrgb()));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--out ") + e.what());
    }
    std::printf("  wrote %s (%s)\n", o.c_str(), png ? "tone-mapped sRGB, 8-bit"
                                               : "float: R,G,B W m^-2 sr^-1 nm^-1 at 680/550/440 nm; srgb.R,G,B linear sRGB, Y in cd m^-2");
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
    const std::string path = args.text("--stats");
    sky::model::writeOutputFile("--stats", path, stats.dump(2) + "\n");
    std::printf("  wrote %s\n", path.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sky::cli::runTool("sky-render", run, argc, argv); }
