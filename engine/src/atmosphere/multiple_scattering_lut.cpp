#include "atmosphere/multiple_scattering_lut.h"

#include <utility>

#include "frame/bindings.h"

namespace sky {

void runMultipleScatteringLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                              MultipleScatteringLuts& luts) {
  bool directional = false;
  for (const auto& [k, v] : defines) directional = directional || (k == "SKY_MS_DIRECTIONAL" && v == "1");
  const int size = q.multiple_scattering_size;
  if (!directional) {
    luts.total.ensure(size, size);
    luts.order_a = {};
    luts.order_b = {};
    const GLuint program = shaders.program({"", "", "atmosphere/multiple_scattering_lut.comp", {}});
    glProgramUniform1i(program, 0, q.multiple_scattering_steps);
    glProgramUniform1i(program, 1, q.multiple_scattering_sqrt_directions);
    luts.total.dispatch(program);
    return;
  }
  // Successive orders on the SH grid: order n reads L_{n-1} and writes L_n and the running total.
  luts.total.ensure(size, size, false, 10);
  luts.order_a.ensure(size, size, false, 10);
  luts.order_b.ensure(size, size, false, 10);
  const GLuint program = shaders.program({"", "", "atmosphere/directional_ms_lut.comp", {}});
  glUseProgram(program);
  LutTexture* previous = &luts.order_b;
  LutTexture* current = &luts.order_a;
  for (int order = 1; order <= q.multiple_scattering_orders; ++order) {
    const bool first = order == 1;
    glProgramUniform1i(program, 0, first ? q.multiple_scattering_steps : q.multiple_scattering_higher_steps);
    glProgramUniform1i(program, 1, first ? q.multiple_scattering_sqrt_directions
                                         : q.multiple_scattering_higher_sqrt_directions);
    glProgramUniform1i(program, 2, order);
    glBindImageTexture(0, luts.total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(1, current->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindTextureUnit(binding::kUnitPreviousOrder, previous->id());
    glDispatchCompute(static_cast<GLuint>((size + 7) / 8), static_cast<GLuint>((size + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    std::swap(previous, current);
  }
  glBindTextureUnit(binding::kUnitPreviousOrder, 0);
  if (q.multiple_scattering_orders >= 2) {
    // After the swap `previous` holds c^N and `current` c^{N-1}.
    const GLuint tail = shaders.program({"", "", "atmosphere/directional_ms_tail.comp", {}});
    glUseProgram(tail);
    glBindImageTexture(0, luts.total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(1, previous->id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindImageTexture(2, current->id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
}

}  // namespace sky
