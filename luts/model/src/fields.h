#pragma once
// Field tables: each field of a description written once, with its JSON key, type, allowed range
// and meaning; the one table drives the validation, its messages, the JSON reader (unknown keys,
// wrong types, integers that are not integers) and the JSON writer. Defaults are the structs'
// member initialisers, which the writer reports. Messages name the field's whole path:
//   clouds.quality.steps must be in [1, 1024] (got 2000)
//   width must be an integer in [1, 8192] (got 64.7)
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sky/model/json_text.h"

namespace sky::model::fields {

using Json = nlohmann::json;

// Allowed values of a numeric field: lo..hi, each end closed unless marked open.
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    std::ostringstream s;
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};

inline std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

inline std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] inline void fail(const std::string& message) { throw std::invalid_argument(message); }

template <class T>
struct Field {
  std::string key;
  std::string doc;
  std::function<void(const T&, const std::string& path)> check;
  std::function<void(T&, const Json&, const std::string& path)> read;  // reads one value, then checks it
  std::function<Json(const T&)> write;                                 // null for keys that are only read
};

template <class T>
using Table = std::vector<Field<T>>;

inline void checkNumber(const std::string& path, double v, const Range& r) {
  if (!r.contains(v)) fail(path + " must be in " + r.text() + " (got " + numberText(v) + ")");
}

inline void checkInteger(const std::string& path, long long v, long long lo, long long hi) {
  if (v < lo || v > hi) {
    fail(path + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(v) +
         ")");
  }
}

// A JSON number as a double; anything else is an error naming the type.
inline double readNumber(const Json& j, const std::string& path, const Range& r) {
  if (!j.is_number()) fail(path + " must be a number in " + r.text() + " (got " + jsonValueText(j) + ")");
  return j.get<double>();
}

// A JSON integer (no fraction, no exponent) within [lo, hi]; 64.7, 1e3, true and "8" are errors.
inline long long readInteger(const Json& j, const std::string& path, long long lo, long long hi) {
  const std::string want = path + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (j.is_number_unsigned()) {
    const auto u = j.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(hi)) fail(want + " (got " + jsonValueText(j) + ")");
    return static_cast<long long>(u);
  }
  if (!j.is_number_integer()) fail(want + " (got " + jsonValueText(j) + ")");
  const long long v = j.get<long long>();
  checkInteger(path, v, lo, hi);
  return v;
}

template <class T>
Field<T> number(std::string key, double T::*m, Range r, std::string doc) {
  return {key, std::move(doc), [m, r](const T& o, const std::string& p) { checkNumber(p, o.*m, r); },
          [m, r](T& o, const Json& j, const std::string& p) {
            o.*m = readNumber(j, p, r);
            checkNumber(p, o.*m, r);
          },
          [m](const T& o) { return Json(o.*m); }};
}

template <class T, size_t N>
Field<T> numbers(std::string key, double (T::*m)[N], Range r, std::string doc) {
  auto check = [m, r](const T& o, const std::string& p) {
    for (size_t i = 0; i < N; ++i) checkNumber(p + "[" + std::to_string(i) + "]", (o.*m)[i], r);
  };
  return {key, std::move(doc), check,
          [m, r, check](T& o, const Json& j, const std::string& p) {
            if (!j.is_array() || j.size() != N) {
              fail(p + " must be an array of " + std::to_string(N) + " numbers in " + r.text() + " (got " + jsonValueText(j) +
                   ")");
            }
            for (size_t i = 0; i < N; ++i) (o.*m)[i] = readNumber(j[i], p + "[" + std::to_string(i) + "]", r);
            check(o, p);
          },
          [m](const T& o) {
            Json a = Json::array();
            for (size_t i = 0; i < N; ++i) a.push_back((o.*m)[i]);
            return a;
          }};
}

template <class T, class I>
Field<T> integer(std::string key, I T::*m, long long lo, long long hi, std::string doc) {
  return {key, std::move(doc),
          [m, lo, hi](const T& o, const std::string& p) { checkInteger(p, static_cast<long long>(o.*m), lo, hi); },
          [m, lo, hi](T& o, const Json& j, const std::string& p) { o.*m = static_cast<I>(readInteger(j, p, lo, hi)); },
          [m](const T& o) { return Json(o.*m); }};
}

template <class T>
Field<T> boolean(std::string key, bool T::*m, std::string doc) {
  return {key, std::move(doc), [](const T&, const std::string&) {},
          [m](T& o, const Json& j, const std::string& p) {
            if (!j.is_boolean()) fail(p + " must be true or false (got " + jsonValueText(j) + ")");
            o.*m = j.get<bool>();
          },
          [m](const T& o) { return Json(o.*m); }};
}

template <class T>
Field<T> text(std::string key, std::string T::*m, std::string doc) {
  return {key, std::move(doc), [](const T&, const std::string&) {},
          [m](T& o, const Json& j, const std::string& p) {
            if (!j.is_string()) fail(p + " must be a string (got " + jsonValueText(j) + ")");
            o.*m = j.get<std::string>();
          },
          [m](const T& o) { return Json(o.*m); }};
}

// The names of an enumeration's values, in the order they are listed in messages.
template <class E>
using Names = std::vector<std::pair<std::string, E>>;

template <class E>
std::string namesText(const Names<E>& names) {
  std::string s;
  for (const auto& [n, e] : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

template <class E>
E parseName(const Names<E>& names, const std::string& value, const std::string& path) {
  for (const auto& [n, e] : names) {
    if (n == value) return e;
  }
  fail(path + " must be " + namesText(names) + " (got '" + printableKey(value) + "')");
}

template <class E>
std::string nameOf(const Names<E>& names, E value) {
  for (const auto& [n, e] : names) {
    if (e == value) return n;
  }
  return "?";
}

// An enumeration written as one of its names (`names` must outlive the table: a static).
template <class T, class E>
Field<T> choice(std::string key, E T::*m, const Names<E>& names, std::string doc) {
  return {key, std::move(doc), [](const T&, const std::string&) {},
          [m, &names](T& o, const Json& j, const std::string& p) {
            if (!j.is_string()) fail(p + " must be " + namesText(names) + " (got " + jsonValueText(j) + ")");
            o.*m = parseName(names, j.get<std::string>(), p);
          },
          [m, &names](const T& o) { return Json(nameOf(names, o.*m)); }};
}

template <class T>
void checkAll(const Table<T>& table, const T& o, const std::string& path);
template <class T>
void readAll(const Table<T>& table, T& o, const Json& j, const std::string& path);
template <class T>
Json writeAll(const Table<T>& table, const T& o);

// A nested object with its own table (clouds.quality, sky.quality).
template <class T, class S>
Field<T> section(std::string key, S T::*m, const Table<S>& table, std::string doc) {
  return {key, std::move(doc), [m, &table](const T& o, const std::string& p) { checkAll(table, o.*m, p); },
          [m, &table](T& o, const Json& j, const std::string& p) { readAll(table, o.*m, j, p); },
          [m, &table](const T& o) { return writeAll(table, o.*m); }};
}

template <class T>
void checkAll(const Table<T>& table, const T& o, const std::string& path) {
  for (const Field<T>& f : table) f.check(o, join(path, f.key));
}

// Reads the keys present in `j`, in table order (so a key may set others that later keys refine:
// sky.quality_level before sky.quality); a key the table does not have is an error.
template <class T>
void readAll(const Table<T>& table, T& o, const Json& j, const std::string& path) {
  if (!j.is_object()) fail((path.empty() ? std::string("the scene") : path) + " must be an object (got " + jsonValueText(j) + ")");
  for (const auto& [k, v] : j.items()) {
    (void)v;
    bool known = false;
    for (const Field<T>& f : table) known = known || f.key == k;
    if (!known) fail("unknown field " + join(path.empty() ? "scene" : path, printableKey(k)));
  }
  for (const Field<T>& f : table) {
    const auto it = j.find(f.key);
    if (it != j.end()) f.read(o, *it, join(path, f.key));
  }
}

template <class T>
Json writeAll(const Table<T>& table, const T& o) {
  Json j = Json::object();
  for (const Field<T>& f : table) {
    if (f.write) j[f.key] = f.write(o);
  }
  return j;
}

}  // namespace sky::model::fields
