#include "gl/shader_source.h"

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace sky::gl {
namespace {

namespace fs = std::filesystem;

struct Assembler {
  const ShaderFiles& files;
  ShaderSource out;
  std::set<std::string> included;

  int fileId(const std::string& rel) {
    out.files.push_back(rel);
    return static_cast<int>(out.files.size()) - 1;
  }

  // Appends `rel` (relative to root) with #line markers; the top-level file's #version is
  // handled by the caller.
  void append(const std::string& rel, bool top, const Defines& defines) {
    if (!included.insert(rel).second) return;  // include-once semantics
    const int id = fileId(rel);
    const std::optional<std::string> text = files.read(rel);
    if (!text) throw std::runtime_error("cannot read shader file " + rel);
    std::istringstream in(*text);
    std::string line;
    int n = 0;
    bool version_seen = !top;
    if (!top) out.text += "#line 1 " + std::to_string(id) + "\n";  // the next line is line 1
    while (std::getline(in, line)) {
      ++n;
      const auto first = line.find_first_not_of(" \t");
      const std::string_view t = first == std::string::npos ? std::string_view{}
                                                            : std::string_view(line).substr(first);
      if (t.starts_with("#version")) {
        if (!top) throw std::runtime_error(rel + ":" + std::to_string(n) + ": #version in an included file");
        out.text += line + "\n";
        for (const auto& [k, v] : defines) out.text += "#define " + k + " " + v + "\n";
        out.text += "#line " + std::to_string(n + 1) + " " + std::to_string(id) + "\n";
        version_seen = true;
        continue;
      }
      if (t.starts_with("#extension GL_GOOGLE_include_directive")) {
        out.text += "\n";  // glslangValidator needs it; the GL driver does not know it
        continue;
      }
      if (t.starts_with("#include")) {
        const auto a = t.find('"'), b = t.rfind('"');
        if (a == std::string::npos || b <= a) {
          throw std::runtime_error(rel + ":" + std::to_string(n) + ": malformed #include");
        }
        const std::string name(t.substr(a + 1, b - a - 1));
        const fs::path beside = fs::path(rel).parent_path() / name;
        std::string target;
        const std::string beside_rel = beside.lexically_normal().generic_string();
        const std::string root_rel = fs::path(name).lexically_normal().generic_string();
        if (files.read(beside_rel)) target = beside_rel;
        else if (files.read(root_rel)) target = root_rel;
        else throw std::runtime_error(rel + ":" + std::to_string(n) + ": cannot find include \"" + name + "\"");
        append(target, false, defines);
        out.text += "#line " + std::to_string(n + 1) + " " + std::to_string(id) + "\n";
        continue;
      }
      if (!version_seen) throw std::runtime_error(rel + ":" + std::to_string(n) + ": code before #version");
      out.text += line + "\n";
    }
    if (!version_seen) throw std::runtime_error(rel + ": no #version line");
  }
};

}  // namespace

ShaderSource assembleShader(const ShaderFiles& files, const std::string& file, const Defines& defines) {
  Assembler a{files, {}, {}};
  a.append(file, true, defines);
  return a.out;
}

std::string mapDriverLog(const std::string& log, const std::vector<std::string>& files) {
  static const std::regex mesa(R"((^|\n)(\d+):(\d+)\((\d+)\):)");
  static const std::regex nvidia(R"((^|\n)(\d+)\((\d+)\) :)");
  auto name = [&](const std::string& id) {
    const size_t i = std::stoul(id);
    return i < files.size() ? files[i] : "source" + id;
  };
  std::string out;
  std::smatch m;
  std::string rest = log;
  for (const std::regex* re : {&mesa, &nvidia}) {
    out.clear();
    auto begin = rest.cbegin();
    while (std::regex_search(begin, rest.cend(), m, *re)) {
      out.append(begin, m[0].first);
      out += m[1].str() + name(m[2].str()) + ":" + m[3].str() + ":";
      begin = m[0].second;
    }
    out.append(begin, rest.cend());
    rest = out;
  }
  return rest;
}

}  // namespace sky::gl
