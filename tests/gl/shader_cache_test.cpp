#include "gl/shader_cache.h"

#include "gl/debug_output.h"

#include <gtest/gtest.h>

#include "gl_test_env.h"
#include "temp_shader_dir.h"

namespace sky::test {
namespace {

class ShaderCacheTest : public GlTest {};

const char* kVert = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";

TEST_F(ShaderCacheTest, ResolvesIncludesAndInjectsDefines) {
  TempShaderDir dir;
  dir.write("v.vert", kVert);
  dir.write("lib/colour.glsl", "vec4 colour() { return vec4(float(SKY_VALUE)); }\n");
  dir.write("f.frag",
            "#version 450 core\n#extension GL_GOOGLE_include_directive : enable\n"
            "#include \"lib/colour.glsl\"\nlayout(location = 0) out vec4 o;\nvoid main() { o = colour(); }\n");
  gl::ShaderCache cache(dir.root());
  const GLuint a = cache.program({"v.vert", "f.frag", "", {{"SKY_VALUE", "1"}}});
  const GLuint b = cache.program({"v.vert", "f.frag", "", {{"SKY_VALUE", "2"}}});
  EXPECT_NE(a, 0u);
  EXPECT_NE(a, b);  // a permutation is its own program
  EXPECT_EQ(cache.program({"v.vert", "f.frag", "", {{"SKY_VALUE", "1"}}}), a);  // cached
  EXPECT_EQ(cache.size(), 2u);
}

TEST_F(ShaderCacheTest, ReportsCompileErrorsAsOriginalFileAndLine) {
  TempShaderDir dir;
  dir.write("v.vert", kVert);
  dir.write("lib/broken.glsl", "// line 1\n// line 2\nfloat broken() { return undefined_name; }\n");
  dir.write("f.frag",
            "#version 450 core\n#include \"lib/broken.glsl\"\nlayout(location = 0) out vec4 o;\n"
            "void main() { o = vec4(broken()); }\n");
  gl::ShaderCache cache(dir.root());
  const int errors_before = glContext().glErrorCount();
  try {
    cache.program({"v.vert", "f.frag", "", {}});
    FAIL() << "expected a compile error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lib/broken.glsl:3:"), std::string::npos) << e.what();
  }
  // The driver reports the compile error through debug output too; that one was intended.
  gl::errorCounter().fetch_sub(glContext().glErrorCount() - errors_before);
}

TEST_F(ShaderCacheTest, MissingIncludeNamesFileAndLine) {
  TempShaderDir dir;
  dir.write("f.frag", "#version 450 core\n\n#include \"nowhere.glsl\"\nvoid main() {}\n");
  try {
    gl::assembleShader(gl::ShaderFiles(dir.root()), "f.frag", {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.frag:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sky::test
