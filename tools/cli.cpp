#include "tools/cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ground/ops/strict_yaml.hpp"

namespace rp::tools {

namespace {

std::string range_text(double lo, double hi) {
  return "[" + rp::ground::plain(lo) + ", " + rp::ground::plain(hi) + "]";
}

// The check of number(): "" when `text` is acceptable, else why not.
std::string number_problem(const std::string& text, double lo, double hi, bool whole) {
  double v = 0;
  const std::string kind = whole ? "a whole number" : "a number";
  if (!parse_finite(text, v)) return "'" + text + "' is not " + kind + " in " + range_text(lo, hi);
  if (whole && v != std::floor(v)) return text + " is not " + kind + " in " + range_text(lo, hi);
  if (v < lo || v > hi) return text + " is outside " + range_text(lo, hi);
  return "";
}

}  // namespace

bool parse_finite(const std::string& text, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

Cli::Cli(const std::string& name, const std::string& description)
    : name_(name), app_(description, "roverpil " + name) {
  app_.get_formatter()->column_width(34);
}

int Cli::parse(int argc, char** argv) {
  try {
    app_.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app_.help().c_str(), stdout);
    return kOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "roverpil %s: %s\n(roverpil %s --help lists the options)\n", name_.c_str(),
                 e.what(), name_.c_str());
    return kBadInput;
  }
}

CLI::Option* Cli::number(const std::string& flag, double& into, double lo, double hi,
                         const std::string& help, bool whole) {
  auto check = [lo, hi, whole](std::string& text) { return number_problem(text, lo, hi, whole); };
  return app_.add_option(flag, into, help + " " + range_text(lo, hi))
      ->check(CLI::Validator(check, ""))
      ->type_name(whole ? "N" : "X")
      ->capture_default_str();
}

CLI::Option* Cli::pair(const std::string& flag, double& x, double& y, double lo, double hi,
                       const std::string& help, char sep) {
  const std::string shape = std::string("X") + sep + "Y";
  auto parse_pair = [&x, &y, lo, hi, flag, sep, shape](const CLI::results_t& r) {
    const std::string& s = r.at(0);
    const auto at = s.find(sep);
    if (at == std::string::npos || !parse_finite(s.substr(0, at), x) ||
        !parse_finite(s.substr(at + 1), y))
      throw CLI::ValidationError(flag, "'" + s + "' is not " + shape + " (two finite numbers)");
    if (x < lo || x > hi || y < lo || y > hi)
      throw CLI::ValidationError(flag, s + ": X and Y must each lie in " + range_text(lo, hi));
    return true;
  };
  return app_
      .add_option(flag, CLI::callback_t(parse_pair), help + " (each in " + range_text(lo, hi) + ")")
      ->type_name(shape)
      ->expected(1);
}

CLI::Option* Cli::choice(const std::string& flag, std::string& into,
                         const std::vector<std::string>& allowed, const std::string& help) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  CLI::Validator member = CLI::IsMember(allowed);
  member.description("");  // the type name already lists the words
  return app_.add_option(flag, into, help)->check(member)->type_name(list)->capture_default_str();
}

}  // namespace rp::tools
