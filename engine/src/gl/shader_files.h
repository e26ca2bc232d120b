#pragma once
// Where shader sources come from: the files compiled into the engine at build time (shaders/,
// and the model's shared GLSL under model/), so an installed engine reads no source tree; and,
// first, an optional folder on disk that overrides any of them by relative path (hot reload:
// point it at a checkout's shaders/ and edit).
#include <optional>
#include <string>
#include <vector>

namespace sky::gl {

class ShaderFiles {
 public:
  ShaderFiles() = default;  // compiled-in files only
  explicit ShaderFiles(std::string override_dir) : override_dir_(std::move(override_dir)) {}

  // The text of `rel` ("atmosphere/sky.frag", "model/lut_mapping.glsl"), if any source has it.
  std::optional<std::string> read(const std::string& rel) const;
  // Every compiled-in file, sorted.
  static std::vector<std::string> compiledIn();
  const std::string& overrideDir() const { return override_dir_; }

 private:
  std::string override_dir_;
};

// The override folder of $SKY_SHADER_DIR, or none.
ShaderFiles shaderFilesFromEnvironment();

}  // namespace sky::gl
