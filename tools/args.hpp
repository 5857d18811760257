#pragma once
// Minimal strict option parsing for subcommands: --name VALUE and --flag; anything unknown is a
// UsageError naming it.
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/command.hpp"

namespace rp::tools {

class Args {
 public:
  // `with_value` and `flags` list the accepted option names (without the leading --).
  Args(int argc, char** argv, std::set<std::string> with_value, std::set<std::string> flags) {
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      if (a.rfind("--", 0) != 0) {
        positional_.push_back(a);
        continue;
      }
      const std::string name = a.substr(2);
      if (flags.count(name)) {
        flags_.insert(name);
      } else if (with_value.count(name)) {
        if (i + 1 >= argc) throw UsageError{"option --" + name + " needs a value"};
        values_[name] = argv[++i];
      } else {
        throw UsageError{"unknown option '" + a + "'"};
      }
    }
  }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  double number(const std::string& name, double fallback) const {
    if (!has(name)) return fallback;
    return parse_number(name, values_.at(name));
  }
  const std::vector<std::string>& positional() const { return positional_; }

  static double parse_number(const std::string& what, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') throw UsageError{what + ": '" + text + "' is not a number"};
    return v;
  }
  // "X,Y" → two numbers.
  static void parse_pair(const std::string& what, const std::string& text, double* a, double* b) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) throw UsageError{what + ": expected X,Y, got '" + text + "'"};
    *a = parse_number(what, text.substr(0, comma));
    *b = parse_number(what, text.substr(comma + 1));
  }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace rp::tools
