#pragma once
// Compiles and links programs once per (stage files, permutation defines) and keeps them for the
// context's lifetime. Compile and link errors throw std::runtime_error with file:line messages
// in the original file names.
#include <map>
#include <string>

#include "gl/handles.h"
#include "gl/shader_source.h"

namespace sky::gl {

struct ProgramDesc {
  std::string vertex, fragment, compute;  // files relative to the shader root; empty = unused
  Defines defines;
  std::string key() const;
};

class ShaderCache {
 public:
  explicit ShaderCache(std::string root) : root_(std::move(root)) {}
  GLuint program(const ProgramDesc& desc);
  const std::string& root() const { return root_; }
  size_t size() const { return programs_.size(); }

 private:
  Shader compile(GLenum stage, const std::string& file, const Defines& defines);
  std::string root_;
  std::map<std::string, Program> programs_;
};

// Compiles one stage on the current context and returns the mapped log ("" when it compiled).
// Used by the shader lint test.
std::string compileStageLog(const std::string& root, const std::string& file, GLenum stage,
                            const Defines& defines);

// The default shader root: $SKY_SHADER_DIR if set, else the source tree's shaders/.
std::string defaultShaderRoot();

}  // namespace sky::gl
