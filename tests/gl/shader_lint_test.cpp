// Shader lint, part 2: every compiled-in stage file compiles with this GL driver (part 1 runs
// glslangValidator on the same files as ctest tests "glslang.*").

#include "gl/shader_cache.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

class ShaderLintTest : public GlTest {};

TEST_F(ShaderLintTest, EveryStageCompilesWithTheDriver) {
  const gl::ShaderFiles files;
  int compiled = 0;
  for (const std::string& rel : gl::ShaderFiles::compiledIn()) {
    GLenum stage = 0;
    if (rel.ends_with(".vert")) stage = GL_VERTEX_SHADER;
    else if (rel.ends_with(".frag")) stage = GL_FRAGMENT_SHADER;
    else if (rel.ends_with(".comp")) stage = GL_COMPUTE_SHADER;
    else continue;
    EXPECT_EQ(gl::compileStageLog(files, rel, stage, {}), "") << rel;
    ++compiled;
  }
  EXPECT_GE(compiled, 20);
}

}  // namespace
}  // namespace sky::test
