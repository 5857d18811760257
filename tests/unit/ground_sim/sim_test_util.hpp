#pragma once
// Settle functions with known answers, so motion and referee tests check their own logic without
// the cost (or the tolerances) of the KINSOL settler.
#include <cmath>

#include "ground/dynamics/motion.hpp"  // SettleFn
#include "ground/rover/settle.hpp"

namespace rp::ground::test {

// The nominal state on flat ground at z = 0 (docs/rover-model.md, "Flat").
inline SettledState flat_state(const Pose2& p) {
  SettledState s;
  s.pose = p;
  s.belly_clearance_m = 0.60;
  return s;
}

// On the plane z = tan(slope) x (uphill toward +x) the settled body lies parallel to it:
// nose-up pitch = -atan(tan(slope) cos(heading)), roll from the cross-slope component.
inline SettleFn plane_settle(double slope_rad) {
  return [slope_rad](const Pose2& p) {
    SettledState s = flat_state(p);
    const double t = std::tan(slope_rad);
    s.pitch_rad = -std::atan(t * std::cos(p.heading_rad));
    s.roll_rad = -std::atan(t * std::sin(p.heading_rad) * std::cos(s.pitch_rad));
    s.tilt_rad = std::acos(std::cos(s.roll_rad) * std::cos(s.pitch_rad));
    s.z_m = t * p.x_m;
    return s;
  };
}

}  // namespace rp::ground::test
