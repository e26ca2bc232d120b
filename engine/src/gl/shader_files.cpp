#include "gl/shader_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>

#include "sky/model/embedded_file.h"

namespace sky::model {
std::span<const EmbeddedFile> embeddedModelShaders();  // luts/CMakeLists.txt: "model/*.glsl"
}

namespace sky::gl {

std::span<const model::EmbeddedFile> embeddedShaders();  // engine/CMakeLists.txt: shaders/

std::optional<std::string> ShaderFiles::read(const std::string& rel) const {
  if (!override_dir_.empty()) {
    const std::filesystem::path p = std::filesystem::path(override_dir_) / rel;
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) {
      std::ifstream in(p, std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      if (in) return s.str();
    }
  }
  if (auto bytes = model::findEmbedded(embeddedShaders(), rel)) return std::string(*bytes);
  if (auto bytes = model::findEmbedded(model::embeddedModelShaders(), rel)) return std::string(*bytes);
  return std::nullopt;
}

std::vector<std::string> ShaderFiles::compiledIn() {
  std::vector<std::string> out;
  for (const model::EmbeddedFile& f : embeddedShaders()) out.emplace_back(f.path);
  for (const model::EmbeddedFile& f : model::embeddedModelShaders()) out.emplace_back(f.path);
  std::sort(out.begin(), out.end());
  return out;
}

ShaderFiles shaderFilesFromEnvironment() {
  const char* env = std::getenv("SKY_SHADER_DIR");
  return env && *env ? ShaderFiles(env) : ShaderFiles();
}

}  // namespace sky::gl
