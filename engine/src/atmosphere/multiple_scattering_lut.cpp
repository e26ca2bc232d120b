#include "atmosphere/multiple_scattering_lut.h"

namespace sky {

void runMultipleScatteringLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, LutTexture& lut) {
  lut.ensure(q.multiple_scattering_size, q.multiple_scattering_size);
  const GLuint program = shaders.program({"", "", "atmosphere/multiple_scattering_lut.comp", {}});
  glProgramUniform1i(program, 0, q.multiple_scattering_steps);
  glProgramUniform1i(program, 1, q.multiple_scattering_sqrt_directions);
  lut.dispatch(program);
}

}  // namespace sky
