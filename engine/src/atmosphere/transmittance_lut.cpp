#include "atmosphere/transmittance_lut.h"

#include "frame/bindings.h"

namespace sky {

void runTransmittanceLut(gl::ShaderCache& shaders, const TransmittanceLutQuality& q, LutTexture& lut,
                         LutTexture& sun_lut) {
  lut.ensure(q.width, q.height);
  const GLuint program = shaders.program({"", "", "atmosphere/transmittance_lut.comp", {}});
  glProgramUniform1i(program, 0, q.segments);
  lut.dispatch(program);
  sun_lut.ensure(q.width, q.height);
  glBindTextureUnit(binding::kUnitTransmittance, lut.id());
  sun_lut.dispatch(shaders.program({"", "", "atmosphere/sun_transmittance_lut.comp", {}}));
}

}  // namespace sky
