#pragma once
// Suite files (docs/scenario-format.md, "Suites"): a named list of scenario files, strict like
// scenarios. Every entry is checked (it exists and parses as a scenario) before any is run.
#include <string>
#include <vector>

namespace rp::ground {

struct Suite {
  std::string path;
  std::string name = "suite";
  std::string flight;                  // "" = each scenario's own; native | emulated
  std::vector<std::string> scenarios;  // paths, relative to the suite file's folder
  std::vector<std::string> names;      // each entry's row name (its file stem), unique
};

// Reads the suite and loads each scenario it names; the first problem is a ScenarioError
// naming the file, the line and the key.
Suite load_suite(const std::string& path);

}  // namespace rp::ground
