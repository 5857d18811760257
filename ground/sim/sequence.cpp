#include "ground/sim/sequence.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace rp::ground {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Context {
  const std::string& file;
  const SequenceLimits& limits;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    throw SequenceError(file, at.Mark().line + 1, key, what);
  }
};

double number(const Context& c, const YAML::Node& n, const std::string& key, double limit) {
  if (!n.IsScalar()) c.fail(n, key, "expected a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    c.fail(n, key, "'" + n.Scalar() + "' is not a number");
  }
  if (!std::isfinite(v)) c.fail(n, key, "'" + n.Scalar() + "' is not a finite number");
  if (std::fabs(v) > limit) {
    std::ostringstream s;
    s << n.Scalar() << " is out of range [-" << limit << ", " << limit << "]";
    c.fail(n, key, s.str());
  }
  return v;
}

Maneuver arc(const Context& c, const YAML::Node& n) {
  if (!n.IsMap()) c.fail(n, "arc", "expected {curvature: 1/M, length: M}");
  YAML::Node curvature, length;  // reset() rebinds; operator= would assign through the handle
  bool has_curvature = false, has_length = false;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool* seen = k == "curvature" ? &has_curvature : k == "length" ? &has_length : nullptr;
    if (!seen) c.fail(it->first, "arc." + k, "unknown key (expected curvature, length)");
    if (*seen) c.fail(it->first, "arc." + k, "given twice");
    *seen = true;
    (k == "curvature" ? curvature : length).reset(it->second);
  }
  if (!has_curvature) c.fail(n, "arc.curvature", "missing (arc needs curvature and length)");
  if (!has_length) c.fail(n, "arc.length", "missing (arc needs curvature and length)");
  return Maneuver::arc(number(c, curvature, "arc.curvature", c.limits.max_curvature_1pm),
                       number(c, length, "arc.length", c.limits.max_length_m));
}

bool drive_command(const Context& c, const YAML::Node& item, SequenceCommand& step) {
  if (!item.IsMap() || item.size() != 1)
    c.fail(item, "", "each item must be one command: turn, arc or straight");
  const auto it = item.begin();
  const std::string key = it->first.Scalar();
  step.line = it->first.Mark().line + 1;
  if (key == "turn")
    step.maneuver = Maneuver::turn(number(c, it->second, "turn", c.limits.max_turn_deg) * kDeg);
  else if (key == "straight")
    step.maneuver = Maneuver::straight(number(c, it->second, "straight", c.limits.max_length_m));
  else if (key == "arc")
    step.maneuver = arc(c, it->second);
  else
    return false;
  step.text = step.maneuver.describe();
  return true;
}

}  // namespace

SequenceError::SequenceError(const std::string& file, int line, const std::string& key,
                             const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? "" : "key '" + key + "': ") + what),
      file_(file),
      key_(key),
      line_(line) {}

std::vector<SequenceCommand> parse_sequence(const std::string& text, const std::string& file,
                                            const SequenceLimits& limits) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SequenceError(file, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  const Context c{file, limits};
  if (!root.IsDefined() || root.IsNull()) throw SequenceError(file, 1, "", "no commands");
  if (!root.IsSequence()) c.fail(root, "", "expected a list of commands (- turn: DEG, ...)");
  std::vector<SequenceCommand> steps;
  for (const YAML::Node& item : root) {
    SequenceCommand step;
    if (!drive_command(c, item, step))
      c.fail(item.begin()->first, item.begin()->first.Scalar(),
             "unknown command (expected turn, arc, straight)");
    steps.push_back(step);
  }
  if (steps.empty()) throw SequenceError(file, 1, "", "no commands");
  return steps;
}

bool parse_drive_command(const YAML::Node& item, const std::string& file, SequenceCommand& out,
                         const SequenceLimits& limits) {
  return drive_command(Context{file, limits}, item, out);
}

std::vector<SequenceCommand> load_sequence(const std::string& path, const SequenceLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SequenceError(path, 0, "", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_sequence(s.str(), path, limits);
}

}  // namespace rp::ground
