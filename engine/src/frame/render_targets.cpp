#include "frame/render_targets.h"

#include <stdexcept>

namespace sky {

const char* targetName(TargetId id) {
  switch (id) {
    case TargetId::Radiance: return "radiance";
    case TargetId::SceneDepth: return "scene_depth";
    case TargetId::Tonemapped: return "tonemapped";
    case TargetId::Count: break;
  }
  return "?";
}

RenderTarget& RenderTargets::get(TargetId id, int width, int height, GLenum internal_format) {
  RenderTarget& t = targets_[static_cast<size_t>(id)];
  if (t.texture && t.width == width && t.height == height && t.format == internal_format) return t;
  t.texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.texture.id(), 1, internal_format, width, height);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  t.framebuffer.reset();
  if (internal_format != GL_DEPTH_COMPONENT32F) {
    t.framebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(t.framebuffer.id(), GL_COLOR_ATTACHMENT0, t.texture.id(), 0);
    if (glCheckNamedFramebufferStatus(t.framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(std::string("render target ") + targetName(id) + " is incomplete");
    }
  }
  t.width = width;
  t.height = height;
  t.format = internal_format;
  return t;
}

const RenderTarget* RenderTargets::find(TargetId id) const {
  const RenderTarget& t = targets_[static_cast<size_t>(id)];
  return t ? &t : nullptr;
}

GLuint RenderTargets::colorDepthFramebuffer(TargetId color, TargetId depth) {
  const RenderTarget& c = targets_[static_cast<size_t>(color)];
  const RenderTarget& d = targets_[static_cast<size_t>(depth)];
  if (!c || !d) throw std::logic_error("colorDepthFramebuffer: allocate both targets first");
  if (!color_depth_ || color_depth_textures_[0] != c.texture.id() || color_depth_textures_[1] != d.texture.id()) {
    color_depth_ = gl::createFramebuffer();
    glNamedFramebufferTexture(color_depth_.id(), GL_COLOR_ATTACHMENT0, c.texture.id(), 0);
    glNamedFramebufferTexture(color_depth_.id(), GL_DEPTH_ATTACHMENT, d.texture.id(), 0);
    if (glCheckNamedFramebufferStatus(color_depth_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(std::string(targetName(color)) + " + " + targetName(depth) + " framebuffer is incomplete");
    }
    color_depth_textures_[0] = c.texture.id();
    color_depth_textures_[1] = d.texture.id();
  }
  return color_depth_.id();
}

std::vector<std::string> RenderTargets::names() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < targets_.size(); ++i) {
    if (targets_[i]) out.emplace_back(targetName(static_cast<TargetId>(i)));
  }
  return out;
}

}  // namespace sky
