#pragma once
// What a pass driver runs with: the renderer's resources, the content, this frame's view and
// colour target, and the running pass with its compiled programs. Every driver has the same
// signature, void run(PassContext&), and is reached through the pass table (frame/pass_table.h).
#include <vector>

#include "atmosphere/aerial_perspective_lut.h"
#include "atmosphere/lut_texture.h"
#include "atmosphere/multiple_scattering_lut.h"
#include "clouds/cloud_march.h"
#include "clouds/cloud_noise.h"
#include "clouds/cloud_reprojection.h"
#include "clouds/cloud_shadow_map.h"
#include "frame/render_targets.h"
#include "frame/uniform_blocks.h"
#include "frame/view_params.h"
#include "gl/shader_cache.h"
#include "sky/frame_plan.h"
#include "sky/scene.h"

namespace sky {

// The atmosphere's LUTs.
struct AtmosphereLuts {
  LutTexture transmittance, sun_transmittance, irradiance, sky_view;
  MultipleScatteringLuts multiple_scattering;
  AerialPerspectiveLut aerial_perspective;
  long long builds = 0;  // times transmittance, multiple-scattering and irradiance LUTs were built
};

// The clouds' GPU resources.
struct CloudResources {
  CloudVolumes volumes;
  CloudTargets targets;
  CloudReprojection reprojection;  // clouds.quality.reprojection: history and blue-noise jitter
  CloudShadowMap shadow_map;
};

// Where this frame's colour goes: the renderer's radiance target or the host's colour texture
// (composited in place), and the depth of the opaque geometry in it (0: none).
struct FrameTarget {
  GLuint framebuffer = 0;
  GLuint color_texture = 0;
  GLuint depth_texture = 0;
  int x = 0, y = 0, width = 0, height = 0;
};

struct PassContext {
  gl::ShaderCache& shaders;
  UniformBlocks& blocks;
  RenderTargets& targets;
  const Scene& content;  // the content fields (camera and size belong to the view)
  const FrameView& view;
  FrameTarget& frame;
  AtmosphereLuts& luts;
  CloudResources& clouds;
  const contract::AtmosphereBlock& atmosphere_block;  // as this frame's passes read it (Mie table on or off)
  GLuint empty_vao;
  long long plan_version;  // changes whenever the plan is rebuilt
  const PlannedPass* pass = nullptr;
  const std::vector<GLuint>* programs = nullptr;  // the running pass's, in its order
  GLuint program(size_t i = 0) const { return programs->at(i); }
};

// Draws the full-screen triangle into `framebuffer` over the viewport with `program`.
inline void drawFullscreen(const PassContext& ctx, GLuint framebuffer, int x, int y, int width, int height,
                           GLuint program) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glViewport(x, y, width, height);
  glUseProgram(program);
  glBindVertexArray(ctx.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

// Dispatches `program` over width x height invocations in the contract's 2D work groups, then
// makes its image writes visible to later texture fetches, image loads and readbacks.
inline void dispatch2D(GLuint program, int width, int height) {
  glUseProgram(program);
  glDispatchCompute(contract::groups(width, contract::GROUP_SIZE_2D), contract::groups(height, contract::GROUP_SIZE_2D), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace sky
