#pragma once
// The flight software's main loop, written against a port (F Prime style): the loop never knows
// whether frames arrive over file descriptors under the RAD750 emulator, over DDS natively, or
// from a test harness.
#include <string>

#include "flight/planner/planner.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::flight {

class FlightPort {
 public:
  virtual ~FlightPort() = default;
  // Blocks for the next frame. Returns false at a shutdown (error empty) or on a bad frame
  // (error says what).
  virtual bool receive(msg::SensorFrame& frame, std::string& error) = 0;
  virtual bool send(const msg::DriveCommand& command, const msg::CycleReport& report,
                    std::string& error) = 0;
  // The flight clock: emulated time under the emulator (the bridge holds it at >= t_ready while
  // a frame is delivered); for the native flight, a model clock (see NativeClock).
  virtual Clock& clock() = 0;
  // The issue time of a cycle: the flight clock now, or a model of it natively.
  virtual double issue_time(const msg::SensorFrame& frame, const CycleResult& result) = 0;
};

// Plans every frame until shutdown. Returns 0 at a clean shutdown, 2 on a bad frame (malformed, or
// zones or settings the flight cannot take), 3 when the port fails; `error` says why.
int run_flight_loop(Planner& planner, FlightPort& port, std::string& error);

// The planner's input for a frame, zones included. False (error says why) when the frame's zones
// exceed what the flight holds.
bool input_from(const msg::SensorFrame& frame, const std::vector<Point3f>& points, CycleInput& in,
                std::string& error);
// Boot: reads the learned heuristic's model file into the planner (allocates; before the first
// cycle). An empty path loads nothing; then a planner whose parameters switch the learned
// heuristic on is refused too. False with what and where in `error`: the flight must not start.
bool load_model_file(Planner& planner, const std::string& path, std::string& error);
// Applies the frame's planner settings (the sequence's `set` steps); false when invalid.
bool configure_from(Planner& planner, const msg::Goal& goal, std::string& error);
// The costmap as the ground draws it (codes in interfaces/codec/messages.hpp).
void snapshot(const Costmap& costmap, msg::CostmapSnapshot& out);
Pose2 predict_end(const Pose2& at_capture, const Maneuver& m);

}  // namespace rp::flight
