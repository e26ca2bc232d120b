#include "sky/renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atmosphere/atmosphere_params.h"
#include "clouds/cloud_params.h"
#include "frame/pass_context.h"
#include "frame/pass_table.h"
#include "frame/readback.h"
#include "frame/view_params.h"
#include "gl/gl_state.h"
#include "gl/gpu_timer.h"
#include "lighting/lighting_query.h"
#include "sky/model/atmosphere_file.h"
#include "sky/model/units.h"
#include "sky/testing.h"

namespace sky {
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
          p.id == PassId::CloudMarch
              ? "for cloud_march: (clouds.quality.steps + 8) * (clouds.quality.light_steps + 2 + "
                "min(clouds.ms_octaves + 1, 8)) must be <= 65535: lower clouds.quality.steps or clouds.quality.light_steps"
              : "for brute_force_sky: primary_steps * (light_steps + 1) + light_steps must be <= 65535";
      throw std::invalid_argument(p.name + " needs " + std::to_string(p.loop_iterations) +
                                  " shader loop iterations per pixel; llvmpipe runs at most 65535 (" + knobs + ")");
    }
  }
}

gl::TimingMode timingMode(PassTiming t) {
  switch (t) {
    case PassTiming::Off: return gl::TimingMode::Off;
    case PassTiming::Queries: return gl::TimingMode::Queries;
    case PassTiming::Synchronous: return gl::TimingMode::Synchronous;
  }
  return gl::TimingMode::Off;
}

// The clouds' fields whose change needs a new plan: all but the field's motion (wind, time,
// offset), which the cloud block carries every frame.
CloudsDesc planningFields(CloudsDesc c) {
  c.offset_m[0] = c.offset_m[1] = 0;
  c.wind_mps[0] = c.wind_mps[1] = 0;
  c.time_s = 0;
  return c;
}

// What the plan depends on: the content's version and what the view decides.
struct PlanKey {
  long long content_version = -1;
  bool camera_inside = true, host_geometry = false, equirect = false;
  bool operator==(const PlanKey&) const = default;
};

// The inputs the sky-view LUT was built for. A view whose camera altitude and sun zenith differ
// from them by less than the LUT can show (1 mm or 1e-6 of the altitude, 1e-6 rad: changes of
// order 1e-6 in a LUT accurate to ~1e-3) reuses it: a turning camera's matrices give its
// position back with rounding noise, which must not rebuild the LUT every frame.
struct SkyViewKey {
  long long atmosphere_version = -1;
  double camera_altitude_m = -1, sun_zenith_rad = -1;
  bool serves(const SkyViewKey& o) const {
    return atmosphere_version == o.atmosphere_version &&
           std::abs(camera_altitude_m - o.camera_altitude_m) <= std::max(1e-3, 1e-6 * o.camera_altitude_m) &&
           std::abs(sun_zenith_rad - o.sun_zenith_rad) <= 1e-6;
  }
};

}  // namespace

struct Renderer::Impl {
  Context& context;
  RendererOptions options;
  gl::ShaderCache shaders;
  gl::GpuTimers timers;
  UniformBlocks blocks;
  RenderTargets targets;
  gl::VertexArray empty_vao = gl::createVertexArray();
  AtmosphereLuts luts;
  CloudResources clouds;
  LightingQuery lighting;

  // Content.
  Scene content;  // camera and size unused: they are the view's
  OutputRequest output;
  model::Atmosphere atmosphere;
  contract::AtmosphereBlock atmosphere_block{};
  double atmosphere_top_altitude_m = 0;
  // Versions: content (any change that can change the plan), atmosphere (the LUTs' inputs).
  long long content_version = 0, atmosphere_version = 0;
  long long built_atmosphere_version = -1;
  SkyViewKey built_sky_view;

  // The plan and its compiled programs.
  FramePlan plan;
  std::vector<std::vector<GLuint>> programs;
  PlanKey plan_key;
  long long plan_version = 0;

  // This frame.
  FrameView view;
  FrameTarget target;
  gl::Framebuffer host_framebuffer;
  GLuint host_framebuffer_color = 0;
  std::vector<PassTime> times;
  bool has_frame = false;

  // The last setScene, and whether plan() describes its view (setScene and renderFrame) or the
  // host's last one (render).
  Scene scene;
  View scene_view;
  bool scene_view_current = true;

  Impl(Context& c, const RendererOptions& o)
      : context(c),
        options(o),
        shaders(o.shader_dir.empty() ? gl::shaderFilesFromEnvironment() : gl::ShaderFiles(o.shader_dir)),
        timers(timingMode(o.timing)) {
    clouds.reprojection.setJitter(o.cloud_jitter);
    loadAtmosphere(content.atmosphere);
  }

  // Loads and converts; commits only if both succeed.
  void loadAtmosphere(const AtmosphereDesc& desc) {
    validateAtmosphereDesc(desc);
    model::Atmosphere a = loadChannelAtmosphere(desc.preset, desc.file);
    commitAtmosphere(std::move(a));
  }
  void commitAtmosphere(model::Atmosphere a) {
    const contract::AtmosphereBlock block = toAtmosphereBlock(a);
    const double top = a.top_radius_m - a.bottom_radius_m;
    if (content.clouds.enabled) validateSceneAgainstAtmosphere(content, top);
    atmosphere = std::move(a);
    atmosphere_block = block;
    atmosphere_top_altitude_m = top;
    blocks.set(frameAtmosphereBlock());
    ++atmosphere_version;
    ++content_version;
  }

  // The atmosphere block as the passes read it: without the Mie table where the quality or the
  // model leaves it out (multiple_scattering_lut.cpp then bakes none).
  contract::AtmosphereBlock frameAtmosphereBlock() const {
    contract::AtmosphereBlock b = atmosphere_block;
    if (!content.sky.quality.multiple_scattering_mie_table ||
        content.sky.multiple_scattering != MultipleScatteringModel::Directional) {
      b.mie_table_component = -1;
    }
    return b;
  }

  PlanContext planContext(const FrameView& v) const {
    PlanContext c;
    c.atmosphere_top_altitude_m = atmosphere_top_altitude_m;
    c.camera_altitude_m = v.camera_altitude_m;
    c.host_geometry = v.host_geometry;
    c.equirect = v.equirect;
    return c;
  }

  // Replans when the content changed or the view crossed what the plan depends on.
  void ensurePlan(const FrameView& v) {
    const PlanKey key{content_version, v.camera_altitude_m < atmosphere_top_altitude_m, v.host_geometry, v.equirect};
    if (key == plan_key) return;
    FramePlan p = planFrame(content, output, planContext(v));
    checkDriverLimits(p, context.info());
    std::vector<std::vector<GLuint>> progs;
    for (const PlannedPass& pass : p.passes) {
      std::vector<GLuint>& ids = progs.emplace_back();
      for (const ShaderProgram& s : pass.programs) {
        ids.push_back(shaders.program({s.vertex, s.fragment, s.compute, s.defines}));
      }
    }
    plan = std::move(p);
    programs = std::move(progs);
    plan_key = key;
    ++plan_version;
  }

  bool due(const PlannedPass& p, const FrameView& v) const {
    switch (p.schedule) {
      case PassSchedule::AtmosphereChange: return built_atmosphere_version != atmosphere_version;
      case PassSchedule::SkyViewChange:
        return built_atmosphere_version != atmosphere_version ||
               !built_sky_view.serves(SkyViewKey{atmosphere_version, v.camera_altitude_m, v.sun_zenith_rad});
      case PassSchedule::CloudSeedChange:
        return p.id == PassId::CloudNoise ? clouds.volumes.noise_seed != content.clouds.seed
                                          : clouds.volumes.weather_seed != content.clouds.seed;
      case PassSchedule::EveryFrame: return true;
    }
    return true;
  }

  // The frame's colour: the host's (composited in place) or the renderer's radiance target.
  void prepareTarget(const View& v) {
    target = {};
    if (v.host.color_texture != 0) {
      if (!host_framebuffer || host_framebuffer_color != v.host.color_texture) {
        host_framebuffer = gl::createFramebuffer();
        glNamedFramebufferTexture(host_framebuffer.id(), GL_COLOR_ATTACHMENT0, v.host.color_texture, 0);
        if (glCheckNamedFramebufferStatus(host_framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
          host_framebuffer = {};
          throw std::invalid_argument("View.host.color_texture cannot be rendered to (an RGBA16F or RGBA32F 2D texture)");
        }
        host_framebuffer_color = v.host.color_texture;
      }
      target = {host_framebuffer.id(), v.host.color_texture, v.host.depth_texture, v.x, v.y, v.width, v.height};
      return;
    }
    const RenderTarget& r = targets.get(TargetId::Radiance, v.width, v.height, GL_RGBA32F);
    target = {r.framebuffer.id(), r.texture.id(), 0, 0, 0, v.width, v.height};
  }

  void bindTextures() const {
    glBindTextureUnit(contract::UNIT_TRANSMITTANCE, luts.transmittance.id());
    glBindTextureUnit(contract::UNIT_SUN_TRANSMITTANCE, luts.sun_transmittance.id());
    glBindTextureUnit(contract::UNIT_MULTIPLE_SCATTERING, luts.multiple_scattering.total.id());
    glBindTextureUnit(contract::UNIT_MULTIPLE_SCATTERING_MIE, luts.multiple_scattering.mie_total.id());
    glBindTextureUnit(contract::UNIT_IRRADIANCE, luts.irradiance.id());
    glBindTextureUnit(contract::UNIT_SKY_VIEW, luts.sky_view.id());
    glBindTextureUnit(contract::UNIT_AERIAL_PERSPECTIVE, luts.aerial_perspective.inscatter.id());
    glBindTextureUnit(contract::UNIT_AERIAL_TRANSMITTANCE, luts.aerial_perspective.transmittance.id());
    glBindTextureUnit(contract::UNIT_DEPTH, target.depth_texture);
    glBindTextureUnit(contract::UNIT_CLOUD_BASE, clouds.volumes.base.id());
    glBindTextureUnit(contract::UNIT_CLOUD_DETAIL, clouds.volumes.detail.id());
    glBindTextureUnit(contract::UNIT_CLOUD_CURL, clouds.volumes.curl.id());
    glBindTextureUnit(contract::UNIT_CLOUD_WEATHER, clouds.volumes.weather.id());
    // The composite reads the resolved full-resolution layer under reprojection.
    const bool resolved = clouds.reprojection.resolvedLayer() != 0;
    glBindTextureUnit(contract::UNIT_CLOUD_LAYER,
                      resolved ? clouds.reprojection.resolvedLayer() : clouds.targets.layer.id());
    glBindTextureUnit(contract::UNIT_CLOUD_DISTANCE,
                      resolved ? clouds.reprojection.resolvedAux() : clouds.targets.distance.id());
    glBindTextureUnit(contract::UNIT_CLOUD_SHADOW_DEPTH, clouds.shadow_map.depth.id());
    glBindTextureUnit(contract::UNIT_CLOUD_SHADOW_RANGE, clouds.shadow_map.range.id());
  }

  const std::vector<PassTime>& render(const View& v) {
    if ((v.host.color_texture == 0) != (v.host.depth_texture == 0)) {
      throw std::invalid_argument("View.host: give both color_texture and depth_texture, or neither");
    }
    FrameView fv = makeFrameView(v, content.sun, atmosphere.bottom_radius_m, content.sky_march);
    if (v.host.color_texture == 0) {  // the renderer's own target starts at its origin
      fv.block.viewport_origin[0] = fv.block.viewport_origin[1] = 0.0f;
    }
    ensurePlan(fv);
    gl::StateGuard guard;
    view = fv;
    prepareTarget(v);
    blocks.set(view.block);
    const contract::AtmosphereBlock frame_atmosphere = frameAtmosphereBlock();
    blocks.set(frame_atmosphere);
    if (content.clouds.enabled) blocks.set(makeCloudBlock(content.clouds, view));
    blocks.bindAll();
    PassContext ctx{shaders, blocks, targets, content, view, target, luts, clouds, frame_atmosphere, empty_vao.id(), plan_version};
    times.clear();
    timers.beginFrame(plan.passes.size());
    bool atmosphere_built = false;
    for (size_t i = 0; i < plan.passes.size(); ++i) {
      const PlannedPass& pass = plan.passes[i];
      if (!due(pass, view)) continue;
      bindTextures();
      ctx.pass = &pass;
      ctx.programs = &programs[i];
      timers.begin(i);
      passDesc(pass.id).run(ctx);
      const double cpu_ms = timers.end(i);
      gl::pollErrors(pass.name.c_str());
      times.push_back({passDesc(pass.id).name, 0.0, cpu_ms, timers.fragmentInvocations(i), timers.computeInvocations(i)});
      if (pass.schedule == PassSchedule::AtmosphereChange) atmosphere_built = true;
      if (pass.id == PassId::SkyViewLut) built_sky_view = {atmosphere_version, view.camera_altitude_m, view.sun_zenith_rad};
    }
    if (atmosphere_built) {
      built_atmosphere_version = atmosphere_version;
      ++luts.builds;
    }
    // Times of this frame (synchronous) or the newest finished one (queries), by plan position.
    size_t k = 0;
    for (size_t i = 0; i < plan.passes.size() && k < times.size(); ++i) {
      if (times[k].name == plan.passes[i].name) times[k++].gpu_ms = timers.gpuMs(i);
    }
    has_frame = true;
    return times;
  }
};

Renderer::Renderer(Context& context, RendererOptions options)
    : impl_(std::make_unique<Impl>(context, options)) {}

Renderer::~Renderer() = default;

void Renderer::setAtmosphere(const AtmosphereDesc& atmosphere) {
  if (atmosphere == impl_->content.atmosphere) return;
  impl_->loadAtmosphere(atmosphere);
  impl_->content.atmosphere = atmosphere;
}

void Renderer::setAtmosphere(const model::Atmosphere& atmosphere) {
  model::validateAtmosphere(atmosphere);
  if (atmosphere.wavelengths_nm != model::channelWavelengths()) {
    throw std::invalid_argument("atmosphere.wavelengths_nm must be the channel wavelengths 680, 550, 440 nm");
  }
  impl_->commitAtmosphere(atmosphere);
  impl_->content.atmosphere = {"", "(set in code: " + atmosphere.name + ")"};
}

void Renderer::setSky(const SkyDesc& sky) {
  Scene& c = impl_->content;
  if (sky == c.sky) return;
  validateSky(sky);
  const bool luts = !(sky.quality == c.sky.quality) || sky.multiple_scattering != c.sky.multiple_scattering;
  c.sky = sky;
  if (luts) ++impl_->atmosphere_version;
  ++impl_->content_version;
}

void Renderer::setSkyMarch(const SkyMarchQuality& quality) {
  Scene& c = impl_->content;
  if (quality == c.sky_march) return;
  validateSkyMarch(quality);
  c.sky_march = quality;
  ++impl_->content_version;
}

void Renderer::setSun(const SunDesc& sun) {
  if (sun == impl_->content.sun) return;
  validateSun(sun);
  impl_->content.sun = sun;  // the view, the sky-view LUT and the cloud block follow it per frame
}

void Renderer::setClouds(const CloudsDesc& clouds) {
  Scene& c = impl_->content;
  if (clouds == c.clouds) return;
  validateClouds(clouds);
  if (clouds.enabled) {
    Scene s;
    s.clouds = clouds;
    validateSceneAgainstAtmosphere(s, impl_->atmosphere_top_altitude_m);
  }
  const bool replan = !(planningFields(clouds) == planningFields(c.clouds));
  c.clouds = clouds;
  if (replan) ++impl_->content_version;
}

void Renderer::setTerrain(const TerrainDesc& terrain) {
  Scene& c = impl_->content;
  if (terrain == c.terrain) return;
  validateTerrain(terrain);
  c.terrain = terrain;
  ++impl_->content_version;
}

void Renderer::setExposure(const ExposureDesc& exposure) {
  Scene& c = impl_->content;
  if (exposure == c.exposure) return;
  validateExposure(exposure);
  c.exposure = exposure;
  ++impl_->content_version;
}

void Renderer::setOutput(const OutputRequest& output) {
  if (output == impl_->output) return;
  impl_->output = output;
  ++impl_->content_version;
}

const std::vector<PassTime>& Renderer::render(const View& view) {
  impl_->scene_view_current = false;
  return impl_->render(view);
}

void Renderer::setScene(const Scene& scene, const OutputRequest& output) {
  validateScene(scene);
  Impl& m = *impl_;
  // Everything is checked before anything is committed: a refused scene leaves the renderer as
  // it was.
  model::Atmosphere atm;
  const bool new_atmosphere = !(scene.atmosphere == m.content.atmosphere);
  double top = m.atmosphere_top_altitude_m;
  if (new_atmosphere) {
    atm = loadChannelAtmosphere(scene.atmosphere.preset, scene.atmosphere.file);
    (void)toAtmosphereBlock(atm);
    top = atm.top_radius_m - atm.bottom_radius_m;
  }
  validateSceneAgainstAtmosphere(scene, top);
  const View v = sceneCaptureView(scene);
  {
    FrameView fv = makeFrameView(v, scene.sun, new_atmosphere ? atm.bottom_radius_m : m.atmosphere.bottom_radius_m,
                                 scene.sky_march);
    PlanContext ctx = m.planContext(fv);
    ctx.atmosphere_top_altitude_m = top;
    checkDriverLimits(planFrame(scene, output, ctx), m.context.info());
  }
  if (new_atmosphere) {
    // Checked against the new clouds (above), committed with the old ones; setClouds follows.
    const CloudsDesc old_clouds = m.content.clouds;
    m.content.clouds = scene.clouds;
    m.commitAtmosphere(std::move(atm));
    m.content.clouds = old_clouds;
    m.content.atmosphere = scene.atmosphere;
  }
  setSky(scene.sky);
  setSkyMarch(scene.sky_march);
  setSun(scene.sun);
  setClouds(scene.clouds);
  setTerrain(scene.terrain);
  setExposure(scene.exposure);
  setOutput(output);
  m.scene = scene;
  m.scene_view = v;
  m.scene_view_current = true;
}

const std::vector<PassTime>& Renderer::renderFrame() {
  impl_->scene_view_current = true;
  return impl_->render(impl_->scene_view);
}

View Renderer::sceneView() const { return impl_->scene_view; }

const Scene& Renderer::scene() const { return impl_->scene; }

const FramePlan& Renderer::plan() const {
  Impl& m = *impl_;
  // For the view the next frame is likely to render: the scene's, or the host's last.
  if (m.scene_view_current || !m.has_frame) {
    const View& v = m.scene_view.width > 0 ? m.scene_view : sceneCaptureView(m.scene);
    m.ensurePlan(makeFrameView(v, m.content.sun, m.atmosphere.bottom_radius_m, m.content.sky_march));
  } else {
    m.ensurePlan(m.view);
  }
  return m.plan;
}

Image Renderer::readRadiance() const {
  const Impl& m = *impl_;
  if (!m.has_frame) throw std::logic_error("readRadiance: no frame rendered");
  gl::StateGuard guard;
  return readTextureRegion(m.target.color_texture, m.target.x, m.target.y, m.target.width, m.target.height, 3);
}

Image Renderer::readCloudLayer() const {
  const CloudResources& c = impl_->clouds;
  if (!c.targets) throw std::logic_error("readCloudLayer: no cloud frame rendered (clouds.enabled false?)");
  gl::StateGuard guard;
  const CloudReprojection& r = c.reprojection;
  if (r.resolvedLayer()) return readTextureRegion(r.resolvedLayer(), 0, 0, r.width(), r.height(), 4);
  return readTextureRegion(c.targets.layer.id(), 0, 0, c.targets.width, c.targets.height, 4);
}

Image Renderer::readCloudDistance() const {
  const CloudResources& c = impl_->clouds;
  if (!c.targets) throw std::logic_error("readCloudDistance: no cloud frame rendered (clouds.enabled false?)");
  gl::StateGuard guard;
  const CloudReprojection& r = c.reprojection;
  if (r.resolvedAux()) return readTextureRegion(r.resolvedAux(), 0, 0, r.width(), r.height(), 1);
  return readTextureRegion(c.targets.distance.id(), 0, 0, c.targets.width, c.targets.height, 1);
}

Image Renderer::readTonemapped() const {
  const RenderTarget* t = impl_->targets.find(TargetId::Tonemapped);
  if (!t || !impl_->plan.has("tonemap")) throw std::logic_error("readTonemapped: no tonemap pass planned");
  gl::StateGuard guard;
  return readTextureRegion(t->texture.id(), 0, 0, t->width, t->height, 3);
}

glm::dmat3 Renderer::radianceToLinearSrgb() const {
  if (!impl_->has_frame) throw std::logic_error("radianceToLinearSrgb: no frame rendered");
  return sky::radianceToLinearSrgb(impl_->view.sun_zenith_rad, impl_->view.camera_altitude_m);
}

void Renderer::blitTonemapped(unsigned framebuffer, int width, int height) const {
  const RenderTarget* t = impl_->targets.find(TargetId::Tonemapped);
  if (!t) throw std::logic_error("blitTonemapped: no tonemap pass planned");
  gl::StateGuard guard;
  glBlitNamedFramebuffer(t->framebuffer.id(), framebuffer, 0, 0, t->width, t->height, 0, 0, width, height,
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

SunLight Renderer::sunLight(const glm::dvec3& world_position_m) {
  Impl& m = *impl_;
  if (m.built_atmosphere_version != m.atmosphere_version) {
    throw std::logic_error("sunLight: render a frame first (the atmosphere LUTs are not built)");
  }
  gl::StateGuard guard;
  return m.lighting.sun(world_position_m, m.content, m.atmosphere, m.view, m.luts, m.clouds, m.blocks, m.shaders);
}

SkyAmbient Renderer::skyAmbient(const glm::dvec3& world_position_m) {
  Impl& m = *impl_;
  if (m.built_atmosphere_version != m.atmosphere_version) {
    throw std::logic_error("skyAmbient: render a frame first (the atmosphere LUTs are not built)");
  }
  gl::StateGuard guard;
  return m.lighting.ambient(world_position_m, m.content, m.atmosphere, m.view, m.luts, m.blocks, m.shaders);
}

HostLightingResources Renderer::lightingResources() const {
  const Impl& m = *impl_;
  return {m.luts.transmittance.id(), m.luts.aerial_perspective.inscatter.id(),
          m.luts.aerial_perspective.transmittance.id(), m.content.sky.quality.aerial_perspective_distance_m};
}

// Test hooks (sky/testing.h).
struct RendererTesting {
  static Renderer::Impl& impl(const Renderer& r) { return *r.impl_; }
};

namespace testing {

VolumeImage readCloudVolume(const Renderer& r, const std::string& name) {
  gl::StateGuard guard;
  return sky::readCloudVolume(RendererTesting::impl(r).clouds.volumes, name);
}

std::vector<std::string> allocatedTextures(const Renderer& r) {
  const Renderer::Impl& m = RendererTesting::impl(r);
  std::vector<std::string> names = m.targets.names();
  const std::pair<const char*, const LutTexture*> luts[] = {{"transmittance_lut", &m.luts.transmittance},
                                                            {"sun_transmittance_lut", &m.luts.sun_transmittance},
                                                            {"multiple_scattering_lut", &m.luts.multiple_scattering.total},
                                                            {"multiple_scattering_mie_lut", &m.luts.multiple_scattering.mie_total},
                                                            {"irradiance_lut", &m.luts.irradiance},
                                                            {"sky_view_lut", &m.luts.sky_view}};
  for (const auto& [name, lut] : luts) {
    if (*lut) names.push_back(name);
  }
  if (m.luts.aerial_perspective.size > 0) names.push_back("aerial_perspective_lut");
  const CloudResources& c = m.clouds;
  const std::pair<const char*, bool> clouds[] = {
      {"cloud_base_noise", static_cast<bool>(c.volumes.base)}, {"cloud_detail_noise", static_cast<bool>(c.volumes.detail)},
      {"cloud_curl_noise", static_cast<bool>(c.volumes.curl)}, {"cloud_weather", static_cast<bool>(c.volumes.weather)},
      {"cloud_layer", static_cast<bool>(c.targets.layer)}, {"cloud_distance", static_cast<bool>(c.targets.distance)},
      {"cloud_blue_noise", c.reprojection.blueNoiseAllocated()}, {"cloud_history", c.reprojection.historyAllocated()},
      {"cloud_shadow_map", static_cast<bool>(c.shadow_map)}};
  for (const auto& [name, allocated] : clouds) {
    if (allocated) names.push_back(name);
  }
  return names;
}

unsigned lutTexture(const Renderer& r, const std::string& name) {
  const Renderer::Impl& m = RendererTesting::impl(r);
  const std::pair<const char*, const LutTexture*> luts[] = {{"transmittance_lut", &m.luts.transmittance},
                                                            {"sun_transmittance_lut", &m.luts.sun_transmittance},
                                                            {"multiple_scattering_lut", &m.luts.multiple_scattering.total},
                                                            {"multiple_scattering_mie_lut", &m.luts.multiple_scattering.mie_total},
                                                            {"irradiance_lut", &m.luts.irradiance},
                                                            {"sky_view_lut", &m.luts.sky_view}};
  for (const auto& [n, lut] : luts) {
    if (name == n) return lut->id();
  }
  throw std::invalid_argument("no LUT named " + name);
}

void invalidateLuts(Renderer& r) {
  Renderer::Impl& m = RendererTesting::impl(r);
  m.built_atmosphere_version = -1;
  m.built_sky_view = {};
}

std::vector<std::string> passesDue(Renderer& r, const View& view) {
  Renderer::Impl& m = RendererTesting::impl(r);
  const FrameView fv = makeFrameView(view, m.content.sun, m.atmosphere.bottom_radius_m, m.content.sky_march);
  m.ensurePlan(fv);
  std::vector<std::string> out;
  for (const PlannedPass& p : m.plan.passes) {
    if (m.due(p, fv)) out.push_back(p.name);
  }
  return out;
}

long long planBuilds(const Renderer& r) { return RendererTesting::impl(r).plan_version; }

}  // namespace testing
}  // namespace sky
