#pragma once
// What a run produced, as the output writers see it (run_files, run_summary, run_figures): the
// trajectory, the cycles, the outcome and the final state of the ground's estimators. The loop
// (run.cpp) fills it; nothing here knows about DDS or the flight process.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ground/ops/scenario.hpp"
#include "ground/sensors/pose_estimate.hpp"
#include "ground/sim/drive.hpp"
#include "ground/sim/referee.hpp"
#include "ground/terrain/height_grid.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::ground {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kOverthinkAce = 275;  // the paper's overthink threshold (FACTS §1)

struct Pose {
  double x = 0, y = 0, h = 0;
};

struct TrajectoryRow {
  double t, x, y, h;
  double roll_deg, pitch_deg, clearance_m, slip;
  bool settled;
};

struct CycleRow {
  std::uint32_t cycle, step;  // step: the sequence step (1-based) the cycle served
  double t_capture, t_ready, t_issue, planning, budget, stopped;
  double cpu_share;  // timing.nav_cpu_share in force: planning = flight's time / share
  bool counted;      // false for the first cycle of a segment: the rover was standing anyway
  msg::CycleReport report;
  msg::DriveCommand command;
  Pose at_capture;  // the truth
  Pose estimate;    // what the frame told the flight
};

struct RunRecord {
  RunRecord(const Scenario& s, const HeightGrid& t) : sc(s), terrain(t) {}
  const Scenario& sc;
  const HeightGrid& terrain;
  std::vector<TrajectoryRow> trajectory;
  std::vector<CycleRow> cycles;
  Pose pose;  // the truth, now
  double t = 0, path_length = 0, stopped_total = 0;
  // Straight lines from the start through the true pose at the end of each AutoNav segment.
  double straight_reached = 0;
  std::string outcome = "reached_goal";
  std::string detail;
  bool complete = true;
  const SequenceStep* last_goal = nullptr;  // the last autonav_to started
  double max_estimate_error = 0;
  PoseEstimate final_estimate;  // what the flight was told last
  SafetySummary safety;         // the referee's, at the end
  // For path.png: every costmap cell the flight reported, as it last reported it, keyed by its
  // world index, and every zone and waypoint that was in force.
  std::map<std::pair<long, long>, std::uint8_t> costmap_cells;
  double costmap_cell_m = 1.0;
  PathOverlay overlay;
};

}  // namespace rp::ground
