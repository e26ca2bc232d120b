#pragma once
// Mutants of a scene file, as a hostile but fair user would write them: every value replaced by
// huge and tiny numbers, numbers beyond a double, non-integers, wrong types; every key removed;
// an unknown key added to every object; the file truncated. Deterministic: the same scene gives
// the same mutants in the same order.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace sky::test {

struct SceneMutant {
  std::string what;  // "clouds.coverage = 1e999"
  std::string text;  // the mutated file
};

namespace detail {

// Raw JSON values: "1e999" cannot be held by nlohmann::json, so values are spliced in as text.
inline const std::vector<std::string>& mutationValues() {
  static const std::vector<std::string> v = {
      "1e999", "-1e999", "1e308", "-1e308", "1e300", "1e-300", "5e-324", "-0.0", "0", "-1", "1",
      "0.5", "64.7", "4294967312", "18446744073709551616", "true", "\"8\"", "null", "[]", "{}", "[1, 2, 3]"};
  return v;
}

inline void collect(const nlohmann::json& j, const nlohmann::json::json_pointer& at, const std::string& path,
                    std::vector<std::pair<nlohmann::json::json_pointer, std::string>>& leaves,
                    std::vector<std::pair<nlohmann::json::json_pointer, std::string>>& objects) {
  if (j.is_object()) {
    objects.emplace_back(at, path);
    for (const auto& [k, v] : j.items()) collect(v, at / k, path.empty() ? k : path + "." + k, leaves, objects);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) collect(j[i], at / i, path + "[" + std::to_string(i) + "]", leaves, objects);
    leaves.emplace_back(at, path);  // the whole array replaced too
  } else {
    leaves.emplace_back(at, path);
  }
}

}  // namespace detail

inline std::vector<SceneMutant> sceneMutants(const std::string& scene_text) {
  const nlohmann::json scene = nlohmann::json::parse(scene_text);
  std::vector<std::pair<nlohmann::json::json_pointer, std::string>> leaves, objects;
  detail::collect(scene, nlohmann::json::json_pointer(), "", leaves, objects);
  std::vector<SceneMutant> out;
  const std::string marker = "\"@@MUTATION@@\"";
  for (const auto& [at, path] : leaves) {
    for (const std::string& v : detail::mutationValues()) {
      nlohmann::json m = scene;
      m[at] = "@@MUTATION@@";
      std::string text = m.dump(1);
      text.replace(text.find(marker), marker.size(), v);
      out.push_back({path + " = " + v, text});
    }
    if (!at.empty()) {
      nlohmann::json m = scene;
      nlohmann::json& parent = m[at.parent_pointer()];
      if (parent.is_object()) {
        parent.erase(at.back());
        out.push_back({"without " + path, m.dump(1)});
      }
    }
  }
  for (const auto& [at, path] : objects) {
    nlohmann::json m = scene;
    m[at]["zz_unknown"] = 1;
    out.push_back({"unknown key in " + (path.empty() ? std::string("the scene") : path), m.dump(1)});
  }
  out.push_back({"empty file", ""});
  out.push_back({"truncated in half", scene_text.substr(0, scene_text.size() / 2)});
  out.push_back({"an array, not an object", "[" + scene_text + "]"});
  return out;
}

}  // namespace sky::test
