#include "golden_set.h"

#include <fstream>
#include <stdexcept>

namespace sky::golden {
namespace {

Tolerance readTolerance(const nlohmann::json& j, Tolerance t) {
  if (j.contains("threshold")) t.threshold = j["threshold"].get<double>();
  if (j.contains("fraction")) t.fraction = j["fraction"].get<double>();
  if (j.contains("hard_max")) t.hard_max = j["hard_max"].get<double>();
  if (j.contains("floor")) t.floor = j["floor"].get<double>();
  if (j.contains("reason")) t.reason = j["reason"].get<std::string>();
  return t;
}

}  // namespace

const GoldenCase& GoldenSet::find(const std::string& name) const {
  std::string names;
  for (const GoldenCase& c : cases) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw std::invalid_argument("no golden scene '" + name + "' (allowed: " + names + ")");
}

GoldenSet loadGoldenSet(const std::string& dir) {
  std::ifstream in(dir + "/golden.json");
  if (!in) throw std::runtime_error("cannot read " + dir + "/golden.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  GoldenSet set;
  set.dir = dir;
  set.width = j.at("width").get<int>();
  set.height = j.at("height").get<int>();
  const Tolerance defaults = readTolerance(j.at("default_tolerance"), Tolerance{});
  for (const nlohmann::json& s : j.at("scenes")) {
    GoldenCase c;
    c.name = s.at("name").get<std::string>();
    c.scene = loadSceneFile(dir + "/" + s.at("scene").get<std::string>());
    c.scene.width = set.width;
    c.scene.height = set.height;
    c.frames = s.value("frames", 1);
    c.host_composite = s.value("host_composite", false);
    c.reference = s.value("reference", "none");
    c.why_no_reference = s.value("why_no_reference", "");
    c.covers = s.value("covers", "");
    if (s.contains("accept")) c.accept = s["accept"];
    if (s.contains("mutations_not_flagged")) c.mutations_not_flagged = s["mutations_not_flagged"];
    c.tolerance = s.contains("tolerance") ? readTolerance(s["tolerance"], defaults) : defaults;
    set.cases.push_back(std::move(c));
  }
  return set;
}

std::string goldenPath(const GoldenSet& set, const std::string& backend, const std::string& name,
                       const std::string& extension) {
  return set.dir + "/images/" + backend + "/" + name + extension;
}

}  // namespace sky::golden
