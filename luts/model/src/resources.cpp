#include "sky/model/resources.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>

#include "sky/model/embedded_file.h"

namespace sky::model {

// Generated from luts/data and luts/atmospheres (luts/CMakeLists.txt).
std::span<const EmbeddedFile> embeddedModelFiles();

namespace {

const char* overrideDir(const char* variable) {
  const char* v = std::getenv(variable);
  return v && *v ? v : nullptr;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string readDataTable(const std::string& file) {
  if (const char* dir = overrideDir("SKY_DATA_DIR")) return readFile(std::filesystem::path(dir) / file);
  if (auto bytes = findEmbedded(embeddedModelFiles(), "data/" + file)) return std::string(*bytes);
  throw std::runtime_error("no data table " + file + " in sky::model");
}

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  if (const char* dir = overrideDir("SKY_ATMOSPHERE_DIR")) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
  } else {
    for (const EmbeddedFile& f : embeddedModelFiles()) {
      const std::filesystem::path p(f.path);
      if (p.parent_path() == "atmospheres" && p.extension() == ".json") names.push_back(p.stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string readPresetText(const std::string& name) {
  const std::vector<std::string> names = presetNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string allowed;
    for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown preset '" + name + "' (allowed: " + allowed + ")");
  }
  if (const char* dir = overrideDir("SKY_ATMOSPHERE_DIR")) {
    return readFile(std::filesystem::path(dir) / (name + ".json"));
  }
  return std::string(*findEmbedded(embeddedModelFiles(), "atmospheres/" + name + ".json"));
}

}  // namespace sky::model
