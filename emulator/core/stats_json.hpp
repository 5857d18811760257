#pragma once
// --stats FILE: the run's figures as JSON (keys documented in docs/emulator.md).
#include <string>

#include "emulator/core/emulator.hpp"

namespace rp::emu {

std::string stats_json(const RunResult& r);

}  // namespace rp::emu
