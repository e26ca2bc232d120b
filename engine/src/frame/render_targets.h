#pragma once
// The renderer's own 2D targets, allocated on first use, so a frame allocates only what its
// planned passes write. Indexed by TargetId (no names are built per frame).
#include <array>
#include <string>
#include <vector>

#include "gl/handles.h"

namespace sky {

enum class TargetId {
  Radiance,    // RGBA32F physical radiance (the frame's colour when no host target is given)
  SceneDepth,  // DEPTH_COMPONENT32F of the demo terrain
  Tonemapped,  // RGBA8 sRGB
  Count
};
const char* targetName(TargetId id);  // "radiance", "scene_depth", "tonemapped"

struct RenderTarget {
  gl::Texture texture;
  gl::Framebuffer framebuffer;  // colour targets: the texture alone at attachment 0
  int width = 0, height = 0;
  GLenum format = 0;
  explicit operator bool() const { return static_cast<bool>(texture); }
};

class RenderTargets {
 public:
  // The target, (re)allocated when its size or format changed; depth formats get no framebuffer.
  RenderTarget& get(TargetId id, int width, int height, GLenum internal_format);
  const RenderTarget* find(TargetId id) const;
  // A framebuffer with both (allocated) targets attached, re-made when either is reallocated.
  GLuint colorDepthFramebuffer(TargetId color, TargetId depth);
  std::vector<std::string> names() const;  // of the allocated ones

 private:
  std::array<RenderTarget, static_cast<size_t>(TargetId::Count)> targets_;
  gl::Framebuffer color_depth_;
  GLuint color_depth_textures_[2] = {0, 0};
};

}  // namespace sky
