#include "cli_flags.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <system_error>

#include "sky/model/output_file.h"

namespace sky::cli {
namespace {

enum class Kind { Number, Integer, Numbers, Choice, Text, Output, Toggle };

struct Spec {
  std::string name, value_name, help, default_text;
  Kind kind = Kind::Text;
  Bounds bounds{0, 0};
  long long lo = 0, hi = 0;
  std::vector<std::string> words;  // choices, or an output's extensions
  bool stdout_allowed = false, repeatable = false;
  CLI::Option* option = nullptr;
  std::vector<std::string> raw;  // the values as given (CLI11 fills them)
};

Spec makeSpec(const std::string& name, const std::string& value_name, const std::string& help,
              const std::string& default_text) {
  Spec s;
  s.name = name;
  s.value_name = value_name;
  s.help = help;
  s.default_text = default_text;
  return s;
}

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string boundsText(Bounds b) { return "[" + numberText(b.lo) + ", " + numberText(b.hi) + "]"; }

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Quoted for a message, with control characters shown as \xNN so the message stays one line.
std::string quoted(const std::string& v) {
  std::string q = "'";
  for (unsigned char c : v.substr(0, 200)) {
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      q += buf;
    } else {
      q += static_cast<char>(c);
    }
  }
  return q + (v.size() > 200 ? "...'" : "'");
}

}  // namespace

double parseNumberText(const std::string& what, const std::string& text, Bounds allowed) {
  const std::string want = what + " must be a number in " + boundsText(allowed);
  double v = 0;
  if (allowed.hi == INFINITY && (text == "inf" || text == "infinity")) {
    v = INFINITY;
  } else {
    // from_chars: the whole text, decimal or scientific, no leading '+', no spaces; "nan" and
    // "inf" parse but are not finite and fail below.
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
      throw UsageError(want + " (got " + quoted(text) + ")");
    }
  }
  if (!(v >= allowed.lo && v <= allowed.hi)) throw UsageError(want + " (got " + text + ")");
  return v;
}

long long parseIntegerText(const std::string& what, const std::string& text, long long lo, long long hi,
                           const std::string& alternative) {
  const std::string want = what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
                           (alternative.empty() ? "" : " or " + alternative);
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
  if (text.empty() || ptr != end || ec == std::errc::invalid_argument) throw UsageError(want + " (got " + quoted(text) + ")");
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) throw UsageError(want + " (got " + text + ")");
  return v;
}

struct Flags::Impl {
  std::string tool, synopsis, description;
  std::vector<Spec> specs;
  CLI::App app;
  bool registered = false, parsed = false;

  Impl(std::string t, std::string s, std::string d)
      : tool(std::move(t)), synopsis(std::move(s)), description(std::move(d)),
        app("usage: " + tool + " " + synopsis + "\n\n" + description, tool) {
    app.allow_extras(true);
    app.set_help_flag("-h,--help", "show this help and exit");
  }

  Spec& add(Spec s) {
    if (registered) throw std::logic_error(tool + ": flag " + s.name + " declared after parse()");
    for (const Spec& o : specs) {
      if (o.name == s.name) throw std::logic_error(tool + ": flag " + s.name + " declared twice");
    }
    specs.push_back(std::move(s));
    return specs.back();
  }

  const Spec& find(const std::string& name) const {
    for (const Spec& s : specs) {
      if (s.name == name) return s;
    }
    throw std::logic_error(tool + ": flag " + name + " was not declared");
  }

  // Registers every spec with CLI11 (after all declarations: CLI11 keeps pointers to `raw`).
  void registerAll() {
    if (registered) return;
    registered = true;
    for (Spec& s : specs) {
      const std::string help = s.help + (s.default_text.empty() ? "" : " (default " + s.default_text + ")");
      if (s.kind == Kind::Toggle) {
        s.option = app.add_flag(s.name)->description(help)->disable_flag_override();
        continue;
      }
      s.option = app.add_option(s.name, s.raw, help)
                     ->expected(1)
                     ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                     ->allow_extra_args(false)
                     ->type_name(s.value_name);
    }
  }

  void check(const Spec& s) const {
    const size_t given = s.kind == Kind::Toggle ? s.option->count() : s.raw.size();
    if (given > 1 && !s.repeatable) throw UsageError(s.name + " given " + std::to_string(given) + " times (once at most)");
    for (const std::string& v : s.raw) {
      if (v.empty() || v.rfind("--", 0) == 0) {
        throw UsageError(s.name + " needs a value (" + s.value_name + ")" + (v.empty() ? "" : ", got the flag " + quoted(v)));
      }
      switch (s.kind) {
        case Kind::Number:
          parseNumberText(s.name, v, s.bounds);
          break;
        case Kind::Integer:
          if (!s.words.empty() && v == s.words.front()) break;
          parseIntegerText(s.name, v, s.lo, s.hi, s.words.empty() ? "" : s.words.front());
          break;
        case Kind::Numbers: {
          // Items between commas; an empty one (a trailing comma, ",,") is an error.
          size_t start = 0;
          for (;;) {
            const size_t comma = v.find(',', start);
            const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (item.empty()) {
              throw UsageError(s.name + " must be a comma-separated list of numbers in " + boundsText(s.bounds) +
                               " without empty items (got " + quoted(v) + ")");
            }
            parseNumberText(s.name + " items", item, s.bounds);
            if (comma == std::string::npos) break;
            start = comma + 1;
          }
          break;
        }
        case Kind::Choice: {
          bool ok = false;
          for (const std::string& w : s.words) ok = ok || w == v;
          if (!ok) throw UsageError(s.name + " must be one of " + join(s.words, "|") + " (got " + quoted(v) + ")");
          break;
        }
        case Kind::Output: {
          if (s.stdout_allowed && v == "-") break;
          if (s.words.empty()) break;
          bool ok = false;
          for (const std::string& e : s.words) ok = ok || Flags::extensionIs(v, e);
          if (!ok) throw UsageError(s.name + " " + v + ": must end in " + join(s.words, " or "));
          break;
        }
        case Kind::Text:
        case Kind::Toggle:
          break;
      }
    }
  }
};

Flags::Flags(std::string tool, std::string synopsis, std::string description)
    : impl_(std::make_unique<Impl>(std::move(tool), std::move(synopsis), std::move(description))) {}

Flags::~Flags() = default;

void Flags::addNumber(const std::string& name, const std::string& value_name, Bounds allowed, const std::string& help,
                      const std::string& default_text) {
  Spec s = makeSpec(name, value_name, help, default_text);
  s.kind = Kind::Number;
  s.bounds = allowed;
  impl_->add(std::move(s));
}

void Flags::addInteger(const std::string& name, const std::string& value_name, long long lo, long long hi,
                       const std::string& help, const std::string& default_text, const std::string& word) {
  Spec s = makeSpec(name, value_name, help, default_text);
  s.kind = Kind::Integer;
  if (!word.empty()) s.words = {word};
  s.lo = lo;
  s.hi = hi;
  impl_->add(std::move(s));
}

void Flags::addNumbers(const std::string& name, const std::string& value_name, Bounds allowed, const std::string& help,
                       const std::string& default_text) {
  Spec s = makeSpec(name, value_name, help, default_text);
  s.kind = Kind::Numbers;
  s.bounds = allowed;
  impl_->add(std::move(s));
}

void Flags::addChoice(const std::string& name, const std::vector<std::string>& allowed, const std::string& help,
                      const std::string& default_text) {
  Spec s = makeSpec(name, join(allowed, "|"), help, default_text);
  s.kind = Kind::Choice;
  s.words = allowed;
  impl_->add(std::move(s));
}

void Flags::addText(const std::string& name, const std::string& value_name, const std::string& help,
                    const std::string& default_text) {
  Spec s = makeSpec(name, value_name, help, default_text);
  s.kind = Kind::Text;
  impl_->add(std::move(s));
}

void Flags::addOutput(const std::string& name, const std::string& value_name, const std::vector<std::string>& extensions,
                      const std::string& help, bool stdout_allowed, bool repeatable) {
  Spec s = makeSpec(name, value_name, help, "");
  s.kind = Kind::Output;
  s.words = extensions;
  s.stdout_allowed = stdout_allowed;
  s.repeatable = repeatable;
  impl_->add(std::move(s));
}

void Flags::addToggle(const std::string& name, const std::string& help) {
  Spec s = makeSpec(name, "", help, "");
  s.kind = Kind::Toggle;
  impl_->add(std::move(s));
}

bool Flags::parse(int argc, char** argv) {
  Impl& m = *impl_;
  if (m.parsed) throw std::logic_error(m.tool + ": parse() called twice");
  m.parsed = true;
  m.registerAll();
  try {
    m.app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << help();
    return false;
  } catch (const CLI::ArgumentMismatch& e) {
    // The only mismatch left with expected(1): a flag at the end without its value.
    // And a toggle given a value (--plan=0): CLI11 names it without its dashes.
    const std::string what = e.what();
    for (const Spec& s : m.specs) {
      if (s.kind != Kind::Toggle && what.rfind(s.name + ":", 0) == 0) {
        throw UsageError(s.name + " needs a value (" + s.value_name + ")");
      }
      if (s.kind == Kind::Toggle && what.rfind(s.name.substr(2) + " ", 0) == 0) {
        throw UsageError(s.name + " takes no value");
      }
    }
    throw UsageError("bad arguments (see --help)");
  } catch (const CLI::ParseError&) {
    throw UsageError("bad arguments (see --help)");
  }
  // Values first: "--out --stats s.json" is a missing --out value, not a stray "s.json".
  for (const Spec& s : m.specs) m.check(s);
  const std::vector<std::string> rest = m.app.remaining();
  if (!rest.empty()) {
    const std::string& a = rest.front();
    if (a.size() > 1 && a[0] == '-') throw UsageError("unknown flag " + quoted(a) + " for " + m.tool + " (see --help)");
    throw UsageError("unexpected argument " + quoted(a) + " for " + m.tool + " (see --help)");
  }
  return true;
}

std::string Flags::help() const {
  impl_->registerAll();
  return impl_->app.help();
}

void Flags::checkOutputs(const std::vector<std::pair<std::string, std::string>>& extra) const {
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const Spec& s : impl_->specs) {
    if (s.kind != Kind::Output) continue;
    for (const std::string& v : s.raw) {
      if (!(s.stdout_allowed && v == "-")) outputs.emplace_back(s.name, v);
    }
  }
  outputs.insert(outputs.end(), extra.begin(), extra.end());
  for (const auto& [label, path] : outputs) model::checkOutputPath(label, path);
  model::checkDistinctOutputs(outputs);
}

bool Flags::has(const std::string& name) const {
  const Spec& s = impl_->find(name);
  return s.kind == Kind::Toggle ? s.option && s.option->count() > 0 : !s.raw.empty();
}

double Flags::number(const std::string& name, double fallback) const {
  const Spec& s = impl_->find(name);
  if (s.kind != Kind::Number) throw std::logic_error(name + " is not a number flag");
  return s.raw.empty() ? fallback : parseNumberText(name, s.raw.back(), s.bounds);
}

long long Flags::integer(const std::string& name, long long fallback) const {
  const Spec& s = impl_->find(name);
  if (s.kind != Kind::Integer) throw std::logic_error(name + " is not an integer flag");
  if (s.raw.empty() || (!s.words.empty() && s.raw.back() == s.words.front())) return fallback;
  return parseIntegerText(name, s.raw.back(), s.lo, s.hi);
}

std::vector<double> Flags::numbers(const std::string& name, const std::vector<double>& fallback) const {
  const Spec& s = impl_->find(name);
  if (s.kind != Kind::Numbers) throw std::logic_error(name + " is not a list flag");
  if (s.raw.empty()) return fallback;
  std::vector<double> out;
  std::stringstream ss(s.raw.back());
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parseNumberText(name, item, s.bounds));
  return out;
}

std::string Flags::text(const std::string& name, const std::string& fallback) const {
  const Spec& s = impl_->find(name);
  if (s.kind == Kind::Toggle) throw std::logic_error(name + " is a toggle");
  return s.raw.empty() ? fallback : s.raw.back();
}

std::vector<std::string> Flags::all(const std::string& name) const { return impl_->find(name).raw; }

bool Flags::extensionIs(const std::string& path, const std::string& extension) {
  // A name before the extension: "x.exr", not ".exr" or "dir/.exr".
  const std::string name = lower(path), e = lower(extension);
  return name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0 &&
         name[name.size() - e.size() - 1] != '/';
}

int runTool(const std::string& tool, int (*body)(int, char**), int argc, char** argv) {
  // One line: a message never spans lines, whatever it quotes.
  auto print = [&](const char* kind, const char* what) {
    std::string m = what;
    for (char& c : m) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    std::fprintf(stderr, "%s: %s%s\n", tool.c_str(), kind, m.c_str());
  };
  try {
    return body(argc, argv);
  } catch (const std::invalid_argument& e) {
    print("", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    print("internal error: ", "out of memory");
    return 1;
  } catch (const std::exception& e) {
    print("internal error: ", e.what());
    return 1;
  } catch (...) {
    print("internal error: ", "unknown exception");
    return 1;
  }
}

}  // namespace sky::cli
