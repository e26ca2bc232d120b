#pragma once
// A file compiled into a library at build time (luts/model/cmake/embed_files.cmake).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sky::model {

struct EmbeddedFile {
  std::string_view path;  // relative to the folder it was embedded from, '/'-separated
  std::string_view bytes;
};

// The entry named `path` in `files`, if any.
inline std::optional<std::string_view> findEmbedded(std::span<const EmbeddedFile> files, std::string_view path) {
  for (const EmbeddedFile& f : files) {
    if (f.path == path) return f.bytes;
  }
  return std::nullopt;
}

}  // namespace sky::model
