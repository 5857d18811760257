#pragma once
// The maneuvers the rover executes: what an operator sequence or the flight's DriveCommand asks
// for. A Perseverance-class rover cannot steer while driving (FACTS §3), so a drive is an arc of
// fixed curvature and a heading change in place is its own maneuver.
#include <string>

namespace rp::ground {

struct Maneuver {
  enum class Kind { kTurn, kArc };  // a straight drive is an arc of zero curvature
  Kind kind = Kind::kArc;
  double turn_rad = 0;       // kTurn: heading change, counter-clockwise positive
  double curvature_1pm = 0;  // kArc: 1/radius [1/m], positive = to the left
  double length_m = 0;       // kArc: path length of the body origin [m]; negative = reverse

  static Maneuver turn(double angle_rad) { return {Kind::kTurn, angle_rad, 0, 0}; }
  static Maneuver arc(double curvature_1pm, double length_m) {
    return {Kind::kArc, 0, curvature_1pm, length_m};
  }
  static Maneuver straight(double length_m) { return arc(0, length_m); }
  std::string describe() const;  // "turn 30 deg", "arc 0.1 1/m for 2 m", "straight 5 m"
};

}  // namespace rp::ground
