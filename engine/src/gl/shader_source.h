#pragma once
// GLSL source assembly: resolves #include "file" (relative to the including file, then to the
// shader root, in ShaderFiles; each file once per program), injects permutation #defines after #version, and
// keeps a table of source-string numbers so driver messages can be rewritten as file:line.
#include <string>
#include <utility>
#include <vector>

#include "gl/shader_files.h"

namespace sky::gl {

using Defines = std::vector<std::pair<std::string, std::string>>;

struct ShaderSource {
  std::string text;                 // what the driver compiles
  std::vector<std::string> files;   // source-string number -> file name (relative to the root)
};

// Throws std::runtime_error naming file:line for a missing include or a missing #version.
ShaderSource assembleShader(const ShaderFiles& files, const std::string& file, const Defines& defines);

// Rewrites "N:L(C):" (Mesa) and "N(L) :" (NVIDIA) prefixes in a driver log to "file:L:".
std::string mapDriverLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace sky::gl
