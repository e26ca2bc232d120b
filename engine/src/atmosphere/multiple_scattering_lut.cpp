#include "atmosphere/multiple_scattering_lut.h"

#include <algorithm>
#include <utility>

#include "frame/pass_context.h"

namespace sky {

static_assert(contract::MIE_TABLE_LAYERS == contract::MIE_TABLE_COS * contract::MIE_TABLE_PHI);
static_assert(contract::MIE_TABLE_MODES % 4 == 0);

void runMultipleScatteringLut(PassContext& ctx) {
  const AtmosphereQuality& q = ctx.content.sky.quality;
  MultipleScatteringLuts& luts = ctx.luts.multiple_scattering;
  const int size = q.multiple_scattering_size;
  contract::MultipleScatteringLutParams params{};
  if (ctx.content.sky.multiple_scattering == MultipleScatteringModel::Hillaire) {
    luts.total.ensure(size, size);
    luts.order_a = {};
    luts.order_b = {};
    luts.mie_total = {};
    luts.mie_order_a = {};
    luts.mie_order_b = {};
    luts.mie_kernel = {};
    params.ray_steps = q.multiple_scattering_steps;
    params.sqrt_directions = q.multiple_scattering_sqrt_directions;
    ctx.blocks.set(params);
    luts.total.dispatch(ctx.program(0));
    return;
  }
  // Successive orders on the SH grid: order n reads L_{n-1} and writes L_n and the running total.
  luts.total.ensure(size, size, 10);
  luts.order_a.ensure(size, size, 10);
  luts.order_b.ensure(size, size, 10);
  // The Mie table: kernels per altitude row first (one texel column per field node of either
  // node set, a row per view cosine, MIE_TABLE_MODES / 4 layers per altitude row).
  const bool mie = ctx.atmosphere_block.mie_table_component >= 0;
  params.lut_rows = size;
  params.mie_modes = 0;
  if (mie) {
    luts.mie_total.ensure(size, size, contract::MIE_TABLE_LAYERS);
    luts.mie_order_a.ensure(size, size, contract::MIE_TABLE_LAYERS);
    luts.mie_order_b.ensure(size, size, contract::MIE_TABLE_LAYERS);
    luts.mie_kernel.ensure(16 * (contract::COSINE_PANELS + contract::HIGHER_PANELS), contract::MIE_TABLE_COS,
                           size * contract::MIE_TABLE_MODES / 4);
    params.mie_modes = std::min(contract::MIE_TABLE_MODES, std::max(q.multiple_scattering_sqrt_directions,
                                                                    q.multiple_scattering_higher_sqrt_directions));
    ctx.blocks.set(params);
    glBindImageTexture(contract::IMAGE_OUT_0, luts.mie_kernel.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    dispatch2D(ctx.program(2), contract::MIE_TABLE_COS, size);
    glBindImageTexture(contract::IMAGE_OUT_3, luts.mie_total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindTextureUnit(contract::UNIT_MS_MIE_KERNEL, luts.mie_kernel.id());
  } else {
    luts.mie_total = {};
    luts.mie_order_a = {};
    luts.mie_order_b = {};
    luts.mie_kernel = {};
  }
  const GLuint program = ctx.program(0);
  LutTexture* previous = &luts.order_b;
  LutTexture* current = &luts.order_a;
  LutTexture* previous_mie = &luts.mie_order_b;
  LutTexture* current_mie = &luts.mie_order_a;
  for (int order = 1; order <= q.multiple_scattering_orders; ++order) {
    const bool first = order == 1;
    params.ray_steps = first ? q.multiple_scattering_steps : q.multiple_scattering_higher_steps;
    params.sqrt_directions = first ? q.multiple_scattering_sqrt_directions : q.multiple_scattering_higher_sqrt_directions;
    params.order = order;
    ctx.blocks.set(params);
    glBindImageTexture(contract::IMAGE_OUT_0, luts.total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(contract::IMAGE_OUT_1, current->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindTextureUnit(contract::UNIT_PREVIOUS_ORDER, previous->id());
    if (mie) {
      glBindImageTexture(contract::IMAGE_OUT_4, current_mie->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
      glBindTextureUnit(contract::UNIT_PREVIOUS_MIE_ORDER, previous_mie->id());
    }
    dispatch2D(program, size, size);
    std::swap(previous, current);
    std::swap(previous_mie, current_mie);
  }
  glBindTextureUnit(contract::UNIT_PREVIOUS_ORDER, 0);
  glBindTextureUnit(contract::UNIT_PREVIOUS_MIE_ORDER, 0);
  glBindTextureUnit(contract::UNIT_MS_MIE_KERNEL, 0);
  if (q.multiple_scattering_orders >= 2) {
    // After the swap `previous` holds c^N and `current` c^{N-1}. One work group reduces them all.
    glUseProgram(ctx.program(1));
    glBindImageTexture(contract::IMAGE_OUT_0, luts.total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(contract::IMAGE_OUT_1, previous->id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindImageTexture(contract::IMAGE_IN_2, current->id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    if (mie) {
      glBindImageTexture(contract::IMAGE_OUT_3, luts.mie_total.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
      glBindImageTexture(contract::IMAGE_OUT_4, previous_mie->id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    }
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  }
}

}  // namespace sky
