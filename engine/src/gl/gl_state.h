#pragma once
// The GL state a host can have set and a frame of the engine changes: captured before the
// engine's work, reset to what the passes assume, and restored after, so the host's state
// survives every frame (tests/gl/gl_state_test.cpp compares a longer list before and after).
#include <array>
#include <string>
#include <vector>

#include "contract/contract.h"
#include "gl/gl.h"

namespace sky::gl {

// Fixed-size, so a capture allocates nothing (a camera-only frame allocates nothing at all).
inline constexpr int kMaxDrawBuffers = 8;  // what GL 4.5 guarantees

struct GlState {
  struct TextureUnit {
    GLint tex_2d = 0, tex_3d = 0, tex_2d_array = 0, tex_cube = 0, sampler = 0;
  };
  struct ImageUnit {
    GLint name = 0, level = 0, layered = 0, layer = 0, access = 0, format = 0;
  };
  struct BufferBinding {
    GLint name = 0;
    GLint64 start = 0, size = 0;
  };
  GLint draw_framebuffer = 0, read_framebuffer = 0, program = 0, program_pipeline = 0, vertex_array = 0;
  GLint active_texture = 0, array_buffer = 0, uniform_buffer = 0, shader_storage_buffer = 0;
  GLint pixel_pack_buffer = 0, pixel_unpack_buffer = 0, draw_indirect_buffer = 0, dispatch_indirect_buffer = 0;
  std::array<TextureUnit, contract::UNIT_COUNT> texture_units;
  std::array<ImageUnit, contract::IMAGE_COUNT> image_units;
  std::array<BufferBinding, contract::BLOCK_COUNT> uniform_bindings;
  GLint pack[6] = {}, unpack[6] = {};  // alignment, row length, image height, skip rows, pixels, images
  GLint viewport[4] = {}, scissor_box[4] = {};
  GLboolean scissor_test = 0, depth_test = 0, depth_mask = 0, cull_face = 0, stencil_test = 0, depth_clamp = 0;
  GLboolean rasterizer_discard = 0, framebuffer_srgb = 0, polygon_offset_fill = 0, multisample = 0,
            sample_mask = 0, dither = 0, primitive_restart = 0;
  std::array<GLboolean, kMaxDrawBuffers> blend{};           // per draw buffer
  std::array<GLboolean, 4 * kMaxDrawBuffers> color_mask{};  // 4 per draw buffer
  GLint blend_src_rgb = 0, blend_dst_rgb = 0, blend_src_alpha = 0, blend_dst_alpha = 0;
  GLint blend_equation_rgb = 0, blend_equation_alpha = 0;
  GLfloat blend_color[4] = {};
  GLint depth_func = 0, cull_face_mode = 0, front_face = 0, polygon_mode[2] = {};
  GLint clip_origin = 0, clip_depth_mode = 0;
  GLdouble depth_range[2] = {};

  static GlState capture();
  void restore() const;
  // Names of the pieces of state that differ (empty: equal).
  std::vector<std::string> differences(const GlState& other) const;
};

// The state every engine pass assumes: what a fresh context has, with the pieces a host commonly
// changes (clip control, scissor, culling, sRGB writes, masks, samplers, pack buffers) reset.
void setEngineDefaults();

// Captures on construction, sets the engine's defaults, restores on destruction.
class StateGuard {
 public:
  StateGuard() : saved_(GlState::capture()) { setEngineDefaults(); }
  ~StateGuard() { saved_.restore(); }
  StateGuard(const StateGuard&) = delete;
  StateGuard& operator=(const StateGuard&) = delete;

 private:
  GlState saved_;
};

}  // namespace sky::gl
