#pragma once
// The messages between ground and flight, DDS-free, in the byte-order-explicit codec.
// On the PowerPC target the flight reads and writes these as framed records on fixed file
// descriptors; the emulator's PIL bridge and the native flight carry the same records over DDS.
//
// Frame: "RPMS" | u16 version | u8 type | u8 0 | u32 payload length | payload | u32 CRC-32(payload)
// A frame with a bad magic, version, type, length or CRC is rejected with what and where.
#include <cstdint>
#include <string>
#include <vector>

#include "interfaces/codec/codec.hpp"

namespace rp::msg {

// 2: the sequence state (Goal) and the costmap snapshot; 3: the heuristic phase, heuristic 2
// (learned) and per-phase cycles and instructions
constexpr std::uint16_t kVersion = 3;
constexpr std::uint32_t kMaxPayload = 64u << 20;  // 64 MiB: ~5.6 M points

enum class Type : std::uint8_t {
  kSensorFrame = 1,
  kDriveCommand = 2,
  kCycleReport = 3,
  kShutdown = 4
};

struct Point {
  float x, y, z;  // rover level frame [m]
};

// Operator zones: polygons in the world frame, 3..kMaxZoneVertices vertices each.
constexpr std::uint32_t kMaxZones = 8;  // keep-out zones in force at once
constexpr std::uint32_t kMaxZoneVertices = 16;
struct Vertex {
  double x_m, y_m;
};
using Zone = std::vector<Vertex>;

// The operator's sequence state for the AutoNav segment being driven: its goal, the zones in
// force and the planner settings that `set` steps chose. It travels inside every SensorFrame, so
// it can never arrive out of step with the frame it applies to.
struct Goal {
  std::uint32_t step = 0;  // 1-based index of the sequence step being executed
  double x_m = 0, y_m = 0, tolerance_m = 1;
  std::uint8_t heuristic = 0;  // 0 none, 1 gradient convolution, 2 learned
  bool first_feasible = false;
  std::int32_t min_evaluations = 250;  // the stop rule's M (FACTS §1)
  std::vector<Zone> keep_out;
  Zone keep_in;  // empty: no keep-in zone
};

// Ground → flight, once per cycle: the stereo result of the frame captured at t_capture.
struct SensorFrame {
  std::uint32_t cycle = 0;
  double t_capture_s = 0, t_ready_s = 0;     // ground (simulation) time
  double x_m = 0, y_m = 0, heading_rad = 0;  // pose estimate at capture
  double current_curvature = 0;              // steering state [1/m]
  Goal goal;
  std::vector<Point> points;
};

// Flight → ground: the maneuver to drive next, stamped with the flight clock when issued.
struct DriveCommand {
  std::uint32_t cycle = 0;
  std::uint8_t outcome =
      0;                  // 0 path found, 1 no feasible path, 2 goal reached (flight CycleOutcome)
  std::uint8_t kind = 0;  // 0 none, 1 turn, 2 arc (flight Maneuver::Kind)
  double turn_rad = 0, curvature = 0, length_m = 0;
  double t_issue_s = 0;
};

// The flight's costmap as the cycle left it, one code per cell, row-major from the south-west
// cell: the ground draws it under the driven path (it never sees the flight's memory otherwise).
constexpr std::uint8_t kCellUnknown = 0;     // not yet imaged
constexpr std::uint8_t kCellMaxKnown = 253;  // known: 1 + cost [s/m] / kCellCostStep, capped here
constexpr std::uint8_t kCellLethal = 254;    // extreme tilt or a failed plane fit
constexpr std::uint8_t kCellKeepOut = 255;   // an operator zone
constexpr double kCellCostStep = 0.1;        // [s/m] per code step
constexpr std::uint16_t kMaxCostmapSize = 1024;
struct CostmapSnapshot {
  double x0_m = 0, y0_m = 0, cell_m = 1;  // world position of the south-west corner; cell size
  std::uint16_t size = 0;                 // size x size cells
  std::vector<std::uint8_t> cells;
};

// Flight → ground: what the cycle cost.
struct CycleReport {
  std::uint32_t cycle = 0;
  double t_start_s = 0, t_issue_s = 0;
  double phase_s[5] = {0, 0, 0, 0, 0};  // map, terrain_analysis, ranking, ace, heuristic
  // Per phase, from the processor's performance counters (0 without them, as natively): cycles
  // and instructions completed, 32-bit differences of the counters.
  std::uint32_t phase_cycles[5] = {0, 0, 0, 0, 0};
  std::uint32_t phase_instructions[5] = {0, 0, 0, 0, 0};
  std::int32_t ace_evaluations = 0, paths_ranked = 0, paths_evaluated = 0, paths_feasible = 0;
  CostmapSnapshot costmap;
};

std::uint32_t crc32(const std::uint8_t* data, std::size_t n);

// Encoders return a complete frame.
std::vector<std::uint8_t> encode(const SensorFrame& m);
std::vector<std::uint8_t> encode(const DriveCommand& m);
std::vector<std::uint8_t> encode(const CycleReport& m);
std::vector<std::uint8_t> encode_shutdown();

// A frame's 12-byte header, parsed and checked; payload_length bytes and a CRC follow.
struct FrameHeader {
  Type type;
  std::uint32_t payload_length;
};
constexpr std::size_t kHeaderSize = 12;
bool parse_header(const std::uint8_t* h, FrameHeader& out, std::string& error);

// Decoders take the payload + CRC (what follows the header) and check the CRC and the layout.
bool decode(const std::uint8_t* body, std::size_t size, SensorFrame& out, std::string& error);
bool decode(const std::uint8_t* body, std::size_t size, DriveCommand& out, std::string& error);
bool decode(const std::uint8_t* body, std::size_t size, CycleReport& out, std::string& error);

}  // namespace rp::msg
