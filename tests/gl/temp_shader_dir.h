#pragma once
// A temporary shader root for tests that need shaders of their own.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace sky::test {

class TempShaderDir {
 public:
  TempShaderDir() {
    std::random_device rd;
    root_ = std::filesystem::temp_directory_path() / ("sky-shaders-" + std::to_string(rd()));
    std::filesystem::create_directories(root_);
  }
  ~TempShaderDir() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  void write(const std::string& rel, const std::string& text) const {
    const auto p = root_ / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  std::string root() const { return root_.string(); }

 private:
  std::filesystem::path root_;
};

}  // namespace sky::test
