#include "sky/renderer.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "atmosphere/aerial_perspective_lut.h"
#include "atmosphere/atmosphere_params.h"
#include "atmosphere/brute_force_sky.h"
#include "atmosphere/irradiance_lut.h"
#include "atmosphere/lut_texture.h"
#include "atmosphere/multiple_scattering_lut.h"
#include "atmosphere/sky_pass.h"
#include "atmosphere/sky_view_lut.h"
#include "atmosphere/transmittance_lut.h"
#include "clouds/cloud_march.h"
#include "clouds/cloud_noise.h"
#include "clouds/cloud_params.h"
#include "clouds/cloud_reprojection.h"
#include "clouds/cloud_shadow_map.h"
#include "frame/bindings.h"
#include "frame/pass_context.h"
#include "frame/render_targets.h"
#include "frame/view_params.h"
#include "gl/gpu_timer.h"
#include "gl/shader_cache.h"
#include "post/tonemap.h"
#include "scene/terrain_pass.h"

namespace sky {
namespace {

// Restores the GL bindings a pass may change, so the host's state survives a frame.
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb_);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    blend_ = glIsEnabled(GL_BLEND);
    depth_ = glIsEnabled(GL_DEPTH_TEST);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb_));
    // A program or VAO deleted while current stays alive only until unbound: restore only what
    // still exists.
    glUseProgram(glIsProgram(static_cast<GLuint>(program_)) ? static_cast<GLuint>(program_) : 0);
    glBindVertexArray(glIsVertexArray(static_cast<GLuint>(vao_)) ? static_cast<GLuint>(vao_) : 0);
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    blend_ ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
    depth_ ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
  }

 private:
  GLint draw_fb_ = 0, read_fb_ = 0, program_ = 0, vao_ = 0, viewport_[4] = {};
  GLboolean blend_ = GL_FALSE, depth_ = GL_FALSE;
};

Image readTexture(GLuint texture, int width, int height, int channels) {
  Image img;
  img.width = width;
  img.height = height;
  img.channels = channels;
  std::vector<float> rgba(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
  // GL rows run bottom to top; images here run top to bottom.
  img.pixels.resize(static_cast<size_t>(width) * height * channels);
  for (int y = 0; y < height; ++y) {
    const size_t src_row = static_cast<size_t>(height - 1 - y) * width;
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) {
        img.pixels[(static_cast<size_t>(y) * width + x) * channels + c] = rgba[(src_row + x) * 4 + c];
      }
    }
  }
  return img;
}

Image readTarget(const RenderTarget& t, int channels) { return readTexture(t.texture.id(), t.width, t.height, channels); }

}  // namespace

struct Renderer::Impl {
  Context& context;
  gl::ShaderCache shaders;
  gl::GpuTimers timers;
  RenderTargets targets;
  gl::VertexArray empty_vao = gl::createVertexArray();
  gl::Buffer atmosphere_block = gl::createBuffer();
  gl::Buffer view_block = gl::createBuffer();
  gl::Buffer post_block = gl::createBuffer();
  gl::Buffer cloud_block = gl::createBuffer();
  CloudVolumes cloud_volumes;
  CloudTargets cloud_targets;
  CloudReprojection cloud_reprojection;  // clouds.quality.reprojection: history and blue-noise jitter
  CloudShadowMap cloud_shadow_map;
  LutTexture transmittance_lut, irradiance_lut, sky_view_lut;
  MultipleScatteringLuts multiple_scattering;
  AerialPerspectiveLut aerial_perspective;
  Scene scene;
  OutputRequest output;
  FramePlan plan;
  std::string loaded_atmosphere;  // preset|file key of what atmosphere_block holds
  double atmosphere_top_altitude_m = 0;
  // Inputs of the LUTs as last built; a LUT whose key matches is not rebuilt.
  std::string atmosphere_luts_key, sky_view_key;
  bool has_scene = false;
  HostTargets host;

  std::string atmosphereLutsKey() const {
    const AtmosphereQuality& q = scene.sky.quality;
    return loaded_atmosphere + "|" + multipleScatteringName(scene.sky.multiple_scattering) + "|" +
           std::to_string(q.multiple_scattering_orders) + "/" + std::to_string(q.multiple_scattering_higher_steps) +
           "/" + std::to_string(q.multiple_scattering_higher_sqrt_directions) + "|" +
           std::to_string(q.transmittance_width) + "x" + std::to_string(q.transmittance_height) +
           "/" + std::to_string(q.transmittance_segments) + "|" + std::to_string(q.multiple_scattering_size) + "/" +
           std::to_string(q.multiple_scattering_steps) + "/" + std::to_string(q.multiple_scattering_sqrt_directions) +
           "|" + std::to_string(q.irradiance_width) + "x" + std::to_string(q.irradiance_height) + "/" +
           std::to_string(q.irradiance_steps) + "/" + std::to_string(q.irradiance_sqrt_directions);
  }
  std::string skyViewKey() const {
    const AtmosphereQuality& q = scene.sky.quality;
    char buf[160];
    std::snprintf(buf, sizeof buf, "|%.9g|%.9g|%dx%d/%d", scene.camera.altitude_m, scene.sun.zenith_deg,
                  q.sky_view_width, q.sky_view_height, q.sky_view_steps);
    return atmosphereLutsKey() + buf;
  }
  FrameCache cache() const {
    return {atmosphere_top_altitude_m, atmosphere_luts_key == atmosphereLutsKey(), sky_view_key == skyViewKey(),
            host.depth_texture != 0, cloud_volumes.noise_seed, cloud_volumes.weather_seed};
  }
  void bindLuts() const {
    glBindTextureUnit(binding::kUnitTransmittance, transmittance_lut.id());
    glBindTextureUnit(binding::kUnitMultipleScattering, multiple_scattering.total.id());
    glBindTextureUnit(binding::kUnitIrradiance, irradiance_lut.id());
    glBindTextureUnit(binding::kUnitSkyView, sky_view_lut.id());
    glBindTextureUnit(binding::kUnitAerialPerspective, aerial_perspective.inscatter.id());
    glBindTextureUnit(binding::kUnitAerialTransmittance, aerial_perspective.transmittance.id());
    const RenderTarget* color = targets.find("scene_color");
    const RenderTarget* depth = targets.find("scene_depth");
    const bool from_host = host.depth_texture != 0;
    glBindTextureUnit(binding::kUnitSceneColor, from_host ? host.color_texture : color ? color->texture.id() : 0);
    glBindTextureUnit(binding::kUnitDepth, from_host ? host.depth_texture : depth ? depth->texture.id() : 0);
    glBindTextureUnit(binding::kUnitCloudBase, cloud_volumes.base.id());
    glBindTextureUnit(binding::kUnitCloudDetail, cloud_volumes.detail.id());
    glBindTextureUnit(binding::kUnitCloudCurl, cloud_volumes.curl.id());
    glBindTextureUnit(binding::kUnitCloudWeather, cloud_volumes.weather.id());
    // The composite reads the resolved full-resolution layer under reprojection.
    const bool resolved = cloud_reprojection.resolvedLayer() != 0;
    glBindTextureUnit(binding::kUnitCloudLayer, resolved ? cloud_reprojection.resolvedLayer() : cloud_targets.layer.id());
    glBindTextureUnit(binding::kUnitCloudDistance,
                      resolved ? cloud_reprojection.resolvedAux() : cloud_targets.distance.id());
    glBindTextureUnit(binding::kUnitCloudShadowDepth, cloud_shadow_map.depth.id());
    glBindTextureUnit(binding::kUnitCloudShadowRange, cloud_shadow_map.range.id());
  }

  Impl(Context& c, const RendererOptions& o)
      : context(c),
        shaders(o.shader_dir.empty() ? gl::shaderFilesFromEnvironment() : gl::ShaderFiles(o.shader_dir)),
        timers(o.synchronous_timing) {
    cloud_reprojection.setJitter(o.cloud_jitter);
    glNamedBufferStorage(atmosphere_block.id(), sizeof(GpuAtmosphere), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(view_block.id(), sizeof(GpuView), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(post_block.id(), sizeof(GpuPost), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(cloud_block.id(), sizeof(GpuClouds), nullptr, GL_DYNAMIC_STORAGE_BIT);
  }
};

Renderer::Renderer(Context& context, RendererOptions options)
    : impl_(std::make_unique<Impl>(context, options)) {}

Renderer::~Renderer() = default;

namespace {

// llvmpipe stops every loop of a shader invocation once the invocation has run 65535 loop
// iterations in total (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS), silently: a march beyond it
// returns a wrong image. Refuse such a plan instead (measured: docs/llvmpipe.md).
void checkDriverLimits(const FramePlan& plan, const ContextInfo& info) {
  constexpr long long kLlvmpipeLoopLimit = 65535;
  if (info.renderer.find("llvmpipe") == std::string::npos) return;
  for (const PlannedPass& p : plan.passes) {
    if (p.loop_iterations > kLlvmpipeLoopLimit) {
      const std::string knobs =
          p.name == "cloud_march"
              ? "for cloud_march: (clouds.quality.steps + 8) * (clouds.quality.light_steps + 2 + "
                "min(clouds.ms_octaves + 1, 8)) must be <= 65535: lower clouds.quality.steps or clouds.quality.light_steps"
              : "for brute_force_sky: primary_steps * (light_steps + 1) + light_steps must be <= 65535";
      throw std::invalid_argument(p.name + " needs " + std::to_string(p.loop_iterations) +
                                  " shader loop iterations per pixel; llvmpipe runs at most 65535 (" + knobs + ")");
    }
  }
}

}  // namespace

void Renderer::setScene(const Scene& scene, const OutputRequest& output) {
  validateScene(scene);
  Impl& m = *impl_;
  // Plan first, upload after: a refused scene leaves the renderer as it was.
  const std::string key = scene.atmosphere.preset + "|" + scene.atmosphere.file;
  std::optional<model::Atmosphere> atm;  // re-read only when the atmosphere changes
  if (key != m.loaded_atmosphere) atm = loadChannelAtmosphere(scene.atmosphere.preset, scene.atmosphere.file);
  const Scene previous_scene = m.scene;
  const OutputRequest previous_output = m.output;
  const std::string previous_key = m.loaded_atmosphere;
  const double previous_top = m.atmosphere_top_altitude_m;
  m.scene = scene;
  m.output = output;
  if (atm) {
    m.loaded_atmosphere = key;
    m.atmosphere_top_altitude_m = atm->top_radius_m - atm->bottom_radius_m;
  }
  try {
    validateSceneAgainstAtmosphere(scene, m.atmosphere_top_altitude_m);
    FramePlan plan = planFrame(scene, output, m.cache());
    checkDriverLimits(plan, m.context.info());
    const GpuAtmosphere gpu = atm ? toGpuAtmosphere(*atm) : GpuAtmosphere{};
    m.plan = std::move(plan);
    if (atm) glNamedBufferSubData(m.atmosphere_block.id(), 0, sizeof gpu, &gpu);
  } catch (...) {
    m.scene = previous_scene;
    m.output = previous_output;
    m.loaded_atmosphere = previous_key;
    m.atmosphere_top_altitude_m = previous_top;
    throw;
  }
  const GpuView view = makeGpuView(scene);
  glNamedBufferSubData(m.view_block.id(), 0, sizeof view, &view);
  if (scene.clouds.enabled) {
    const GpuClouds clouds = makeGpuClouds(scene);
    glNamedBufferSubData(m.cloud_block.id(), 0, sizeof clouds, &clouds);
  }
  m.has_scene = true;
}

const FramePlan& Renderer::plan() const { return impl_->plan; }

void Renderer::setHostTargets(const HostTargets& targets) {
  if ((targets.color_texture == 0) != (targets.depth_texture == 0)) {
    throw std::invalid_argument("HostTargets: give both color_texture and depth_texture, or neither");
  }
  impl_->host = targets;
}

CameraMatrices Renderer::camera() const { return cameraMatrices(impl_->scene); }

void Renderer::invalidateLuts() {
  impl_->atmosphere_luts_key.clear();
  impl_->sky_view_key.clear();
}
const Scene& Renderer::scene() const { return impl_->scene; }

std::vector<PassTime> Renderer::renderFrame() {
  if (!impl_->has_scene) throw std::logic_error("Renderer::renderFrame before setScene");
  Impl& m = *impl_;
  // LUTs built by an earlier frame drop out of this frame's plan.
  m.plan = planFrame(m.scene, m.output, m.cache());
  GlStateGuard guard;
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::kBlockAtmosphere, m.atmosphere_block.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::kBlockView, m.view_block.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::kBlockClouds, m.cloud_block.id());
  PassContext ctx{m.shaders, m.targets, m.scene, m.empty_vao.id(),
                  m.atmosphere_block.id(), m.view_block.id(), m.post_block.id()};
  const AtmosphereQuality& q = m.scene.sky.quality;
  for (const PlannedPass& pass : m.plan.passes) {
    m.timers.begin(pass.name);
    m.bindLuts();
    if (pass.name == "brute_force_sky") runBruteForceSky(ctx, pass);
    else if (pass.name == "transmittance_lut") {
      runTransmittanceLut(m.shaders, {q.transmittance_width, q.transmittance_height, q.transmittance_segments},
                          m.transmittance_lut);
    } else if (pass.name == "multiple_scattering_lut") {
      runMultipleScatteringLut(m.shaders, q, pass.defines, m.multiple_scattering);
    } else if (pass.name == "irradiance_lut") {
      runIrradianceLut(m.shaders, q, pass.defines, m.irradiance_lut);
      m.atmosphere_luts_key = m.atmosphereLutsKey();
    } else if (pass.name == "sky_view_lut") {
      runSkyViewLut(m.shaders, q, pass.defines, m.sky_view_lut);
      m.sky_view_key = m.skyViewKey();
    } else if (pass.name == "terrain") {
      runTerrainPass(ctx, pass);
    } else if (pass.name == "aerial_perspective_lut") {
      runAerialPerspectiveLut(m.shaders, q, pass.defines, m.aerial_perspective);
    } else if (pass.name == "cloud_noise") {
      runCloudNoise(m.shaders, m.scene.clouds.seed, m.cloud_volumes);
    } else if (pass.name == "cloud_weather") {
      runCloudWeather(m.shaders, m.scene.clouds.seed, m.cloud_volumes);
    } else if (pass.name == "cloud_shadow_map") {
      runCloudShadowMap(m.shaders, m.scene.clouds.quality.shadow_map_size, m.cloud_shadow_map);
    } else if (pass.name == "cloud_march") {
      runCloudMarch(ctx, pass, m.cloud_targets, m.cloud_reprojection.beginFrame(m.scene, pass, m.atmosphereLutsKey()));
    } else if (pass.name == "cloud_reprojection") {
      m.cloud_reprojection.resolve(ctx, pass, m.cloud_targets);
    } else if (pass.name == "sky") runSkyPass(ctx, pass);
    else if (pass.name == "tonemap") runTonemap(ctx, pass);
    else throw std::logic_error("no driver for planned pass " + pass.name);
    m.timers.end();
    gl::pollErrors(pass.name.c_str());
  }
  std::vector<PassTime> out;
  for (const gl::PassTiming& t : impl_->timers.collect()) out.push_back({t.name, t.gpu_ms, t.cpu_ms});
  return out;
}

Image Renderer::readRadiance() const {
  const RenderTarget* t = impl_->targets.find("radiance");
  if (!t) throw std::logic_error("readRadiance: no frame rendered");
  return readTarget(*t, 3);
}

Image Renderer::readCloudLayer() const {
  const CloudTargets& t = impl_->cloud_targets;
  if (!t) throw std::logic_error("readCloudLayer: no cloud frame rendered (clouds.enabled false?)");
  const CloudReprojection& r = impl_->cloud_reprojection;
  if (r.resolvedLayer()) return readTexture(r.resolvedLayer(), r.width(), r.height(), 4);
  return readTexture(t.layer.id(), t.width, t.height, 4);
}

Image Renderer::readCloudDistance() const {
  const CloudTargets& t = impl_->cloud_targets;
  if (!t) throw std::logic_error("readCloudDistance: no cloud frame rendered (clouds.enabled false?)");
  const CloudReprojection& r = impl_->cloud_reprojection;
  if (r.resolvedAux()) return readTexture(r.resolvedAux(), r.width(), r.height(), 1);
  return readTexture(t.distance.id(), t.width, t.height, 1);
}

VolumeImage Renderer::readCloudVolume(const std::string& name) const {
  return sky::readCloudVolume(impl_->cloud_volumes, name);
}

Image Renderer::readTonemapped() const {
  const RenderTarget* t = impl_->targets.find("tonemapped");
  if (!t || !impl_->plan.has("tonemap")) throw std::logic_error("readTonemapped: no tonemap pass planned");
  return readTarget(*t, 3);
}

void Renderer::blitTonemapped(unsigned framebuffer, int width, int height) const {
  const RenderTarget* t = impl_->targets.find("tonemapped");
  if (!t) throw std::logic_error("blitTonemapped: no tonemap pass planned");
  glBlitNamedFramebuffer(t->framebuffer.id(), framebuffer, 0, 0, t->width, t->height, 0, 0, width, height,
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

std::vector<std::string> Renderer::allocatedTextures() const {
  std::vector<std::string> names = impl_->targets.names();
  const std::pair<const char*, const LutTexture*> luts[] = {
      {"transmittance_lut", &impl_->transmittance_lut}, {"multiple_scattering_lut", &impl_->multiple_scattering.total},
      {"irradiance_lut", &impl_->irradiance_lut}, {"sky_view_lut", &impl_->sky_view_lut}};
  for (const auto& [name, lut] : luts) {
    if (*lut) names.push_back(name);
  }
  if (impl_->aerial_perspective.size > 0) names.push_back("aerial_perspective_lut");
  const CloudVolumes& v = impl_->cloud_volumes;
  const std::pair<const char*, bool> clouds[] = {
      {"cloud_base_noise", static_cast<bool>(v.base)}, {"cloud_detail_noise", static_cast<bool>(v.detail)},
      {"cloud_curl_noise", static_cast<bool>(v.curl)}, {"cloud_weather", static_cast<bool>(v.weather)},
      {"cloud_layer", static_cast<bool>(impl_->cloud_targets.layer)},
      {"cloud_distance", static_cast<bool>(impl_->cloud_targets.distance)},
      {"cloud_blue_noise", impl_->cloud_reprojection.blueNoiseAllocated()},
      {"cloud_history", impl_->cloud_reprojection.historyAllocated()},
      {"cloud_shadow_map", static_cast<bool>(impl_->cloud_shadow_map)}};
  for (const auto& [name, allocated] : clouds) {
    if (allocated) names.push_back(name);
  }
  return names;
}

GLuint Renderer::lutTexture(const std::string& name) const {
  const std::pair<const char*, const LutTexture*> luts[] = {
      {"transmittance_lut", &impl_->transmittance_lut}, {"multiple_scattering_lut", &impl_->multiple_scattering.total},
      {"irradiance_lut", &impl_->irradiance_lut}, {"sky_view_lut", &impl_->sky_view_lut}};
  for (const auto& [n, lut] : luts) {
    if (name == n) return lut->id();
  }
  throw std::invalid_argument("no LUT named " + name);
}

}  // namespace sky
