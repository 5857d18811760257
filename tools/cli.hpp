#pragma once
// Declared command-line options (CLI11) for every subcommand: help, types, ranges and errors come
// from one declaration. A mistake is one line, "roverpil CMD: --option: what (accepted range)",
// with exit code kBadInput; --help prints the options with their defaults and units, exit 0.
#include <CLI/CLI.hpp>
#include <string>

#include "tools/command.hpp"

namespace rp::tools {

// A subcommand's parser: `roverpil NAME` with a one-paragraph description.
class Cli {
 public:
  Cli(const std::string& name, const std::string& description);
  CLI::App& app() { return app_; }
  // Parses; returns -1 to go on, else the exit code to return (0 after --help, 2 on a mistake,
  // with the message printed).
  int parse(int argc, char** argv);

  // A number in [lo, hi] (finite; `whole` refuses fractions). The user's own text is echoed in
  // the message, and the range in plain numbers: "--seed: 2.5 is not a whole number in [0, 1e15]".
  CLI::Option* number(const std::string& flag, double& into, double lo, double hi,
                      const std::string& help, bool whole = false);
  // "X,Y" (or "XxY" with sep 'x') with both parts finite and in [lo, hi].
  CLI::Option* pair(const std::string& flag, double& x, double& y, double lo, double hi,
                    const std::string& help, char sep = ',');
  // One of a fixed set of words.
  CLI::Option* choice(const std::string& flag, std::string& into,
                      const std::vector<std::string>& allowed, const std::string& help);

 private:
  std::string name_;
  CLI::App app_;
};

// Parses a whole text as a number (no trailing characters, finite); false otherwise.
bool parse_finite(const std::string& text, double& out);

}  // namespace rp::tools
