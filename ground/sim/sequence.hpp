#pragma once
// Operator drive sequences (docs/ground-sim.md, "Drive sequences"): a YAML list of commands
//   - turn: DEG                              # in place, counter-clockwise positive
//   - arc: {curvature: 1/M, length: M}       # curvature > 0 bends left; length < 0 reverses
//   - straight: M
// Strict: anything else is a SequenceError naming the file, the line and the key.
#include <stdexcept>
#include <string>
#include <vector>

#include "ground/dynamics/maneuver.hpp"

namespace YAML {
class Node;
}

namespace rp::ground {

// what() = "FILE:LINE: key 'KEY': problem" (or "FILE:LINE: problem" where no key applies).
class SequenceError : public std::runtime_error {
 public:
  SequenceError(const std::string& file, int line, const std::string& key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
  int line_;
};

struct SequenceCommand {
  Maneuver maneuver;
  int line = 0;      // 1-based line of the command in its file
  std::string text;  // the command as the operator would say it ("arc 0.1 1/m for 3 m")
};

// Limits on a command's values (beyond them the command is refused, not clipped).
struct SequenceLimits {
  double max_turn_deg = 360.0;
  double max_curvature_1pm = 10.0;  // a 0.1 m turn radius; tighter is a turn in place
  double max_length_m = 1000.0;
};

// One list item `{turn|arc|straight: ...}` into `out`. Returns false, throwing nothing, when the
// item is a single-key mapping naming another command (scenarios add autonav_to, keep_out, ...);
// a bad value, or an item that is not a single-key mapping, is a SequenceError.
bool parse_drive_command(const YAML::Node& item, const std::string& file, SequenceCommand& out,
                         const SequenceLimits& limits = {});

std::vector<SequenceCommand> parse_sequence(const std::string& yaml_text, const std::string& file,
                                            const SequenceLimits& limits = {});
std::vector<SequenceCommand> load_sequence(const std::string& path,
                                           const SequenceLimits& limits = {});

}  // namespace rp::ground
