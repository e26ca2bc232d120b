#include "sky/model/json_text.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sky::model {
namespace {

using Json = nlohmann::json;

// A SAX handler that builds the document like nlohmann's DOM parser and knows, at every event,
// the JSON path of the value being read (sun.zenith_deg, components[1].density).
class PathTrackingSax {
 public:
  explicit PathTrackingSax(Json& root) : root_(root) {}

  bool null() { return value(Json(nullptr)); }
  bool boolean(bool v) { return value(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return value(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(Json(v)); }
  bool number_float(Json::number_float_t v, const std::string&) { return value(Json(v)); }
  bool string(std::string& v) { return value(Json(std::move(v))); }
  bool binary(Json::binary_t&) { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) { return open(Json::object(), false); }
  bool start_array(std::size_t) { return open(Json::array(), true); }
  bool key(std::string& k) {
    Frame& f = frames_.back();
    f.key = k;
    f.has_key = true;
    if (f.node->contains(k)) return fail("the key is given twice in one object");
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string& last_token, const Json::exception& ex) {
    if (ex.id == 406) return fail("the number " + last_token + " is beyond the range of a double");
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: WHAT";
    // keep WHAT, give our own position.
    const std::string w = ex.what();
    std::string what = w;
    const size_t column = w.find("column ");
    const size_t colon = column == std::string::npos ? std::string::npos : w.find(": ", column);
    if (colon != std::string::npos) {
      what = w.substr(colon + 2);
    } else if (const size_t close = w.find("] "); w.rfind("[json.exception", 0) == 0 && close != std::string::npos) {
      what = w.substr(close + 2);
    }
    return fail(positionText(position) + ": " + what);
  }

  // Set once the parse has failed: "<path>: <what>" or "<what>".
  const std::string& error() const { return error_; }
  void setText(const std::string* text) { text_ = text; }

 private:
  struct Frame {
    Json* node;
    bool array;
    std::string key;
    bool has_key = false;
    size_t index = 0;
  };

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) {
        p += "[" + std::to_string(f.index) + "]";
      } else if (f.has_key) {
        p += (p.empty() ? "" : ".") + printableKey(f.key);
      }
    }
    return p;
  }

  std::string positionText(std::size_t position) const {
    size_t line = 1, col = 1;
    if (text_) {
      const size_t end = std::min(position > 0 ? position - 1 : 0, text_->size());
      for (size_t i = 0; i < end; ++i) {
        if ((*text_)[i] == '\n') {
          ++line;
          col = 1;
        } else {
          ++col;
        }
      }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
  }

  bool fail(const std::string& what) {
    const std::string p = path();
    error_ = p.empty() ? what : p + ": " + what;
    return false;
  }

  // Places `v` where the parser stands and returns it.
  Json* place(Json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.array) {
      f.node->push_back(std::move(v));
      return &f.node->back();
    }
    Json& slot = (*f.node)[f.key];
    slot = std::move(v);
    return &slot;
  }

  void advance() {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (f.array) {
      ++f.index;
    } else {
      f.has_key = false;
    }
  }

  bool value(Json&& v) {
    place(std::move(v));
    advance();
    return true;
  }

  bool open(Json&& container, bool array) {
    if (frames_.size() >= kMaxJsonDepth) {
      return fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    Json* node = place(std::move(container));
    frames_.push_back({node, array, "", false, 0});
    return true;
  }

  bool close() {
    frames_.pop_back();
    advance();
    return true;
  }

  Json& root_;
  std::vector<Frame> frames_;
  std::string error_;
  const std::string* text_ = nullptr;
};

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

Json parseJsonText(const std::string& text, const std::string& origin) {
  Json root;
  PathTrackingSax sax(root);
  sax.setText(&text);
  const bool ok = Json::sax_parse(text, &sax);
  if (!ok || !sax.error().empty()) {
    const std::string what = sax.error().empty() ? "not valid JSON" : sax.error();
    fail(origin.empty() ? what : origin + ": " + what);
  }
  return root;
}

std::string readInputFile(const std::string& what, const std::string& path) {
  const std::string name = what.empty() ? path : what + " " + path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(name + ": cannot read (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) fail(name + ": is a directory, not a file");
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) fail(name + ": cannot read (" + std::strerror(errno) + ")");
  std::string text;
  char buf[65536];
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, f.get());
    text.append(buf, n);
    if (text.size() > kMaxInputFileBytes) {
      fail(name + ": larger than " + std::to_string(kMaxInputFileBytes >> 20) + " MiB (not a scene or atmosphere file)");
    }
    if (n < sizeof buf) break;
  }
  if (std::ferror(f.get())) fail(name + ": cannot read (" + std::strerror(errno) + ")");
  return text;
}

std::string printableKey(const std::string& key) {
  std::string out;
  for (const char c : key) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string jsonValueText(const Json& j) {
  std::string s = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace sky::model
