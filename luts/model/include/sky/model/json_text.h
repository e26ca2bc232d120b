#pragma once
// Reading JSON input files (scenes, atmospheres) so that every complaint is one line naming the
// file and the JSON path of the value, never the library's exception text:
//   scene.json: sun.zenith_deg: the number 1e999 is beyond the range of a double
//   scene.json: clouds: syntax error at line 3, column 7: unexpected '}'
// A SAX parser builds the document and tracks the path, so a number that overflows a double at
// parse time (nlohmann's error 406, which the DOM parser reports without a path), a key given
// twice in one object and nesting deeper than kMaxJsonDepth are errors at that path.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace sky::model {

// Scene and atmosphere files nest 5 levels deep; 64 leaves room and keeps the recursive
// walkers (dump, the readers) far from the stack's end.
inline constexpr std::size_t kMaxJsonDepth = 64;
// Scene and atmosphere files are kilobytes; a bound keeps /dev/zero or a wrong path from
// reading without end.
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;

// Parses `text`; throws std::invalid_argument "<origin>: <path>: <what>" on any error.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);

// The whole file at `path` (at most kMaxInputFileBytes); throws std::invalid_argument naming
// `what` ("--scene", "atmosphere.file", ...) and the path when it is a directory, missing,
// unreadable or too large. No library text: the reason is strerror's.
std::string readInputFile(const std::string& what, const std::string& path);

// A value as it appears in a message: compact JSON, cut to about 60 characters.
std::string jsonValueText(const nlohmann::json& j);

// A key of the file as it appears in a message: control characters (a decoded "\n" in a key)
// written as \n, \r, \t or \xNN, so a message stays one line.
std::string printableKey(const std::string& key);

}  // namespace sky::model
