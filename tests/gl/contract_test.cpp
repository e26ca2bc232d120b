// The C++/GLSL contract (shaders/contract/, engine/src/contract/): every uniform block of every
// program the engine can build (each pass of the pass table in each variant, with its defines at
// their defaults and each one flipped alone, and the lighting queries) is read back from the
// driver by program introspection, and its binding and every member's std140 offset compared with
// the C++ struct the engine fills; samplers and images must use the contract's units.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "contract/reflection.h"
#include "frame/pass_table.h"
#include "gl/shader_cache.h"
#include "gl_test_env.h"
#include "lighting/lighting_query.h"

namespace sky::test {
namespace {

class ContractTest : public GlTest {};

struct Program {
  std::string label;
  gl::ProgramDesc desc;
};

// Every program of every pass and variant: the defines at their defaults, then each define at
// each other value with the rest at their defaults.
std::vector<Program> allPrograms() {
  std::vector<Program> out;
  for (const PassDesc& pass : passTable()) {
    std::vector<gl::Defines> permutations;
    gl::Defines defaults;
    for (const PassDefine& d : pass.defines) defaults.push_back({d.name, d.values.front()});
    permutations.push_back(defaults);
    for (size_t i = 0; i < pass.defines.size(); ++i) {
      for (size_t v = 1; v < pass.defines[i].values.size(); ++v) {
        gl::Defines p = defaults;
        p[i].second = pass.defines[i].values[v];
        permutations.push_back(p);
      }
    }
    for (const PassVariant& variant : pass.variants) {
      for (const ShaderProgram& s : variant.programs) {
        for (const gl::Defines& defines : permutations) {
          gl::Defines all = defines;
          all.insert(all.end(), s.defines.begin(), s.defines.end());
          std::string label = std::string(pass.name) + "/" + variant.name + " " + s.vertex + s.fragment + s.compute;
          for (const auto& [k, v] : all) label += " " + k + "=" + v;
          out.push_back({label, {s.vertex, s.fragment, s.compute, all}});
        }
      }
    }
  }
  for (const char* shader : {kLightingSunShader, kLightingAmbientShader}) {
    out.push_back({shader, {"", "", shader, {}}});
  }
  return out;
}

GLint resourceInt(GLuint program, GLenum interface, GLuint index, GLenum prop) {
  GLint v = 0;
  glGetProgramResourceiv(program, interface, index, 1, &prop, 1, nullptr, &v);
  return v;
}

std::string resourceName(GLuint program, GLenum interface, GLuint index) {
  char name[256] = {};
  glGetProgramResourceName(program, interface, index, sizeof name, nullptr, name);
  return name;
}

// The C++ offset of a member named as the driver names it inside its block:
// "kink_altitude[0]", "components[2].sigma_s", "solar_irradiance". False if C++ has no such member.
bool cppOffset(const std::vector<contract::Member>& members, const std::string& path, size_t& offset) {
  const size_t dot = path.find('.');
  std::string head = dot == std::string::npos ? path : path.substr(0, dot);
  size_t index = 0;
  if (const size_t bracket = head.find('['); bracket != std::string::npos) {
    index = std::stoul(head.substr(bracket + 1));
    head = head.substr(0, bracket);
  }
  for (const contract::Member& m : members) {
    if (m.name != head) continue;
    if (index >= m.count) return false;
    const size_t base = m.offset + index * m.element_size;
    if (dot == std::string::npos) {
      offset = base;
      return m.fields == nullptr;
    }
    if (!m.fields) return false;
    size_t inner = 0;
    if (!cppOffset(*m.fields, path.substr(dot + 1), inner)) return false;
    offset = base + inner;
    return true;
  }
  return false;
}

TEST_F(ContractTest, EveryBlockMemberHasTheCppOffsetAndEveryBindingIsTheContracts) {
  std::map<std::string, const contract::BlockInfo*> cpp;
  for (const contract::BlockInfo& b : contract::blocks()) cpp[b.name] = &b;
  ASSERT_GE(cpp.size(), 10u);
  gl::ShaderCache shaders{gl::ShaderFiles()};
  std::set<std::string> seen_blocks;
  int programs = 0, members = 0;
  for (const Program& p : allPrograms()) {
    SCOPED_TRACE(p.label);
    const GLuint program = shaders.program(p.desc);
    ++programs;
    GLint blocks = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM_BLOCK, GL_ACTIVE_RESOURCES, &blocks);
    std::map<GLint, const contract::BlockInfo*> by_index;
    for (GLint b = 0; b < blocks; ++b) {
      const std::string name = resourceName(program, GL_UNIFORM_BLOCK, static_cast<GLuint>(b));
      const auto it = cpp.find(name);
      ASSERT_NE(it, cpp.end()) << "block " << name << " is not declared in shaders/contract";
      EXPECT_EQ(resourceInt(program, GL_UNIFORM_BLOCK, static_cast<GLuint>(b), GL_BUFFER_BINDING), it->second->binding)
          << name;
      EXPECT_LE(resourceInt(program, GL_UNIFORM_BLOCK, static_cast<GLuint>(b), GL_BUFFER_DATA_SIZE),
                static_cast<GLint>(it->second->size))
          << name << ": the driver's block is larger than the C++ struct";
      by_index[b] = it->second;
      seen_blocks.insert(name);
    }
    GLint uniforms = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &uniforms);
    for (GLint u = 0; u < uniforms; ++u) {
      const GLuint ui = static_cast<GLuint>(u);
      const std::string name = resourceName(program, GL_UNIFORM, ui);
      const GLint block = resourceInt(program, GL_UNIFORM, ui, GL_BLOCK_INDEX);
      if (block < 0) {
        // Outside blocks only samplers and images, at the contract's units.
        const GLint type = resourceInt(program, GL_UNIFORM, ui, GL_TYPE);
        GLint unit = -1;
        glGetUniformiv(program, resourceInt(program, GL_UNIFORM, ui, GL_LOCATION), &unit);
        const bool image = type == GL_IMAGE_2D || type == GL_IMAGE_3D || type == GL_IMAGE_2D_ARRAY;
        const bool sampler = type == GL_SAMPLER_2D || type == GL_SAMPLER_3D || type == GL_SAMPLER_2D_ARRAY;
        EXPECT_TRUE(image || sampler) << name << ": a uniform outside the contract's blocks";
        EXPECT_LT(unit, image ? contract::IMAGE_COUNT : contract::UNIT_COUNT) << name;
        EXPECT_GE(unit, 0) << name;
        continue;
      }
      const contract::BlockInfo* info = by_index.at(block);
      const std::string prefix = info->name + ".";
      ASSERT_EQ(name.rfind(prefix, 0), 0u) << name;
      size_t want = 0;
      ASSERT_TRUE(cppOffset(info->members, name.substr(prefix.size()), want)) << name << ": no such C++ member";
      EXPECT_EQ(resourceInt(program, GL_UNIFORM, ui, GL_OFFSET), static_cast<GLint>(want)) << name;
      const GLint stride = resourceInt(program, GL_UNIFORM, ui, GL_ARRAY_STRIDE);
      if (stride > 0) {
        EXPECT_EQ(stride % 16, 0) << name << ": an array whose std140 stride C++ does not have";
      }
      ++members;
    }
  }
  for (const auto& [name, info] : cpp) EXPECT_TRUE(seen_blocks.count(name)) << name << " is used by no program";
  std::printf("%d programs, %d block members checked, %zu blocks\n", programs, members, seen_blocks.size());
  EXPECT_GT(members, 150);
}

}  // namespace
}  // namespace sky::test
