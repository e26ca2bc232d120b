// Shader lint, part 2: every stage file under shaders/ compiles with this GL driver (part 1 runs
// glslangValidator on the same files as ctest tests "glslang.*").
#include <filesystem>

#include "gl/shader_cache.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

class ShaderLintTest : public GlTest {};

TEST_F(ShaderLintTest, EveryStageCompilesWithTheDriver) {
  const std::string root = gl::defaultShaderRoot();
  int compiled = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    GLenum stage = 0;
    if (ext == ".vert") stage = GL_VERTEX_SHADER;
    else if (ext == ".frag") stage = GL_FRAGMENT_SHADER;
    else if (ext == ".comp") stage = GL_COMPUTE_SHADER;
    else continue;
    const std::string rel = std::filesystem::relative(entry.path(), root).generic_string();
    EXPECT_EQ(gl::compileStageLog(root, rel, stage, {}), "") << rel;
    ++compiled;
  }
  EXPECT_GE(compiled, 3);
}

}  // namespace
}  // namespace sky::test
