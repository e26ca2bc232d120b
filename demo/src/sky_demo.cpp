// sky-demo: the interactive window. GLFW gives a 4.5 core context that the engine wraps as a
// host context; Dear ImGui shows the scene controls and the per-pass GPU times.
// Keys: arrows move the sun (left/right azimuth, up/down zenith), PageUp/PageDown camera
// altitude, F12 writes a screenshot (EXR + PNG), Esc quits.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <ctime>
#include <string>

#include "cli_args.h"
#include "sky/context.h"
#include "sky/renderer.h"

namespace {

using sky::cli::FlagSpec;

const std::vector<FlagSpec> kFlags = {
    {"--help", false, false, "print this help"},
    {"--scene", true, false, "JSON scene file to start from"},
    {"--width", true, false, "window width [64, 8192] (default 1280)"},
    {"--height", true, false, "window height [64, 8192] (default 720)"},
    {"--frames", true, false, "quit after this many frames (for tests and screenshots) [1, 1e6]"},
    {"--screenshot", true, false, "write PREFIX.exr and PREFIX.png after the last frame"},
};

void glfwError(int code, const char* message) { std::fprintf(stderr, "sky-demo: GLFW %d: %s\n", code, message); }

void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

struct Ui {
  float sun_zenith, sun_azimuth, altitude_km, ev100;
  int primary_steps, light_steps;
};

void screenshot(const sky::Renderer& r, const std::string& prefix) {
  sky::writeImageFile(prefix + ".exr", r.readRadiance());
  sky::writeImageFile(prefix + ".png", r.readTonemapped());
  std::printf("sky-demo: wrote %s.exr and %s.png\n", prefix.c_str(), prefix.c_str());
}

int run(int argc, char** argv) {
  const sky::cli::Args args(argc, argv, kFlags);
  if (args.has("--help")) {
    std::cout << sky::cli::helpText("usage: sky-demo [--scene FILE] [--width W] [--height H]", kFlags);
    return 0;
  }
  sky::Scene scene = args.has("--scene") ? sky::loadSceneFile(args.str("--scene")) : sky::Scene{};
  const int width = args.has("--width") ? args.integer("--width", 64, 8192) : 1280;
  const int height = args.has("--height") ? args.integer("--height", 64, 8192) : 720;
  const long max_frames = args.has("--frames") ? args.integer("--frames", 1, 1000000) : -1;

  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) throw std::runtime_error("GLFW could not initialise (is there a display? try xvfb-run)");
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
  int status = 0;
  {
    auto context = sky::createHostContext(glfwProc);
    sky::Renderer renderer(*context, sky::RendererOptions{"", false});

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    Ui ui{static_cast<float>(scene.sun.zenith_deg), static_cast<float>(scene.sun.azimuth_deg),
          static_cast<float>(scene.camera.altitude_m / 1000.0), static_cast<float>(scene.exposure.ev100),
          scene.sky_march.primary_steps, scene.sky_march.light_steps};
    std::vector<sky::PassTime> times;
    for (long frame = 0; !glfwWindowShouldClose(window) && (max_frames < 0 || frame < max_frames); ++frame) {
      glfwPollEvents();
      if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(window, GLFW_TRUE);
      if (glfwGetKey(window, GLFW_KEY_LEFT) == GLFW_PRESS) ui.sun_azimuth -= 1.0f;
      if (glfwGetKey(window, GLFW_KEY_RIGHT) == GLFW_PRESS) ui.sun_azimuth += 1.0f;
      if (glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS) ui.sun_zenith -= 0.5f;
      if (glfwGetKey(window, GLFW_KEY_DOWN) == GLFW_PRESS) ui.sun_zenith += 0.5f;
      if (glfwGetKey(window, GLFW_KEY_PAGE_UP) == GLFW_PRESS) ui.altitude_km *= 1.05f;
      if (glfwGetKey(window, GLFW_KEY_PAGE_DOWN) == GLFW_PRESS) ui.altitude_km /= 1.05f;

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGui::Begin("sky");
      ImGui::SliderFloat("sun zenith (deg)", &ui.sun_zenith, 0.0f, 110.0f);
      ImGui::SliderFloat("sun azimuth (deg)", &ui.sun_azimuth, -180.0f, 180.0f);
      ImGui::SliderFloat("camera altitude (km)", &ui.altitude_km, 0.0f, 1000.0f, "%.3f",
                         ImGuiSliderFlags_Logarithmic);
      ImGui::SliderFloat("EV100", &ui.ev100, 0.0f, 18.0f);
      ImGui::SliderInt("primary steps", &ui.primary_steps, 1, 256);
      ImGui::SliderInt("light steps", &ui.light_steps, 1, 64);
      for (const sky::PassTime& t : times) ImGui::Text("%-18s %8.3f ms", t.name.c_str(), t.gpu_ms);
      ImGui::End();
      ImGui::Render();

      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      scene.width = std::max(fb_w, 1);
      scene.height = std::max(fb_h, 1);
      scene.sun.zenith_deg = std::clamp(ui.sun_zenith, 0.0f, 180.0f);
      ui.sun_azimuth = ui.sun_azimuth > 180.0f ? ui.sun_azimuth - 360.0f
                       : ui.sun_azimuth < -180.0f ? ui.sun_azimuth + 360.0f : ui.sun_azimuth;
      scene.sun.azimuth_deg = ui.sun_azimuth;
      ui.altitude_km = std::clamp(ui.altitude_km, 0.0f, 100000.0f);
      scene.camera.altitude_m = 1000.0 * ui.altitude_km;
      scene.exposure.ev100 = ui.ev100;
      scene.sky_march.primary_steps = ui.primary_steps;
      scene.sky_march.light_steps = ui.light_steps;
      renderer.setScene(scene, sky::OutputRequest{true});
      times = renderer.renderFrame();
      renderer.blitTonemapped(0, fb_w, fb_h);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(window);
      if (glfwGetKey(window, GLFW_KEY_F12) == GLFW_PRESS) {
        char name[64];
        std::snprintf(name, sizeof name, "sky-demo-%ld", static_cast<long>(std::time(nullptr)));
        screenshot(renderer, name);
      }
    }
    if (args.has("--screenshot")) screenshot(renderer, args.str("--screenshot"));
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

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sky-demo: %s\n", e.what());
    return e.what()[0] == '-' ? 2 : 1;
  }
}
