#include "atmosphere/irradiance_lut.h"

namespace sky {

void runIrradianceLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                      LutTexture& lut) {
  lut.ensure(q.irradiance_width, q.irradiance_height);
  const GLuint program = shaders.program({"", "", "atmosphere/irradiance_lut.comp", defines});
  glProgramUniform1i(program, 0, q.irradiance_steps);
  glProgramUniform1i(program, 1, q.irradiance_sqrt_directions);
  lut.dispatch(program);
}

}  // namespace sky
