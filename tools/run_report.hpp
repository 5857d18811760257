#pragma once
// What a user reads after a run: one outcome line from OUT/summary.json (outcome and its reason,
// distance, cycles, planning time against the budget, overthink), printed by `run` and `demo`
// whatever the exit code, so a failed run says why on the spot.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace rp::tools {

// The outcome line(s) of a summary; "" if the summary lacks the keys.
std::string outcome_line(const nlohmann::json& summary);
// Reads DIR/summary.json and prints its outcome line; false when there is none to read.
bool print_outcome_line(const std::string& dir, FILE* out);
// The emulator's line of an emulated run (instructions, MIPS, real-time factor), from
// summary.json and performance.json; nothing for a native run.
void print_emulator_line(const std::string& dir, FILE* out);

}  // namespace rp::tools
