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
// A number that must also be whole (counts, seeds, versions): "1.5" is refused.
double whole_number(const YamlFile& c, const YAML::Node& n, const std::string& key, double lo,
                    double hi);
// A number as a reader writes it: "1e+308", "0.5", "250", never printf's "%f" padding.
std::string plain(double v);
std::string text(const YamlFile& c, const YAML::Node& n, const std::string& key,
                 const std::set<std::string>& allowed = {});
bool boolean(const YamlFile& c, const YAML::Node& n, const std::string& key);
// A value that becomes a file or folder name (scenario, campaign, class and variant names):
// letters, digits, '_', '-' and '.', not starting with '.', at most 100 characters. Anything else
// ('/', "..", a newline) could place results outside out/.
void check_file_name(const YamlFile& c, const YAML::Node& at, const std::string& key,
                     const std::string& name);

}  // namespace rp::ground
