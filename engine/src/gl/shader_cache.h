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
  explicit ShaderCache(ShaderFiles files) : files_(std::move(files)) {}
  // A folder that overrides the compiled-in files (tests with shaders of their own).
  explicit ShaderCache(const std::string& override_dir) : files_(override_dir) {}
  GLuint program(const ProgramDesc& desc);
  const ShaderFiles& files() const { return files_; }
  size_t size() const { return programs_.size(); }

 private:
  Shader compile(GLenum stage, const std::string& file, const Defines& defines);
  ShaderFiles files_;
  std::map<std::string, Program> programs_;
};

// Compiles one stage on the current context and returns the mapped log ("" when it compiled).
// Used by the shader lint test.
std::string compileStageLog(const ShaderFiles& files, const std::string& file, GLenum stage,
                            const Defines& defines);

}  // namespace sky::gl
