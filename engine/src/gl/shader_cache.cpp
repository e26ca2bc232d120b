#include "gl/shader_cache.h"

#include <stdexcept>
#include <vector>

namespace sky::gl {
namespace {

std::string shaderLog(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string s(static_cast<size_t>(len > 0 ? len : 0), '\0');
  if (len > 0) glGetShaderInfoLog(shader, len, nullptr, s.data());
  while (!s.empty() && (s.back() == '\0' || s.back() == '\n')) s.pop_back();
  return s;
}

std::string programLog(GLuint program) {
  GLint len = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  std::string s(static_cast<size_t>(len > 0 ? len : 0), '\0');
  if (len > 0) glGetProgramInfoLog(program, len, nullptr, s.data());
  while (!s.empty() && (s.back() == '\0' || s.back() == '\n')) s.pop_back();
  return s;
}

// Compiles; returns the shader (0 on failure) and the mapped log.
std::pair<Shader, std::string> tryCompile(const ShaderFiles& files, const std::string& file,
                                          GLenum stage, const Defines& defines) {
  const ShaderSource src = assembleShader(files, file, defines);
  Shader shader(glCreateShader(stage));
  const char* text = src.text.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  std::string log = ok ? std::string() : mapDriverLog(shaderLog(shader.id()), src.files);
  if (!ok) shader.reset();
  return {std::move(shader), std::move(log)};
}

}  // namespace

std::string ProgramDesc::key() const {
  std::string k = vertex + "|" + fragment + "|" + compute;
  for (const auto& [name, value] : defines) k += "|" + name + "=" + value;
  return k;
}

Shader ShaderCache::compile(GLenum stage, const std::string& file, const Defines& defines) {
  auto [shader, log] = tryCompile(files_, file, stage, defines);
  if (!shader) throw std::runtime_error("shader compile failed: " + file + "\n" + log);
  return std::move(shader);
}

GLuint ShaderCache::program(const ProgramDesc& desc) {
  const std::string key = desc.key();
  if (auto it = programs_.find(key); it != programs_.end()) return it->second.id();

  std::vector<Shader> stages;
  if (!desc.compute.empty()) {
    if (!desc.vertex.empty() || !desc.fragment.empty()) {
      throw std::invalid_argument("a program is either compute or vertex+fragment: " + key);
    }
    stages.push_back(compile(GL_COMPUTE_SHADER, desc.compute, desc.defines));
  } else {
    if (desc.vertex.empty() || desc.fragment.empty()) {
      throw std::invalid_argument("a graphics program needs a vertex and a fragment stage: " + key);
    }
    stages.push_back(compile(GL_VERTEX_SHADER, desc.vertex, desc.defines));
    stages.push_back(compile(GL_FRAGMENT_SHADER, desc.fragment, desc.defines));
  }
  Program program(glCreateProgram());
  for (const Shader& s : stages) glAttachShader(program.id(), s.id());
  glLinkProgram(program.id());
  for (const Shader& s : stages) glDetachShader(program.id(), s.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("program link failed (" + key + "):\n" + programLog(program.id()));
  const GLuint id = program.id();
  programs_.emplace(key, std::move(program));
  return id;
}

std::string compileStageLog(const ShaderFiles& files, const std::string& file, GLenum stage,
                            const Defines& defines) {
  return tryCompile(files, file, stage, defines).second;
}

}  // namespace sky::gl
