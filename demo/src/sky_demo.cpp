// sky-demo: the interactive window, a host of the engine's public API like any other. GLFW gives
// a 4.5 core context that the engine wraps as a host context; the content (atmosphere, sky,
// clouds, sun, exposure) is set through the renderer's setters, which do nothing when nothing
// changed, and each frame renders the demo's own camera as a View: its position in the world
// frame (with a floating origin re-centred every 10 km), its view matrix and a reversed-Z
// infinite projection. Dear ImGui shows the controls and the per-pass GPU times.
// Camera: right mouse drag looks around, W/S fly forward/back along the heading through the
// cloud field, A/D turn, Q/E down/up (speed grows with altitude), PageUp/PageDown multiply the
// altitude. Arrows move the sun. F12 writes a screenshot (the physical EXR, the tone-mapped PNG,
// and the window with its UI), Esc quits.
#include <glad/gl.h>  // the demo's own loader (before GLFW, which then includes no GL header)
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "cli_flags.h"
#include "sky/context.h"
#include "sky/renderer.h"

namespace {

const char* kPresets[] = {"earth", "clear-sky-2016", "hazy-earth", "mars"};
const char* kQualities[] = {"low", "default", "high"};
const char* kMethods[] = {"lut", "per_pixel", "brute_force"};
const char* kModels[] = {"directional", "hillaire"};

void glfwError(int code, const char* message) { std::fprintf(stderr, "sky-demo: GLFW %d: %s\n", code, message); }
void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

struct Ui {
  float sun_zenith = 60, sun_azimuth = 0, altitude_m = 100, heading = 30, pitch = 10, fov = 70, ev100 = 14;
  int preset = 0, quality = 1, method = 0, model = 0;
  bool sun_disc = true;
  bool auto_ev = true;
  // The camera's horizontal position in the world frame (m), and whether the clouds' time runs.
  double fly_x = 0, fly_y = 0;
  bool animate_clouds = true;
  int cloud_pass = 0;
};

const char* kCloudPasses[] = {"fragment", "compute"};
const char* kCloudPhases[] = {"two_lobe_hg", "droplet"};

// The cloud controls; they edit the scene's CloudsDesc in place.
void cloudControls(Ui& ui, sky::CloudsDesc& c) {
  if (!ImGui::CollapsingHeader("clouds")) return;
  ImGui::Checkbox("enabled", &c.enabled);
  if (!c.enabled) return;
  auto slider = [](const char* label, double& v, float lo, float hi, const char* fmt, bool log = false) {
    float f = static_cast<float>(v);
    if (ImGui::SliderFloat(label, &f, lo, hi, fmt, log ? ImGuiSliderFlags_Logarithmic : 0)) v = f;
  };
  slider("coverage", c.coverage, 0.0f, 1.0f, "%.2f");
  slider("cloud type", c.cloud_type, 0.0f, 1.0f, "%.2f");
  slider("extinction", c.extinction_per_m, 0.001f, 1.0f, "%.3f /m", true);
  slider("albedo", c.albedo, 0.9f, 1.0f, "%.4f");
  slider("layer bottom", c.bottom_m, 0.0f, 10000.0f, "%.0f m");
  slider("layer top", c.top_m, 100.0f, 15000.0f, "%.0f m");
  slider("wind x", c.wind_mps[0], -50.0f, 50.0f, "%.1f m/s");
  slider("wind y", c.wind_mps[1], -50.0f, 50.0f, "%.1f m/s");
  ImGui::Checkbox("time runs", &ui.animate_clouds);
  int phase = static_cast<int>(c.phase);
  ImGui::Combo("phase", &phase, kCloudPhases, IM_ARRAYSIZE(kCloudPhases));
  c.phase = static_cast<sky::CloudPhase>(phase);
  if (c.phase == sky::CloudPhase::Droplet) slider("droplet diameter", c.droplet_diameter_um, 5.0f, 50.0f, "%.1f um");
  ImGui::SliderInt("ms octaves", &c.ms_octaves, 1, 8);
  ImGui::Checkbox("powder", &c.powder);
  ImGui::Checkbox("ambient", &c.ambient);
  ImGui::SliderInt("steps", &c.quality.steps, 8, 256);
  ImGui::SliderInt("light steps", &c.quality.light_steps, 0, 16);
  ImGui::Checkbox("shadow map", &c.quality.shadow_map);
  ImGui::Checkbox("reprojection (1 of 16 pixels per frame)", &c.quality.reprojection);
  slider("resolution scale", c.quality.resolution_scale, 0.25f, 1.0f, "%.2f");
  ImGui::Combo("cloud pass", &ui.cloud_pass, kCloudPasses, IM_ARRAYSIZE(kCloudPasses));
  c.quality.pass = ui.cloud_pass == 0 ? sky::CloudPass::Fragment : sky::CloudPass::Compute;
  if (c.top_m <= c.bottom_m) c.top_m = c.bottom_m + 100.0;
}

// Auto exposure for a physical sky: EV100 from the altitude and sun, roughly matching the
// "sunny 16" rule at noon and opening up through twilight; an explicit slider overrides it.
float autoEv100(float sun_zenith) {
  const float elevation = 90.0f - sun_zenith;
  return std::clamp(13.0f + 0.5f * std::min(elevation, 6.0f) / 6.0f * 2.0f + (elevation < 0 ? elevation * 0.9f : 0.0f), 2.0f, 15.0f);
}

void writeWindowPng(const std::string& path, int w, int h) {
  std::vector<unsigned char> rgba(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  sky::Image img;
  img.width = w;
  img.height = h;
  img.channels = 3;
  img.pixels.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        img.pixels[(static_cast<size_t>(y) * w + x) * 3 + c] =
            rgba[(static_cast<size_t>(h - 1 - y) * w + x) * 4 + c] / 255.0f;
      }
    }
  }
  sky::writeImageFile(path, img);
}

void screenshot(const sky::Renderer& r, const std::string& prefix, int w, int h) {
  sky::writeImageFile(prefix + ".exr", sky::withDisplayColour(r.readRadiance(), r.radianceToLinearSrgb()));
  sky::writeImageFile(prefix + ".png", r.readTonemapped());
  writeWindowPng(prefix + "-window.png", w, h);
  std::printf("sky-demo: wrote %s.exr, %s.png and %s-window.png\n", prefix.c_str(), prefix.c_str(), prefix.c_str());
}

void moveCamera(GLFWwindow* window, Ui& ui, float dt) {
  const float speed = std::max(10.0f, ui.altitude_m) * dt;
  if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) ui.altitude_m += speed;
  if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) ui.altitude_m -= speed;
  if (glfwGetKey(window, GLFW_KEY_PAGE_UP) == GLFW_PRESS) ui.altitude_m *= 1.05f;
  if (glfwGetKey(window, GLFW_KEY_PAGE_DOWN) == GLFW_PRESS) ui.altitude_m /= 1.05f;
  // Forward along the heading (azimuth from +X towards +Y of the world frame).
  const double heading = ui.heading * 3.14159265358979 / 180.0;
  const double forward = (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS ? 1.0 : 0.0) -
                         (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS ? 1.0 : 0.0);
  ui.fly_x += forward * 2.0 * speed * std::cos(heading);
  ui.fly_y += forward * 2.0 * speed * std::sin(heading);
  if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) ui.heading += 40.0f * dt;
  if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) ui.heading -= 40.0f * dt;
  if (glfwGetKey(window, GLFW_KEY_LEFT) == GLFW_PRESS) ui.sun_azimuth -= 30.0f * dt;
  if (glfwGetKey(window, GLFW_KEY_RIGHT) == GLFW_PRESS) ui.sun_azimuth += 30.0f * dt;
  if (glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS) ui.sun_zenith -= 10.0f * dt;
  if (glfwGetKey(window, GLFW_KEY_DOWN) == GLFW_PRESS) ui.sun_zenith += 10.0f * dt;
  ui.altitude_m = std::clamp(ui.altitude_m, 0.0f, 1e8f);
  ui.sun_zenith = std::clamp(ui.sun_zenith, 0.0f, 180.0f);
}

// The demo's camera as a View: at (x, y) of the world frame and `altitude` above the ground
// (z from the sphere), looking along heading/pitch with the world's +Z as up (the demo's own
// convention: its flights stay within a few hundred km), a reversed-Z infinite projection, and a
// floating origin snapped to 10 km below the camera.
sky::View cameraView(const Ui& ui, int width, int height) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0, kRg = 6360e3;
  const double r = kRg + ui.altitude_m;
  const double z = std::sqrt(std::max(r * r - ui.fly_x * ui.fly_x - ui.fly_y * ui.fly_y, 0.0)) - kRg;
  const glm::dvec3 camera(ui.fly_x, ui.fly_y, z);
  const glm::dvec3 origin(std::round(ui.fly_x / 1e4) * 1e4, std::round(ui.fly_y / 1e4) * 1e4, 0.0);
  const double h = ui.heading * kDeg, p = ui.pitch * kDeg;
  const glm::dvec3 forward(std::cos(p) * std::cos(h), std::cos(p) * std::sin(h), std::sin(p));
  const glm::dvec3 eye = camera - origin;
  sky::View v;
  v.origin_m = origin;
  v.view = glm::lookAt(eye, eye + forward, glm::dvec3(0, 0, 1));
  // Reversed-Z infinite perspective, clip z in [0, w] (ZeroToOne): near 0.5 m maps to 1, infinity to 0.
  const double f = 1.0 / std::tan(0.5 * ui.fov * kDeg), aspect = static_cast<double>(width) / height, n = 0.5;
  v.projection = glm::dmat4(0.0);
  v.projection[0][0] = f / aspect;
  v.projection[1][1] = f;
  v.projection[2][3] = -1.0;
  v.projection[3][2] = n;
  v.depth = sky::DepthConvention::ZeroToOne;
  v.reversed_z = true;
  v.width = width;
  v.height = height;
  return v;
}

int run(int argc, char** argv) {
  sky::cli::Flags args("sky-demo", "[--scene FILE] [--width W] [--height H] [--frames N] [--screenshot PREFIX]",
                       "The interactive window: right drag looks, W/S fly, A/D turn, Q/E down/up, arrows move the\n"
                       "sun, F12 writes a screenshot, Esc quits.");
  args.addText("--scene", "FILE", "JSON scene file to start from");
  args.addInteger("--width", "W", 64, 8192, "window width [64, 8192]", "1280");
  args.addInteger("--height", "H", 64, 8192, "window height [64, 8192]", "720");
  args.addInteger("--frames", "N", 1, 1000000, "quit after this many frames (tests, screenshots) [1, 1000000]");
  args.addText("--screenshot", "PREFIX", "after the last frame write PREFIX.exr, PREFIX.png and PREFIX-window.png");
  if (!args.parse(argc, argv)) return 0;
  if (args.has("--screenshot")) {
    const std::string prefix = args.text("--screenshot");
    args.checkOutputs({{"--screenshot", prefix + ".exr"}, {"--screenshot", prefix + ".png"},
                       {"--screenshot", prefix + "-window.png"}});
  }
  sky::Scene scene = args.has("--scene") ? sky::loadSceneFile(args.text("--scene")) : sky::Scene{};
  const int width = static_cast<int>(args.integer("--width", 1280));
  const int height = static_cast<int>(args.integer("--height", 720));
  const long max_frames = static_cast<long>(args.integer("--frames", -1));

  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) throw std::runtime_error("GLFW could not initialise (no display? run it under xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "sky-demo", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("GLFW could not open a 4.5 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
    throw std::runtime_error("sky-demo: could not load GL 4.5 core functions");
  }
  int status = 0;
  {
    auto context = sky::createHostContext(glfwProc);
    sky::Renderer renderer(*context, sky::RendererOptions{"", sky::PassTiming::Queries});
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    Ui ui;
    ui.sun_zenith = static_cast<float>(scene.sun.zenith_deg);
    ui.sun_azimuth = static_cast<float>(scene.sun.azimuth_deg);
    ui.altitude_m = static_cast<float>(scene.camera.altitude_m);
    ui.heading = static_cast<float>(scene.camera.heading_deg);
    ui.pitch = static_cast<float>(scene.camera.pitch_deg);
    ui.fov = static_cast<float>(scene.camera.fov_deg);
    ui.cloud_pass = scene.clouds.quality.pass == sky::CloudPass::Compute ? 1 : 0;
    std::vector<sky::PassTime> times;
    double last = glfwGetTime();
    double last_x = 0, last_y = 0;
    for (long frame = 0; !glfwWindowShouldClose(window) && (max_frames < 0 || frame < max_frames); ++frame) {
      glfwPollEvents();
      const double now = glfwGetTime();
      const float dt = static_cast<float>(std::min(now - last, 0.1));
      last = now;
      if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(window, GLFW_TRUE);
      double mx = 0, my = 0;
      glfwGetCursorPos(window, &mx, &my);
      if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse) {
        ui.heading -= static_cast<float>(mx - last_x) * 0.2f;
        ui.pitch = std::clamp(ui.pitch - static_cast<float>(my - last_y) * 0.2f, -89.0f, 89.0f);
      }
      last_x = mx;
      last_y = my;
      if (!ImGui::GetIO().WantCaptureKeyboard) moveCamera(window, ui, dt);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
      ImGui::Begin("sky", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
      ImGui::Combo("atmosphere", &ui.preset, kPresets, IM_ARRAYSIZE(kPresets));
      ImGui::SliderFloat("sun zenith", &ui.sun_zenith, 0.0f, 110.0f, "%.1f deg");
      ImGui::SliderFloat("sun azimuth", &ui.sun_azimuth, -180.0f, 180.0f, "%.1f deg");
      ImGui::SliderFloat("altitude", &ui.altitude_m, 0.0f, 1e8f, "%.0f m", ImGuiSliderFlags_Logarithmic);
      ImGui::SliderFloat("heading", &ui.heading, -180.0f, 180.0f, "%.1f deg");
      ImGui::SliderFloat("pitch", &ui.pitch, -89.0f, 89.0f, "%.1f deg");
      ImGui::SliderFloat("fov", &ui.fov, 10.0f, 120.0f, "%.0f deg");
      ImGui::Checkbox("auto EV", &ui.auto_ev);
      if (!ui.auto_ev) ImGui::SliderFloat("EV100", &ui.ev100, 0.0f, 18.0f);
      ImGui::Checkbox("sun disc", &ui.sun_disc);
      ImGui::Combo("method", &ui.method, kMethods, IM_ARRAYSIZE(kMethods));
      ImGui::Combo("multiple scattering", &ui.model, kModels, IM_ARRAYSIZE(kModels));
      ImGui::Combo("quality", &ui.quality, kQualities, IM_ARRAYSIZE(kQualities));
      cloudControls(ui, scene.clouds);
      ImGui::Separator();
      ImGui::Text("%s", context->info().renderer.c_str());
      double total = 0;
      for (const sky::PassTime& t : times) {
        ImGui::Text("%-24s gpu %7.2f ms", std::string(t.name).c_str(), t.gpu_ms);
        total += t.gpu_ms;
      }
      ImGui::Text("frame (gpu) %.2f ms  (%.0f, %.0f) m", total, ui.fly_x, ui.fly_y);
      ImGui::End();
      ImGui::Render();

      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      scene.atmosphere = {kPresets[ui.preset], ""};
      scene.sun.zenith_deg = ui.sun_zenith;
      scene.sun.azimuth_deg = std::remainder(ui.sun_azimuth, 360.0f);
      scene.exposure.ev100 = ui.auto_ev ? autoEv100(ui.sun_zenith) : ui.ev100;
      scene.sky.sun_disc = ui.sun_disc;
      scene.sky.method = sky::parseSkyMethod(kMethods[ui.method]);
      scene.sky.multiple_scattering = sky::parseMultipleScattering(kModels[ui.model]);
      scene.sky.quality = sky::atmosphereQualityLevel(kQualities[ui.quality]);
      if (ui.animate_clouds) scene.clouds.time_s = std::fmod(scene.clouds.time_s + dt, 1e7);
      // Content: each setter compares and does nothing when nothing changed.
      renderer.setAtmosphere(scene.atmosphere);
      renderer.setSky(scene.sky);
      renderer.setSun(scene.sun);
      renderer.setClouds(scene.clouds);
      renderer.setExposure(scene.exposure);
      renderer.setOutput(sky::OutputRequest{true});
      times = renderer.render(cameraView(ui, std::max(fb_w, 1), std::max(fb_h, 1)));
      renderer.blitTonemapped(0, fb_w, fb_h);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      const bool last_frame = max_frames >= 0 && frame + 1 == max_frames;
      if (last_frame && args.has("--screenshot")) screenshot(renderer, args.text("--screenshot"), fb_w, fb_h);
      if (glfwGetKey(window, GLFW_KEY_F12) == GLFW_PRESS) {
        char name[64];
        std::snprintf(name, sizeof name, "sky-demo-%ld", static_cast<long>(std::time(nullptr)));
        screenshot(renderer, name, fb_w, fb_h);
      }
      glfwSwapBuffers(window);
    }
    if (context->glErrorCount() != 0) {
      std::fprintf(stderr, "sky-demo: %d GL error(s)\n", context->glErrorCount());
      status = 1;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

int main(int argc, char** argv) { return sky::cli::runTool("sky-demo", run, argc, argv); }
