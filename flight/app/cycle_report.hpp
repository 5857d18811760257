#pragma once
// The JSON a planning cycle reports, printed identically by `roverpil plan --json` and by the
// `flight-cycle` program on either target (same code, same glibc printf), so outputs compare
// byte for byte when the clock is off.
#include <cstdio>

#include "flight/planner/planner.hpp"

namespace rp::flight {

struct ReportOptions {
  const char* clock = "none";  // what phase_seconds were measured with: none | host | emulated
  bool phase_times = true;
};

void write_cycle_json(std::FILE* out, const Planner& planner, const CycleInput& in,
                      const CycleResult& result, const ReportOptions& options);

}  // namespace rp::flight
