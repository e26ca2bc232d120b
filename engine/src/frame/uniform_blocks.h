#pragma once
// One uniform buffer per contract binding point (contract/bindings.glsl). set() uploads a block
// struct into the buffer of its binding; bind() binds them all for a frame (a host may have
// rebound the points between frames; the GL state guard restores its bindings after ours).
#include <array>

#include "contract/contract.h"
#include "gl/handles.h"

namespace sky {

class UniformBlocks {
 public:
  UniformBlocks() {
    for (gl::Buffer& b : buffers_) b = gl::createBuffer();
  }
  template <class Block>
  void set(const Block& block) {
    static_assert(Block::kBinding >= 0 && Block::kBinding < contract::BLOCK_COUNT);
    // Re-specified, not updated in place: the previous contents may still be in flight.
    glNamedBufferData(buffers_[Block::kBinding].id(), sizeof block, &block, GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, Block::kBinding, buffers_[Block::kBinding].id());
  }
  void bindAll() const {
    for (int i = 0; i < contract::BLOCK_COUNT; ++i) {
      glBindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(i), buffers_[static_cast<size_t>(i)].id());
    }
  }
  GLuint buffer(int binding) const { return buffers_[static_cast<size_t>(binding)].id(); }

 private:
  std::array<gl::Buffer, contract::BLOCK_COUNT> buffers_;
};

}  // namespace sky
