// sky-host-example: a host program of the installed sky package (find_package(sky 0.2)).
// It owns everything the engine does not: an EGL surfaceless GL 4.5 context and its loader, a
// camera in its own coordinates (a floating origin 5 km from the world's), a reversed-Z infinite
// projection (glClipControl ZERO_TO_ONE, depth cleared to 0, GL_GREATER), an RGBA16F + depth
// framebuffer, a ground and three boxes shaded with the engine's sun and ambient light. The
// engine composites sky, clouds and aerial perspective into that framebuffer; the host tone-maps
// it with the engine's colour matrix and writes a PNG (and, with --exr, the physical radiance).
// --check: exit 1 if the host's GL state changed across the engine's frame.
//
//   sky-host-example --out frame.png [--exr frame.exr] [--width 320] [--height 180] [--clouds] [--check]
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "sky/context.h"
#include "sky/image.h"
#include "sky/lighting.h"
#include "sky/renderer.h"
#include "sky/view.h"

namespace {

// The host's own context: EGL on Mesa's surfaceless platform, no window.
class HostContext {
 public:
  HostContext() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) {
      throw std::runtime_error("EGL: no surfaceless display");
    }
    eglBindAPI(EGL_OPENGL_API);
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, nullptr, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error("EGL: no GL 4.5 core context");
    }
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) throw std::runtime_error("GL: loader failed");
  }
  ~HostContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

void* procAddress(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

GLuint compile(GLenum stage, const std::string& text) {
  const GLuint s = glCreateShader(stage);
  const char* p = text.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("host shader: ") + log);
  }
  return s;
}

GLuint link(const std::string& vs, const std::string& fs) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("host program: link failed");
  return p;
}

// Lambertian meshes lit by one directional light (the sun: E_sun T_atm T_cloud) and the sky's
// SH ambient, E(n) = sum_k A_l c_k Y_k(n) (sky/lighting.h), in the engine's radiance units.
const char* kMeshVs = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo;
uniform mat4 view_projection;
out vec3 v_normal;
out vec3 v_albedo;
void main() {
  v_normal = normal;
  v_albedo = albedo;
  gl_Position = view_projection * vec4(position, 1.0);
})";

const char* kMeshFs = R"(#version 450 core
in vec3 v_normal;
in vec3 v_albedo;
uniform vec3 sun_direction;
uniform vec3 sun_irradiance;
uniform vec3 sh[9];
out vec4 radiance;
vec3 ambient(vec3 n) {
  const float a0 = 3.14159265, a1 = 2.0943951, a2 = 0.78539816;
  return a0 * 0.282095 * sh[0] + a1 * 0.488603 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x) +
         a2 * (1.092548 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z) +
               0.315392 * sh[6] * (3.0 * n.z * n.z - 1.0) + 0.546274 * sh[8] * (n.x * n.x - n.y * n.y));
}
void main() {
  const vec3 n = normalize(v_normal);
  const vec3 E = sun_irradiance * max(dot(n, sun_direction), 0.0) + max(ambient(n), vec3(0.0));
  radiance = vec4(v_albedo / 3.14159265 * E, 1.0);
})";

// The host's tone mapping: the engine's colour matrix (channel radiance -> linear sRGB, Y in
// cd m^-2), exposure, Reinhard, sRGB transfer.
const char* kToneVs = R"(#version 450 core
void main() {
  const vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
  gl_Position = vec4(p, 0.0, 1.0);
})";
const char* kToneFs = R"(#version 450 core
layout(binding = 0) uniform sampler2D hdr;
uniform mat3 to_srgb;
uniform float exposure;
out vec4 color;
void main() {
  const vec3 rgb = max(to_srgb * texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb, vec3(0.0)) * exposure;
  const vec3 m = rgb / (1.0 + rgb);
  color = vec4(mix(12.92 * m, 1.055 * pow(m, vec3(1.0 / 2.4)) - 0.055, greaterThan(m, vec3(0.0031308))), 1.0);
})";

struct Vertex {
  float p[3], n[3], a[3];
};

// An axis-aligned box on the ground plane z = 0 of the host's coordinates.
void addBox(std::vector<Vertex>& out, glm::vec3 centre, glm::vec3 half, glm::vec3 albedo) {
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& f : n) {
    const glm::vec3 u = std::abs(f.z) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 v = glm::cross(f, u);
    const glm::vec3 c = centre + f * half;
    const glm::vec3 du = u * half, dv = v * half;
    const glm::vec3 q[4] = {c - du - dv, c + du - dv, c + du + dv, c - du + dv};
    for (int i : {0, 1, 2, 0, 2, 3}) {
      out.push_back({{q[i].x, q[i].y, q[i].z}, {f.x, f.y, f.z}, {albedo.x, albedo.y, albedo.z}});
    }
  }
}

struct Args {
  std::string out = "host-frame.png", exr;
  int width = 320, height = 180;
  bool clouds = false, check = false;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(f + " needs a value");
      return argv[++i];
    };
    if (f == "--out") a.out = value();
    else if (f == "--exr") a.exr = value();
    else if (f == "--width") a.width = std::stoi(value());
    else if (f == "--height") a.height = std::stoi(value());
    else if (f == "--clouds") a.clouds = true;
    else if (f == "--check") a.check = true;
    else throw std::invalid_argument("unknown flag " + f);
  }
  if (a.width < 16 || a.width > 4096 || a.height < 16 || a.height > 4096) {
    throw std::invalid_argument("--width and --height must be in [16, 4096]");
  }
  return a;
}

// The pieces of host state the example sets and expects back after the engine's frame.
struct HostState {
  GLint draw_fb = 0, program = 0, vao = 0, depth_func = 0, clip_depth = 0, viewport[4] = {}, unit0 = 0;
  GLboolean depth_test = 0, cull = 0;
  static HostState capture() {
    HostState s;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.draw_fb);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    glGetIntegerv(GL_DEPTH_FUNC, &s.depth_func);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &s.clip_depth);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.unit0);
    s.depth_test = glIsEnabled(GL_DEPTH_TEST);
    s.cull = glIsEnabled(GL_CULL_FACE);
    return s;
  }
  bool operator==(const HostState& o) const {
    return draw_fb == o.draw_fb && program == o.program && vao == o.vao && depth_func == o.depth_func &&
           clip_depth == o.clip_depth && std::memcmp(viewport, o.viewport, sizeof viewport) == 0 && unit0 == o.unit0 &&
           depth_test == o.depth_test && cull == o.cull;
  }
};

int run(const Args& args) {
  HostContext gl_context;
  auto engine_context = sky::createHostContext(procAddress);
  sky::RendererOptions options;
  options.timing = sky::PassTiming::Off;
  sky::Renderer engine(*engine_context, options);

  // Content, set once.
  engine.setAtmosphere(sky::AtmosphereDesc{"earth", ""});
  engine.setSun(sky::SunDesc{62.0, 20.0});
  if (args.clouds) {
    sky::CloudsDesc clouds;
    clouds.enabled = true;
    clouds.coverage = 0.45;
    clouds.quality.steps = 32;
    engine.setClouds(clouds);
  }

  // The host's camera: its coordinates are the world's less a floating origin.
  const glm::dvec3 origin(5000.0, -3000.0, 0.0);
  const glm::dvec3 eye(-200.0, 150.0, 60.0);
  const glm::dvec3 target(3000.0, 150.0, 180.0);
  const int w = args.width, h = args.height;
  sky::View view;
  view.origin_m = origin;
  view.view = glm::lookAt(eye, target, glm::dvec3(0, 0, 1));
  // Reversed-Z infinite perspective with clip z in [0, w]: the near plane (0.5 m) at depth 1,
  // infinity at 0.
  const double f = 1.0 / std::tan(glm::radians(50.0) / 2.0), near = 0.5;
  view.projection = glm::dmat4(0.0);
  view.projection[0][0] = f * h / w;
  view.projection[1][1] = f;
  view.projection[2][3] = -1.0;
  view.projection[3][2] = near;
  view.depth = sky::DepthConvention::ZeroToOne;
  view.reversed_z = true;
  view.width = w;
  view.height = h;

  // The host's framebuffer: physical radiance and depth.
  GLuint color = 0, depth = 0, fb = 0, ldr = 0, ldr_fb = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &color);
  glTextureStorage2D(color, 1, GL_RGBA16F, w, h);
  glCreateTextures(GL_TEXTURE_2D, 1, &depth);
  glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, w, h);
  glCreateFramebuffers(1, &fb);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, color, 0);
  glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, depth, 0);
  glCreateTextures(GL_TEXTURE_2D, 1, &ldr);
  glTextureStorage2D(ldr, 1, GL_RGBA8, w, h);
  glCreateFramebuffers(1, &ldr_fb);
  glNamedFramebufferTexture(ldr_fb, GL_COLOR_ATTACHMENT0, ldr, 0);

  // Its meshes: a ground square and three boxes at 0.7, 3 and 12 km: the farther, the more the
  // air in front of them shows.
  std::vector<Vertex> vertices;
  addBox(vertices, {0, 0, -1}, {30000, 30000, 1}, {0.12f, 0.1f, 0.07f});
  addBox(vertices, {500, 20, 40}, {40, 40, 40}, {0.7f, 0.7f, 0.7f});
  addBox(vertices, {2800, 900, 150}, {150, 150, 150}, {0.55f, 0.3f, 0.2f});
  addBox(vertices, {12000, -2500, 600}, {900, 900, 600}, {0.4f, 0.45f, 0.5f});
  GLuint vbo = 0, vao = 0;
  glCreateBuffers(1, &vbo);
  glNamedBufferStorage(vbo, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
  glCreateVertexArrays(1, &vao);
  glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, 3, GL_FLOAT, GL_FALSE, a * 3 * sizeof(float));
    glVertexArrayAttribBinding(vao, a, 0);
  }
  const GLuint mesh = link(kMeshVs, kMeshFs), tone = link(kToneVs, kToneFs);

  // The engine's first frame builds its LUTs (the lighting queries read them).
  engine.render(view);
  const glm::dvec3 camera_world = origin + eye;
  const sky::SunLight sun = engine.sunLight(camera_world);
  const sky::SkyAmbient ambient = engine.skyAmbient(camera_world);

  // The host's pass: reversed Z, its own state.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb);
  glViewport(0, 0, w, h);
  const float clear_color[4] = {0, 0, 0, 0}, clear_depth = 0.0f;
  glClearNamedFramebufferfv(fb, GL_COLOR, 0, clear_color);
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &clear_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glEnable(GL_CULL_FACE);
  glUseProgram(mesh);
  const glm::mat4 vp(view.projection * view.view);
  glUniformMatrix4fv(glGetUniformLocation(mesh, "view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform3f(glGetUniformLocation(mesh, "sun_direction"), static_cast<float>(sun.direction.x),
              static_cast<float>(sun.direction.y), static_cast<float>(sun.direction.z));
  glUniform3f(glGetUniformLocation(mesh, "sun_irradiance"), static_cast<float>(sun.irradiance.x),
              static_cast<float>(sun.irradiance.y), static_cast<float>(sun.irradiance.z));
  std::vector<float> sh;
  for (const glm::dvec3& c : ambient.sh) sh.insert(sh.end(), {static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z)});
  glUniform3fv(glGetUniformLocation(mesh, "sh"), 9, sh.data());
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));

  // The engine composites into the host's colour, reading its depth; the host's state survives.
  const HostState before = HostState::capture();
  view.host = {color, depth};
  engine.render(view);
  const bool state_kept = HostState::capture() == before;

  // The host's tone mapping with the engine's colour matrix.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ldr_fb);
  glUseProgram(tone);
  const glm::mat3 to_srgb(engine.radianceToLinearSrgb());  // this frame's (it follows the sun)
  glUniformMatrix3fv(glGetUniformLocation(tone, "to_srgb"), 1, GL_FALSE, glm::value_ptr(to_srgb));
  glUniform1f(glGetUniformLocation(tone, "exposure"), static_cast<float>(1.0 / (1.2 * std::exp2(14.0))));
  glBindTextureUnit(0, color);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  auto read = [&](GLuint texture, int channels) {
    std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
    sky::Image img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    for (int y = h - 1; y >= 0; --y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < channels; ++c) img.pixels.push_back(rgba[(static_cast<size_t>(y) * w + x) * 4 + c]);
      }
    }
    return img;
  };
  sky::writeImageFile(args.out, read(ldr, 3));
  if (!args.exr.empty()) sky::writeImageFile(args.exr, read(color, 3));
  std::printf("sky-host-example: %dx%d, sun irradiance %.4f %.4f %.4f W m^-2 nm^-1 (T_cloud %.3f), ambient c0 %.4f; "
              "wrote %s%s%s; host GL state %s\n",
              w, h, sun.irradiance.x, sun.irradiance.y, sun.irradiance.z, sun.cloud_transmittance, ambient.sh[0].y,
              args.out.c_str(), args.exr.empty() ? "" : " and ", args.exr.c_str(), state_kept ? "kept" : "CHANGED");
  if (engine_context->glErrorCount() != 0) {
    std::fprintf(stderr, "sky-host-example: %d GL error(s)\n", engine_context->glErrorCount());
    return 1;
  }
  return args.check && !state_kept ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sky-host-example: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sky-host-example: %s\n", e.what());
    return 1;
  }
}
