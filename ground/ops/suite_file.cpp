#include "ground/ops/suite_file.hpp"

#include <filesystem>
#include <set>

#include "ground/ops/scenario.hpp"
#include "ground/ops/strict_yaml.hpp"

namespace rp::ground {

Suite load_suite(const std::string& path) {
  const YamlFile f(path);
  const YAML::Node root = f.load();
  Suite s;
  s.path = path;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<YAML::Node> entries;
  walk(f, root, "",
       {{"version",
         [&](const YAML::Node& v) {
           if (whole_number(f, v, "version", 1, 1e9) != 1)
             f.fail(v, "version", "this build reads version 1");
         }},
        {"name",
         [&](const YAML::Node& v) {
           s.name = text(f, v, "name");
           check_file_name(f, v, "name", s.name);  // it names the output folder
         }},
        {"flight",
         [&](const YAML::Node& v) {
           s.flight = text(f, v, "flight", {"native", "emulated"});
         }},
        {"scenarios",
         [&](const YAML::Node& v) {
           if (!v.IsSequence() || v.size() == 0)
             f.fail(v, "scenarios", "expected a non-empty list of scenario files");
           for (const auto& e : v) entries.push_back(e);
         }}},
       {"scenarios"});
  std::set<std::string> seen;
  for (const YAML::Node& e : entries) {
    const std::string file = text(f, e, "scenarios");
    const std::string at = (base / file).lexically_normal().string();
    const std::string stem = std::filesystem::path(file).stem().string();
    if (!seen.insert(stem).second)
      f.fail(e, "scenarios", "two entries named '" + stem + "': each needs its own output folder");
    try {
      (void)load_scenario(at);
    } catch (const ScenarioError& err) {
      f.fail(e, "scenarios", std::string("entry ") + file + ": " + err.what());
    }
    s.scenarios.push_back(at);
    s.names.push_back(stem);
  }
  return s;
}

}  // namespace rp::ground
