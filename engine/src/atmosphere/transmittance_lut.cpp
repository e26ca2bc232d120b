#include "atmosphere/transmittance_lut.h"

namespace sky {

void runTransmittanceLut(gl::ShaderCache& shaders, const TransmittanceLutQuality& q, LutTexture& lut) {
  lut.ensure(q.width, q.height);
  const GLuint program = shaders.program({"", "", "atmosphere/transmittance_lut.comp", {}});
  glProgramUniform1i(program, 0, q.segments);
  lut.dispatch(program);
}

}  // namespace sky
