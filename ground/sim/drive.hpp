#pragma once
#include <opencv2/core.hpp>
// A blind operator drive: a fixed sequence executed on the true terrain with the safety referee
// watching, and the files every such run writes (docs/ground-sim.md, "roverpil drive").
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ground/dynamics/motion.hpp"
#include "ground/sim/referee.hpp"
#include "ground/sim/sequence.hpp"
#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

struct DriveConfig {
  Pose2 start;  // world pose at t = 0
  std::uint64_t seed = 1;
  MotionParams motion;
  SlipParams slip;
  SettleParams settle;
  SafetyLimits limits;
  bool stop_at_violation = true;  // the referee ends the trial (ARCHITECTURE, "sim/")
};

struct DriveRow {  // one trajectory sample with what the referee measured there
  TrajectorySample sample;
  SafetyMeasure measure;
};

struct DriveResult {
  std::string outcome;  // "sequence_complete" or "safety_violation"
  int commands = 0, commands_executed = 0;
  std::vector<DriveRow> rows;
  SafetySummary safety;
  long cvode_steps = 0;
};

// The driven path on the shaded terrain, start and end marked, violations circled, the rover's
// footprint where it ended (used by `roverpil drive` and `roverpil run`).
// What a closed-loop run draws under the path: the flight's costmap cells as it last saw them and
// the operator zones (world frame).
struct PathOverlay {
  struct Cell {
    double x0_m, y0_m, size_m;  // south-west corner and side
    cv::Scalar bgr;
  };
  std::vector<Cell> cells;  // blended over the terrain shading
  std::vector<std::vector<std::pair<double, double>>> keep_out, keep_in;  // outlines
  struct Waypoint {
    double x_m, y_m, tolerance_m;
  };
  std::vector<Waypoint> waypoints;  // AutoNav goals: their tolerance circles
};

// Where the image lies in the world: the outer edges of its first and last pixels [m], so that a
// caller can draw axes around it. The frame holds the path and every waypoint's circle (as far
// as the terrain reaches).
struct PathFrame {
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
};
cv::Mat path_image(const HeightGrid& terrain, const RoverGeometry& geometry,
                   const DriveResult& result, const PathOverlay* overlay = nullptr,
                   PathFrame* frame = nullptr);

// Executes `steps` from config.start on `terrain`; the referee checks every sample.
DriveResult run_drive(const HeightGrid& terrain, const std::vector<SequenceCommand>& steps,
                      const DriveConfig& config);

// The nominal (slip-free) end points of the sequence's maneuvers from `start`: bounds for the
// terrain a drive needs.
std::vector<Pose2> nominal_waypoints(const Pose2& start, const std::vector<SequenceCommand>& steps);

// Provenance written into safety.json.
struct DriveProvenance {
  std::string terrain, sequence;
  std::uint64_t seed = 1;
};

// Writes OUT/trajectory.csv, OUT/path.png and OUT/safety.json under temporary names
// (.partial-*) and renames them only when all three are complete. Throws std::runtime_error
// naming the file on a write failure.
void write_drive_outputs(const std::string& out_dir, const HeightGrid& terrain,
                         const std::vector<SequenceCommand>& steps, const DriveConfig& config,
                         const DriveResult& result, const DriveProvenance& provenance);

// Removes the three outputs (and any leftover .partial-* of them) from out_dir, so that a run that
// fails before writing cannot leave an older run's files looking like its own.
void remove_drive_outputs(const std::string& out_dir);

// The CSV header (documented in docs/ground-sim.md).
const char* trajectory_csv_header();

}  // namespace rp::ground
