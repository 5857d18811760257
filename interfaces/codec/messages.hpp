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

constexpr std::uint16_t kVersion = 1;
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

// Ground → flight, once per cycle: the stereo result of the frame captured at t_capture.
struct SensorFrame {
  std::uint32_t cycle = 0;
  double t_capture_s = 0, t_ready_s = 0;     // ground (simulation) time
  double x_m = 0, y_m = 0, heading_rad = 0;  // pose estimate at capture
  double goal_x_m = 0, goal_y_m = 0, goal_tolerance_m = 1;
  double current_curvature = 0;  // steering state [1/m]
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

// Flight → ground: what the cycle cost.
struct CycleReport {
  std::uint32_t cycle = 0;
  double t_start_s = 0, t_issue_s = 0;
  double phase_s[4] = {0, 0, 0, 0};  // map, terrain_analysis, ranking, ace
  std::int32_t ace_evaluations = 0, paths_ranked = 0, paths_evaluated = 0, paths_feasible = 0;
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
