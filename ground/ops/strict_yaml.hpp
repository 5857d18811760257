#pragma once
// Strict reading of roverpil's YAML input files (scenarios, campaigns): every key must be known,
// none given twice, required ones present, values of the right type and range. Each mistake is a
// ScenarioError "FILE:LINE: key 'K': what".
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>
#include <string>

#include "ground/ops/scenario.hpp"

namespace rp::ground {

class YamlFile {
 public:
  explicit YamlFile(std::string file) : file_(std::move(file)) {}
  // Parses the file; a missing file or malformed YAML is a ScenarioError with the line.
  YAML::Node load() const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

using Handlers = std::map<std::string, std::function<void(const YAML::Node&)>>;

// Visits a mapping: every key must have a handler; `required` keys must appear.
void walk(const YamlFile& c, const YAML::Node& map, const std::string& where, const Handlers& h,
          const std::set<std::string>& required = {});
double number(const YamlFile& c, const YAML::Node& n, const std::string& key, double lo, double hi);
std::string text(const YamlFile& c, const YAML::Node& n, const std::string& key,
                 const std::set<std::string>& allowed = {});
bool boolean(const YamlFile& c, const YAML::Node& n, const std::string& key);

}  // namespace rp::ground
