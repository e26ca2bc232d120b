#include "atmosphere/sky_view_lut.h"

namespace sky {

void runSkyViewLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                   LutTexture& lut) {
  lut.ensure(q.sky_view_width, q.sky_view_height, /*repeat_u=*/true);
  const GLuint program = shaders.program({"", "", "atmosphere/sky_view_lut.comp", defines});
  glProgramUniform1i(program, 0, q.sky_view_steps);
  lut.dispatch(program);
}

}  // namespace sky
