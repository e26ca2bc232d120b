// The engine leaves a host's GL state as it found it: a hostile host state (every binding the
// engine touches set to something else: framebuffers, program, pipeline, VAO, textures and
// samplers on every contract unit, image units, uniform-buffer ranges, pack/unpack state and
// buffers, viewport, scissor, blend, depth, cull, colour masks, clip control, sRGB writes) is
// snapshotted, frames of every permutation the planner chooses are rendered, readbacks and
// lighting queries made, and the snapshot taken again must be identical. The images rendered
// under the hostile state must also equal those rendered from a clean one.
#include <string>
#include <vector>

#include "cloud_test_scene.h"
#include "contract/contract.h"
#include "gl/gl_state.h"
#include "gl/handles.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

class GlStateTest : public GlTest {};

// A host's state, deliberately unlike the engine's defaults.
struct HostileState {
  gl::Framebuffer draw_fb = gl::createFramebuffer(), read_fb = gl::createFramebuffer();
  gl::Texture color = gl::createTexture(GL_TEXTURE_2D);
  std::vector<gl::Texture> tex2d, tex3d;
  GLuint samplers[4] = {};
  gl::Buffer ubo = gl::createBuffer(), pack = gl::createBuffer();
  gl::VertexArray vao = gl::createVertexArray();
  GLuint pipeline = 0;

  HostileState() {
    glTextureStorage2D(color.id(), 1, GL_RGBA8, 8, 8);
    glNamedFramebufferTexture(draw_fb.id(), GL_COLOR_ATTACHMENT0, color.id(), 0);
    glNamedFramebufferTexture(read_fb.id(), GL_COLOR_ATTACHMENT0, color.id(), 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_fb.id());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fb.id());
    glCreateProgramPipelines(1, &pipeline);
    glBindProgramPipeline(pipeline);
    glBindVertexArray(vao.id());
    glCreateSamplers(4, samplers);
    for (int u = 0; u < contract::UNIT_COUNT; ++u) {
      gl::Texture& t2 = tex2d.emplace_back(gl::createTexture(GL_TEXTURE_2D));
      glTextureStorage2D(t2.id(), 1, GL_RGBA8, 4, 4);
      gl::Texture& t3 = tex3d.emplace_back(gl::createTexture(GL_TEXTURE_3D));
      glTextureStorage3D(t3.id(), 1, GL_RGBA8, 2, 2, 2);
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
      glBindTexture(GL_TEXTURE_2D, t2.id());
      glBindTexture(GL_TEXTURE_3D, t3.id());
      glBindSampler(static_cast<GLuint>(u), samplers[u % 4]);
    }
    glActiveTexture(GL_TEXTURE5);
    for (int i = 0; i < contract::IMAGE_COUNT; ++i) {
      glBindImageTexture(static_cast<GLuint>(i), tex2d[static_cast<size_t>(i)].id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA8);
    }
    glNamedBufferData(ubo.id(), 4096, nullptr, GL_DYNAMIC_DRAW);
    for (int i = 0; i < contract::BLOCK_COUNT; ++i) {
      glBindBufferRange(GL_UNIFORM_BUFFER, static_cast<GLuint>(i), ubo.id(), 256 * i, 256);
    }
    glNamedBufferData(pack.id(), 1 << 20, nullptr, GL_STREAM_READ);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pack.id());
    glBindBuffer(GL_ARRAY_BUFFER, ubo.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3);
    glViewport(1, 2, 3, 4);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 2);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glColorMaski(0, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    glDepthRange(0.25, 0.75);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_CLAMP);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  }
  ~HostileState() {
    glBindProgramPipeline(0);
    glDeleteProgramPipelines(1, &pipeline);
    for (int u = 0; u < contract::UNIT_COUNT; ++u) glBindSampler(static_cast<GLuint>(u), 0);
    glDeleteSamplers(4, samplers);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl::setEngineDefaults();
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
    glViewport(0, 0, 1, 1);
  }
};

// Scenes that together plan every pass and permutation switch.
std::vector<std::pair<std::string, Scene>> permutationScenes() {
  std::vector<std::pair<std::string, Scene>> out;
  Scene s;
  s.width = 12;
  s.height = 8;
  s.sky.quality = atmosphereQualityLevel("low");
  out.push_back({"sky-view LUT", s});
  Scene hillaire = s;
  hillaire.sky.multiple_scattering = MultipleScatteringModel::Hillaire;
  out.push_back({"hillaire", hillaire});
  Scene per_pixel = s;
  per_pixel.sky.method = SkyMethod::PerPixel;
  out.push_back({"per-pixel march", per_pixel});
  Scene brute = s;
  brute.sky.method = SkyMethod::BruteForce;
  brute.sky_march = {8, 2};
  out.push_back({"brute force", brute});
  Scene orbit = s;
  orbit.camera.altitude_m = 400e3;
  out.push_back({"orbit", orbit});
  Scene equirect = s;
  equirect.camera.projection = Projection::Equirect;
  out.push_back({"equirect", equirect});
  Scene terrain = s;
  terrain.terrain.enabled = true;
  terrain.terrain.cells = 8;
  out.push_back({"terrain", terrain});
  Scene clouds = smallCloudScene(12, 8);
  clouds.sky.quality = s.sky.quality;
  clouds.clouds.quality.steps = 8;
  clouds.clouds.quality.light_steps = 2;
  out.push_back({"clouds fragment", clouds});
  Scene compute = clouds;
  compute.clouds.quality.pass = CloudPass::Compute;
  out.push_back({"clouds compute", compute});
  Scene shadowed = clouds;
  shadowed.clouds.quality.shadow_map = true;
  shadowed.clouds.quality.shadow_map_size = 16;
  shadowed.clouds.quality.shadow_atmosphere = true;
  shadowed.terrain = terrain.terrain;
  out.push_back({"clouds shadow map over terrain", shadowed});
  Scene reprojected = clouds;
  reprojected.clouds.quality.reprojection = true;
  reprojected.clouds.quality.reprojection_pixels = 4;
  out.push_back({"clouds reprojected", reprojected});
  return out;
}

TEST_F(GlStateTest, HostStateSurvivesFramesOfEveryPermutationAndDoesNotChangeThem) {
  Renderer r(glContext());
  // Clean-state images first.
  std::vector<Image> clean;
  for (const auto& [name, scene] : permutationScenes()) {
    r.setScene(scene, OutputRequest{true});
    r.renderFrame();
    r.renderFrame();
    clean.push_back(r.readRadiance());
  }
  const HostileState host;
  const gl::GlState before = gl::GlState::capture();
  size_t i = 0;
  for (const auto& [name, scene] : permutationScenes()) {
    SCOPED_TRACE(name);
    r.setScene(scene, OutputRequest{true});
    r.renderFrame();
    r.renderFrame();
    const Image img = r.readRadiance();
    (void)r.readTonemapped();
    if (scene.clouds.enabled) (void)r.readCloudLayer();
    (void)r.sunLight({0, 0, 10});
    (void)r.skyAmbient({0, 0, 10});
    const std::vector<std::string> diff = before.differences(gl::GlState::capture());
    EXPECT_TRUE(diff.empty()) << "changed: " << ::testing::PrintToString(diff);
    // The hostile state must not reach the engine's passes either.
    ASSERT_EQ(img.pixels.size(), clean[i].pixels.size());
    size_t mismatches = 0;
    for (size_t k = 0; k < img.pixels.size(); ++k) mismatches += img.pixels[k] != clean[i].pixels[k];
    EXPECT_EQ(mismatches, 0u) << "pixels that differ from the clean-state frame";
    ++i;
  }
}

}  // namespace
}  // namespace sky::test
