#include "frame/render_targets.h"

#include <stdexcept>

namespace sky {

RenderTarget& RenderTargets::get(const std::string& name, int width, int height, GLenum internal_format) {
  RenderTarget& t = targets_[name];
  if (t.texture && t.width == width && t.height == height && t.format == internal_format) return t;
  t.texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.texture.id(), 1, internal_format, width, height);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  t.framebuffer = gl::createFramebuffer();
  glNamedFramebufferTexture(t.framebuffer.id(), GL_COLOR_ATTACHMENT0, t.texture.id(), 0);
  if (glCheckNamedFramebufferStatus(t.framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("render target " + name + " is incomplete");
  }
  t.width = width;
  t.height = height;
  t.format = internal_format;
  return t;
}

RenderTarget& RenderTargets::getDepth(const std::string& name, int width, int height) {
  RenderTarget& t = targets_[name];
  if (t.texture && t.width == width && t.height == height) return t;
  t.texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.texture.id(), 1, GL_DEPTH_COMPONENT32F, width, height);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  t.framebuffer.reset();
  t.width = width;
  t.height = height;
  t.format = GL_DEPTH_COMPONENT32F;
  return t;
}

const RenderTarget* RenderTargets::find(const std::string& name) const {
  auto it = targets_.find(name);
  return it == targets_.end() ? nullptr : &it->second;
}

std::vector<std::string> RenderTargets::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : targets_) out.push_back(k);
  return out;
}

}  // namespace sky
