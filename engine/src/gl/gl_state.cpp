#include "gl/gl_state.h"

#include <algorithm>
#include <string>

namespace sky::gl {
namespace {

constexpr GLenum kPackParams[6] = {GL_PACK_ALIGNMENT,    GL_PACK_ROW_LENGTH,  GL_PACK_IMAGE_HEIGHT,
                                   GL_PACK_SKIP_ROWS,    GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES};
constexpr GLenum kUnpackParams[6] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH,  GL_UNPACK_IMAGE_HEIGHT,
                                     GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES};
constexpr GLint kDefaultPack[6] = {4, 0, 0, 0, 0, 0};

GLint get(GLenum e) {
  GLint v = 0;
  glGetIntegerv(e, &v);
  return v;
}

GLint drawBufferCount() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &n);
  return std::min(n, kMaxDrawBuffers);
}

void setEnabled(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }

// A name that was deleted while bound is no longer an object: restore 0 for it.
GLuint alive(GLint name, GLboolean (*is)(GLuint)) {
  return name != 0 && is(static_cast<GLuint>(name)) ? static_cast<GLuint>(name) : 0;
}

}  // namespace

GlState GlState::capture() {
  GlState s;
  s.draw_framebuffer = get(GL_DRAW_FRAMEBUFFER_BINDING);
  s.read_framebuffer = get(GL_READ_FRAMEBUFFER_BINDING);
  s.program = get(GL_CURRENT_PROGRAM);
  s.program_pipeline = get(GL_PROGRAM_PIPELINE_BINDING);
  s.vertex_array = get(GL_VERTEX_ARRAY_BINDING);
  s.active_texture = get(GL_ACTIVE_TEXTURE);
  s.array_buffer = get(GL_ARRAY_BUFFER_BINDING);
  s.uniform_buffer = get(GL_UNIFORM_BUFFER_BINDING);
  s.shader_storage_buffer = get(GL_SHADER_STORAGE_BUFFER_BINDING);
  s.pixel_pack_buffer = get(GL_PIXEL_PACK_BUFFER_BINDING);
  s.pixel_unpack_buffer = get(GL_PIXEL_UNPACK_BUFFER_BINDING);
  s.draw_indirect_buffer = get(GL_DRAW_INDIRECT_BUFFER_BINDING);
  s.dispatch_indirect_buffer = get(GL_DISPATCH_INDIRECT_BUFFER_BINDING);
  for (int u = 0; u < contract::UNIT_COUNT; ++u) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
    TextureUnit& t = s.texture_units[static_cast<size_t>(u)];
    t.tex_2d = get(GL_TEXTURE_BINDING_2D);
    t.tex_3d = get(GL_TEXTURE_BINDING_3D);
    t.tex_2d_array = get(GL_TEXTURE_BINDING_2D_ARRAY);
    t.tex_cube = get(GL_TEXTURE_BINDING_CUBE_MAP);
    t.sampler = get(GL_SAMPLER_BINDING);
  }
  glActiveTexture(static_cast<GLenum>(s.active_texture));
  for (int i = 0; i < contract::IMAGE_COUNT; ++i) {
    ImageUnit& m = s.image_units[static_cast<size_t>(i)];
    const GLuint k = static_cast<GLuint>(i);
    glGetIntegeri_v(GL_IMAGE_BINDING_NAME, k, &m.name);
    glGetIntegeri_v(GL_IMAGE_BINDING_LEVEL, k, &m.level);
    glGetIntegeri_v(GL_IMAGE_BINDING_LAYERED, k, &m.layered);
    glGetIntegeri_v(GL_IMAGE_BINDING_LAYER, k, &m.layer);
    glGetIntegeri_v(GL_IMAGE_BINDING_ACCESS, k, &m.access);
    glGetIntegeri_v(GL_IMAGE_BINDING_FORMAT, k, &m.format);
  }
  for (int i = 0; i < contract::BLOCK_COUNT; ++i) {
    BufferBinding& b = s.uniform_bindings[static_cast<size_t>(i)];
    const GLuint k = static_cast<GLuint>(i);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, k, &b.name);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_START, k, &b.start);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, k, &b.size);
  }
  for (int i = 0; i < 6; ++i) {
    s.pack[i] = get(kPackParams[i]);
    s.unpack[i] = get(kUnpackParams[i]);
  }
  glGetIntegerv(GL_VIEWPORT, s.viewport);
  glGetIntegerv(GL_SCISSOR_BOX, s.scissor_box);
  s.scissor_test = glIsEnabled(GL_SCISSOR_TEST);
  s.depth_test = glIsEnabled(GL_DEPTH_TEST);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &s.depth_mask);
  s.cull_face = glIsEnabled(GL_CULL_FACE);
  s.stencil_test = glIsEnabled(GL_STENCIL_TEST);
  s.depth_clamp = glIsEnabled(GL_DEPTH_CLAMP);
  s.rasterizer_discard = glIsEnabled(GL_RASTERIZER_DISCARD);
  s.framebuffer_srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
  s.polygon_offset_fill = glIsEnabled(GL_POLYGON_OFFSET_FILL);
  s.multisample = glIsEnabled(GL_MULTISAMPLE);
  s.sample_mask = glIsEnabled(GL_SAMPLE_MASK);
  s.dither = glIsEnabled(GL_DITHER);
  s.primitive_restart = glIsEnabled(GL_PRIMITIVE_RESTART);
  const GLint n = drawBufferCount();
  for (GLint i = 0; i < n; ++i) {
    s.blend[static_cast<size_t>(i)] = glIsEnabledi(GL_BLEND, static_cast<GLuint>(i));
    glGetBooleani_v(GL_COLOR_WRITEMASK, static_cast<GLuint>(i), &s.color_mask[static_cast<size_t>(4 * i)]);
  }
  s.blend_src_rgb = get(GL_BLEND_SRC_RGB);
  s.blend_dst_rgb = get(GL_BLEND_DST_RGB);
  s.blend_src_alpha = get(GL_BLEND_SRC_ALPHA);
  s.blend_dst_alpha = get(GL_BLEND_DST_ALPHA);
  s.blend_equation_rgb = get(GL_BLEND_EQUATION_RGB);
  s.blend_equation_alpha = get(GL_BLEND_EQUATION_ALPHA);
  glGetFloatv(GL_BLEND_COLOR, s.blend_color);
  s.depth_func = get(GL_DEPTH_FUNC);
  s.cull_face_mode = get(GL_CULL_FACE_MODE);
  s.front_face = get(GL_FRONT_FACE);
  glGetIntegerv(GL_POLYGON_MODE, s.polygon_mode);
  s.clip_origin = get(GL_CLIP_ORIGIN);
  s.clip_depth_mode = get(GL_CLIP_DEPTH_MODE);
  glGetDoublev(GL_DEPTH_RANGE, s.depth_range);
  return s;
}

void GlState::restore() const {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, alive(draw_framebuffer, glIsFramebuffer));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, alive(read_framebuffer, glIsFramebuffer));
  // A program or VAO deleted while current stays alive only until unbound: restore only what
  // still exists.
  glUseProgram(alive(program, glIsProgram));
  glBindProgramPipeline(alive(program_pipeline, glIsProgramPipeline));
  glBindVertexArray(alive(vertex_array, glIsVertexArray));
  for (size_t u = 0; u < texture_units.size(); ++u) {
    const TextureUnit& t = texture_units[u];
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
    glBindTexture(GL_TEXTURE_2D, alive(t.tex_2d, glIsTexture));
    glBindTexture(GL_TEXTURE_3D, alive(t.tex_3d, glIsTexture));
    glBindTexture(GL_TEXTURE_2D_ARRAY, alive(t.tex_2d_array, glIsTexture));
    glBindTexture(GL_TEXTURE_CUBE_MAP, alive(t.tex_cube, glIsTexture));
    glBindSampler(static_cast<GLuint>(u), alive(t.sampler, glIsSampler));
  }
  glActiveTexture(static_cast<GLenum>(active_texture));
  for (size_t i = 0; i < image_units.size(); ++i) {
    const ImageUnit& m = image_units[i];
    const GLuint name = alive(m.name, glIsTexture);
    glBindImageTexture(static_cast<GLuint>(i), name, m.level, static_cast<GLboolean>(m.layered), m.layer,
                       static_cast<GLenum>(m.access), name ? static_cast<GLenum>(m.format) : GL_R8);
  }
  for (size_t i = 0; i < uniform_bindings.size(); ++i) {
    const BufferBinding& b = uniform_bindings[i];
    const GLuint name = alive(b.name, glIsBuffer);
    if (name != 0 && b.size > 0) {
      glBindBufferRange(GL_UNIFORM_BUFFER, static_cast<GLuint>(i), name, static_cast<GLintptr>(b.start),
                        static_cast<GLsizeiptr>(b.size));
    } else {
      glBindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(i), name);
    }
  }
  // The generic bindings last: glBindBuffer{Base,Range} above set them too.
  glBindBuffer(GL_ARRAY_BUFFER, alive(array_buffer, glIsBuffer));
  glBindBuffer(GL_UNIFORM_BUFFER, alive(uniform_buffer, glIsBuffer));
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, alive(shader_storage_buffer, glIsBuffer));
  glBindBuffer(GL_PIXEL_PACK_BUFFER, alive(pixel_pack_buffer, glIsBuffer));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, alive(pixel_unpack_buffer, glIsBuffer));
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, alive(draw_indirect_buffer, glIsBuffer));
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, alive(dispatch_indirect_buffer, glIsBuffer));
  for (int i = 0; i < 6; ++i) {
    glPixelStorei(kPackParams[i], pack[i]);
    glPixelStorei(kUnpackParams[i], unpack[i]);
  }
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glScissor(scissor_box[0], scissor_box[1], scissor_box[2], scissor_box[3]);
  setEnabled(GL_SCISSOR_TEST, scissor_test);
  setEnabled(GL_DEPTH_TEST, depth_test);
  glDepthMask(depth_mask);
  setEnabled(GL_CULL_FACE, cull_face);
  setEnabled(GL_STENCIL_TEST, stencil_test);
  setEnabled(GL_DEPTH_CLAMP, depth_clamp);
  setEnabled(GL_RASTERIZER_DISCARD, rasterizer_discard);
  setEnabled(GL_FRAMEBUFFER_SRGB, framebuffer_srgb);
  setEnabled(GL_POLYGON_OFFSET_FILL, polygon_offset_fill);
  setEnabled(GL_MULTISAMPLE, multisample);
  setEnabled(GL_SAMPLE_MASK, sample_mask);
  setEnabled(GL_DITHER, dither);
  setEnabled(GL_PRIMITIVE_RESTART, primitive_restart);
  const size_t n = static_cast<size_t>(drawBufferCount());
  for (size_t i = 0; i < n; ++i) {
    const GLuint k = static_cast<GLuint>(i);
    blend[i] ? glEnablei(GL_BLEND, k) : glDisablei(GL_BLEND, k);
    glColorMaski(k, color_mask[4 * i], color_mask[4 * i + 1], color_mask[4 * i + 2], color_mask[4 * i + 3]);
  }
  glBlendFuncSeparate(static_cast<GLenum>(blend_src_rgb), static_cast<GLenum>(blend_dst_rgb),
                      static_cast<GLenum>(blend_src_alpha), static_cast<GLenum>(blend_dst_alpha));
  glBlendEquationSeparate(static_cast<GLenum>(blend_equation_rgb), static_cast<GLenum>(blend_equation_alpha));
  glBlendColor(blend_color[0], blend_color[1], blend_color[2], blend_color[3]);
  glDepthFunc(static_cast<GLenum>(depth_func));
  glCullFace(static_cast<GLenum>(cull_face_mode));
  glFrontFace(static_cast<GLenum>(front_face));
  glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygon_mode[0]));
  glClipControl(static_cast<GLenum>(clip_origin), static_cast<GLenum>(clip_depth_mode));
  glDepthRange(depth_range[0], depth_range[1]);
}

std::vector<std::string> GlState::differences(const GlState& o) const {
  std::vector<std::string> d;
  auto diff = [&](bool differs, const std::string& name) {
    if (differs) d.push_back(name);
  };
  diff(draw_framebuffer != o.draw_framebuffer, "draw framebuffer");
  diff(read_framebuffer != o.read_framebuffer, "read framebuffer");
  diff(program != o.program, "program");
  diff(program_pipeline != o.program_pipeline, "program pipeline");
  diff(vertex_array != o.vertex_array, "vertex array");
  diff(active_texture != o.active_texture, "active texture");
  diff(array_buffer != o.array_buffer, "array buffer");
  diff(uniform_buffer != o.uniform_buffer, "uniform buffer (generic)");
  diff(shader_storage_buffer != o.shader_storage_buffer, "shader storage buffer (generic)");
  diff(pixel_pack_buffer != o.pixel_pack_buffer, "pixel pack buffer");
  diff(pixel_unpack_buffer != o.pixel_unpack_buffer, "pixel unpack buffer");
  diff(draw_indirect_buffer != o.draw_indirect_buffer, "draw indirect buffer");
  diff(dispatch_indirect_buffer != o.dispatch_indirect_buffer, "dispatch indirect buffer");
  for (size_t u = 0; u < texture_units.size() && u < o.texture_units.size(); ++u) {
    const TextureUnit &a = texture_units[u], &b = o.texture_units[u];
    const std::string unit = "texture unit " + std::to_string(u);
    diff(a.tex_2d != b.tex_2d, unit + " 2D");
    diff(a.tex_3d != b.tex_3d, unit + " 3D");
    diff(a.tex_2d_array != b.tex_2d_array, unit + " 2D array");
    diff(a.tex_cube != b.tex_cube, unit + " cube map");
    diff(a.sampler != b.sampler, unit + " sampler");
  }
  for (size_t i = 0; i < image_units.size() && i < o.image_units.size(); ++i) {
    const ImageUnit &a = image_units[i], &b = o.image_units[i];
    diff(a.name != b.name || a.level != b.level || a.layered != b.layered || a.layer != b.layer ||
             a.access != b.access || (a.name != 0 && a.format != b.format),
         "image unit " + std::to_string(i));
  }
  for (size_t i = 0; i < uniform_bindings.size() && i < o.uniform_bindings.size(); ++i) {
    const BufferBinding &a = uniform_bindings[i], &b = o.uniform_bindings[i];
    diff(a.name != b.name || a.start != b.start || a.size != b.size, "uniform buffer binding " + std::to_string(i));
  }
  for (int i = 0; i < 6; ++i) {
    diff(pack[i] != o.pack[i], "pack parameter " + std::to_string(i));
    diff(unpack[i] != o.unpack[i], "unpack parameter " + std::to_string(i));
  }
  for (int i = 0; i < 4; ++i) {
    diff(viewport[i] != o.viewport[i], "viewport");
    diff(scissor_box[i] != o.scissor_box[i], "scissor box");
    diff(blend_color[i] != o.blend_color[i], "blend colour");
  }
  diff(scissor_test != o.scissor_test, "scissor test");
  diff(depth_test != o.depth_test, "depth test");
  diff(depth_mask != o.depth_mask, "depth mask");
  diff(cull_face != o.cull_face, "cull face");
  diff(stencil_test != o.stencil_test, "stencil test");
  diff(depth_clamp != o.depth_clamp, "depth clamp");
  diff(rasterizer_discard != o.rasterizer_discard, "rasterizer discard");
  diff(framebuffer_srgb != o.framebuffer_srgb, "framebuffer sRGB");
  diff(polygon_offset_fill != o.polygon_offset_fill, "polygon offset fill");
  diff(multisample != o.multisample, "multisample");
  diff(sample_mask != o.sample_mask, "sample mask");
  diff(dither != o.dither, "dither");
  diff(primitive_restart != o.primitive_restart, "primitive restart");
  diff(blend != o.blend, "blend enables");
  diff(color_mask != o.color_mask, "colour masks");
  diff(blend_src_rgb != o.blend_src_rgb || blend_dst_rgb != o.blend_dst_rgb || blend_src_alpha != o.blend_src_alpha ||
           blend_dst_alpha != o.blend_dst_alpha,
       "blend function");
  diff(blend_equation_rgb != o.blend_equation_rgb || blend_equation_alpha != o.blend_equation_alpha, "blend equation");
  diff(depth_func != o.depth_func, "depth function");
  diff(cull_face_mode != o.cull_face_mode, "cull face mode");
  diff(front_face != o.front_face, "front face");
  diff(polygon_mode[0] != o.polygon_mode[0], "polygon mode");
  diff(clip_origin != o.clip_origin || clip_depth_mode != o.clip_depth_mode, "clip control");
  diff(depth_range[0] != o.depth_range[0] || depth_range[1] != o.depth_range[1], "depth range");
  return d;
}

void setEngineDefaults() {
  glBindProgramPipeline(0);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  for (int u = 0; u < contract::UNIT_COUNT; ++u) glBindSampler(static_cast<GLuint>(u), 0);
  for (int i = 0; i < 6; ++i) {
    glPixelStorei(kPackParams[i], kDefaultPack[i]);
    glPixelStorei(kUnpackParams[i], kDefaultPack[i]);
  }
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_RASTERIZER_DISCARD);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_SAMPLE_MASK);
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDepthRange(0.0, 1.0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

}  // namespace sky::gl
