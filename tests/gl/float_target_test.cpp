// A float render target must read back exactly what the shader wrote: the EXR captures are
// compared in physical units, so no conversion may sit between shader and file.
#include <cstring>
#include <vector>

#include "frame/render_targets.h"
#include "gl/shader_cache.h"
#include "gl_test_env.h"
#include "temp_shader_dir.h"

namespace sky::test {
namespace {

class FloatTargetTest : public GlTest {};

// Normal floats of every exponent and sign: bits from a hash of the pixel with the exponent in
// [1, 254] (denormals may be flushed to zero by a rasterizer; that is not a readback error).
uint32_t patternBits(uint32_t x, uint32_t y, uint32_t c) {
  uint32_t h = x * 73856093u ^ y * 19349663u ^ c * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  const uint32_t exponent = 1u + (h >> 8) % 254u;
  return (h & 0x80000000u) | (exponent << 23) | (h & 0x007fffffu);
}

TEST_F(FloatTargetTest, ReadsBackExactBits) {
  TempShaderDir dir;
  dir.write("v.vert", "#version 450 core\nvoid main() { vec2 p = vec2((gl_VertexID & 1) * 4 - 1, "
                      "(gl_VertexID >> 1) * 4 - 1); gl_Position = vec4(p, 0.0, 1.0); }\n");
  dir.write("f.frag", R"(#version 450 core
layout(location = 0) out vec4 o;
uint bits(uint x, uint y, uint c) {
  uint h = x * 73856093u ^ y * 19349663u ^ c * 83492791u;
  h ^= h >> 13; h *= 0x5bd1e995u; h ^= h >> 15;
  uint e = 1u + (h >> 8) % 254u;
  return (h & 0x80000000u) | (e << 23) | (h & 0x007fffffu);
}
void main() {
  uvec2 p = uvec2(gl_FragCoord.xy);
  o = vec4(uintBitsToFloat(bits(p.x, p.y, 0u)), uintBitsToFloat(bits(p.x, p.y, 1u)),
           uintBitsToFloat(bits(p.x, p.y, 2u)), uintBitsToFloat(bits(p.x, p.y, 3u)));
}
)");
  gl::ShaderCache cache(dir.root());
  const GLuint program = cache.program({"v.vert", "f.frag", "", {}});
  RenderTargets targets;
  const int w = 37, h = 23;
  RenderTarget& t = targets.get(TargetId::Radiance, w, h, GL_RGBA32F);
  gl::VertexArray vao = gl::createVertexArray();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer.id());
  glViewport(0, 0, w, h);
  glUseProgram(program);
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(t.texture.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * 4), px.data());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  int mismatches = 0;
  for (uint32_t y = 0; y < static_cast<uint32_t>(h); ++y) {
    for (uint32_t x = 0; x < static_cast<uint32_t>(w); ++x) {
      for (uint32_t c = 0; c < 4; ++c) {
        uint32_t got = 0;
        std::memcpy(&got, &px[(y * static_cast<uint32_t>(w) + x) * 4 + c], 4);
        if (got != patternBits(x, y, c)) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << w * h * 4 << " values";
}

}  // namespace
}  // namespace sky::test
