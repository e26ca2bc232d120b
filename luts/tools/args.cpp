#include "args.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace sky::ref::tools {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

double parseNumber(const std::string& flag, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v))
    throw UsageError(flag + " expects a number, got '" + text + "'");
  return v;
}

std::vector<double> parseNumberList(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parseNumber(flag, item));
  if (out.empty()) throw UsageError(flag + " expects a comma-separated list of numbers");
  return out;
}

ArgParser::ArgParser(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)), description_(std::move(description)) {
  toggle("--help", "show this help and exit");
}

void ArgParser::option(const std::string& name, const std::string& value_name,
                       const std::string& help, const std::string& default_text) {
  specs_.push_back({name, value_name, help, default_text, true});
}

void ArgParser::toggle(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, "", false});
}

const ArgParser::Spec* ArgParser::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool ArgParser::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const Spec* s = find(a);
    if (!s) throw UsageError("unknown flag '" + a + "' for sky-ref " + command_ + " (see --help)");
    if (a == "--help") {
      std::cout << help();
      return false;
    }
    if (!s->takes_value) {
      values_[a] = "1";
      continue;
    }
    if (i + 1 >= argc) throw UsageError(a + " needs a value (" + s->value_name + ")");
    values_[a] = argv[++i];
  }
  return true;
}

std::string ArgParser::help() const {
  std::ostringstream o;
  o << "usage: sky-ref " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n\nflags:\n";
  for (const auto& s : specs_) {
    std::string left = "  " + s.name + (s.takes_value ? " " + s.value_name : "");
    if (left.size() < 30) left.resize(30, ' ');
    else left += "\n" + std::string(30, ' ');
    o << left << s.help;
    if (!s.default_text.empty()) o << " (default " << s.default_text << ")";
    o << "\n";
  }
  return o.str();
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgParser::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double ArgParser::number(const std::string& name, double lo, double hi, double fallback) const {
  if (!has(name)) return fallback;
  const double v = parseNumber(name, text(name));
  if (!(v >= lo && v <= hi))
    throw UsageError(name + " must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + text(name));
  return v;
}

long ArgParser::integer(const std::string& name, long lo, long hi, long fallback) const {
  if (!has(name)) return fallback;
  const double v = parseNumber(name, text(name));
  if (!(v == std::floor(v) && v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
    throw UsageError(name + " must be a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + text(name));
  return static_cast<long>(v);
}

std::vector<double> ArgParser::numbers(const std::string& name, double lo, double hi,
                                       const std::vector<double>& fallback) const {
  if (!has(name)) return fallback;
  auto v = parseNumberList(name, text(name));
  for (double x : v)
    if (!(x >= lo && x <= hi))
      throw UsageError(name + " values must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(x));
  return v;
}

std::string ArgParser::choice(const std::string& name, const std::vector<std::string>& allowed,
                              const std::string& fallback) const {
  if (!has(name)) return fallback;
  const std::string v = text(name);
  std::string list;
  for (const auto& a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : "|") + a;
  }
  throw UsageError(name + " must be one of " + list + ", got '" + v + "'");
}

void writeOutput(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    std::cout << content << std::flush;
    return;
  }
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw UsageError("--out: cannot write '" + path + "'");
    out << content;
    out.flush();
    if (!out) throw UsageError("--out: write to '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw UsageError("--out: cannot rename into '" + path + "'");
  }
}

}  // namespace sky::ref::tools
