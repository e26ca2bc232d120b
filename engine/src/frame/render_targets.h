#pragma once
// Named colour targets (texture + framebuffer) allocated on first use, so a frame allocates only
// what its planned passes write.
#include <map>
#include <string>
#include <vector>

#include "gl/handles.h"

namespace sky {

struct RenderTarget {
  gl::Texture texture;
  gl::Framebuffer framebuffer;
  int width = 0, height = 0;
  GLenum format = 0;
};

class RenderTargets {
 public:
  // Returns the target `name`, (re)allocating it when its size or format changed.
  RenderTarget& get(const std::string& name, int width, int height, GLenum internal_format);
  // A DEPTH_COMPONENT32F texture (no framebuffer of its own: attach it to a colour target's).
  RenderTarget& getDepth(const std::string& name, int width, int height);
  const RenderTarget* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, RenderTarget> targets_;
};

}  // namespace sky
