#pragma once
// A recorded planning cycle: everything one cycle reads (parameters, pose, goal, keep-out zones,
// the point cloud), in the byte-order-explicit format of docs/record-format.md. Written by
// `roverpil plan --record`, read by `flight-cycle` on the host and on the PowerPC 750, so both
// targets plan from bit-identical inputs.
#include <cstdint>
#include <string>
#include <vector>

#include "flight/planner/planner.hpp"

namespace rp::flight {

constexpr char kRecordMagic[4] = {'R', 'P', 'C', 'Y'};
// 2: a keep-in polygon after the keep-out zones; 3: the "learned" parameter section (version 2
// records still read, with the learned heuristic's defaults)
constexpr std::uint16_t kRecordVersion = 3;

struct CycleRecord {
  PlannerParams params;
  Pose2 pose;
  Goal goal;
  KeepOutZones keep_out;
  double current_curvature = 0;
  std::vector<Point3f> points;
};

std::vector<std::uint8_t> encode_record(const CycleRecord& record);
// Decodes and validates; on failure returns false with `error` naming what and the byte offset.
bool decode_record(const std::uint8_t* data, std::size_t size, CycleRecord& record,
                   std::string& error);

CycleInput make_input(const CycleRecord& record);

}  // namespace rp::flight
