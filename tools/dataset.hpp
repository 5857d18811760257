#pragma once
// The learned heuristic's training data (docs/learned.md, "Dataset"): heightmaps exactly as the
// flight built them in a closed-loop run, replayed from the run's recorded SensorFrames through
// the same planner, and at each sampled cycle ACE's own verdict at every label cell x 8 headings.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "flight/planner/planner.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::tools {

constexpr char kDatasetMagic[4] = {'R', 'P', 'D', 'S'};
constexpr std::uint16_t kDatasetVersion = 1;

struct DatasetSample {
  std::uint32_t cycle = 0;
  flight::Pose2 plan_from;              // where the cycle planned from (the heightmap follows it)
  double map_min_x = 0, map_min_y = 0;  // world position of the heightmap's south-west corner
  std::vector<float> heights;           // map_cells^2, row-major from the south-west; NaN unknown
  std::vector<std::uint8_t> verdicts;   // headings x grid^2: flight::AceVerdict codes
};

struct DatasetTerrain {
  std::string name, cls, terrain;
  std::uint64_t seed = 0;
  double cfa = 0, slope_deg = 0;
  bool validation = false;
  std::uint32_t ace_hash = 0;
  int map_cells = 160, grid = 80;
  double cell_m = 0.10;
  std::uint32_t run_cycles = 0;
  std::vector<DatasetSample> samples;
};

// ACE's verdict for a pose at every label cell centre (the centre of each 2 x 2 block of
// heightmap cells) and heading k · 45 deg, on the planner's current heightmap and costmap planes.
void label_cycle(const flight::Planner& planner, DatasetSample& out);

std::vector<std::uint8_t> encode_terrain(const DatasetTerrain& t);

// Which of `count` cycles to sample: `n` distinct ones (all if fewer), drawn from `seed`,
// returned in increasing order.
std::vector<std::uint32_t> sample_cycles(std::uint32_t count, int n, std::uint64_t seed);

// Called after each replayed cycle with its index in the recording, the planner, where it planned
// from, and what it sent.
using CycleHook =
    std::function<void(std::uint32_t index, const flight::Planner&, const flight::Pose2&,
                       const msg::DriveCommand&, const msg::CycleReport&)>;

// Replays recorded frames through the flight's loop with the planner of `params_file`, every
// frame's heuristic set to `heuristic` (0 none, 1 gradient, 2 learned; -1 keeps the frames'),
// `model` loaded at boot when not empty. Throws std::runtime_error with what and where.
void replay_frames(const std::string& params_file, const std::string& frames_file, int heuristic,
                   const std::string& model, const CycleHook& on_cycle);

// Replays a run's recorded frames (`frames_file`) through a planner built from the run's
// flight_params.rpcy, checks each cycle's ACE count against the run's cycles.csv (the replay
// must be the flight's own cycle), and labels the sampled cycles. Throws std::runtime_error with
// what and where on a mismatch or an unreadable file.
void replay_and_label(const std::string& run_dir, const std::string& frames_file, int maps,
                      std::uint64_t seed, DatasetTerrain& out);

}  // namespace rp::tools
