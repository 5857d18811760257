#include "ground/sim/referee.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rp::ground {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Violation at(const TrajectorySample& s, const char* limit, double value, double threshold,
             const char* fmt) {
  Violation v{s.t_s, s.pose.x_m, s.pose.y_m, s.maneuver, limit, value, threshold, {}};
  char b[160];
  std::snprintf(b, sizeof b, fmt, value, threshold);
  v.why = b;
  return v;
}

}  // namespace

SafetyReferee::SafetyReferee(const HeightGrid& terrain, const RoverGeometry& geometry,
                             const SafetyLimits& limits)
    : terrain_(terrain), geometry_(geometry), limits_(limits) {
  summary_.min_clearance_m = std::numeric_limits<double>::infinity();
}

std::vector<Violation> SafetyReferee::check(const TrajectorySample& s) {
  std::vector<Violation> out;
  ++summary_.samples;
  measure_ = SafetyMeasure{};
  if (!s.settled) {
    // No settled state is the referee's worst case: a wheel against a wall or off the terrain.
    Violation v{s.t_s, s.pose.x_m, s.pose.y_m,    s.maneuver, "no_settled_state",
                0,     0,          s.settle_error};
    out.push_back(v);
  } else {
    const SettledState& st = s.state;
    for (int w = 0; w < kWheels; ++w)
      measure_.wheel_drop_m = std::max(measure_.wheel_drop_m, st.wheel_drop_m[w]);
    measure_.rocker_deg = std::fabs(st.rocker_diff_rad) / kDeg;
    measure_.max_bogie_deg =
        std::max(std::fabs(st.bogie_left_rad), std::fabs(st.bogie_right_rad)) / kDeg;
    const double tilt = st.tilt_rad / kDeg;
    SafetySummary& m = summary_;
    m.min_clearance_m = std::min(m.min_clearance_m, st.belly_clearance_m);
    m.max_tilt_deg = std::max(m.max_tilt_deg, tilt);
    m.max_wheel_drop_m = std::max(m.max_wheel_drop_m, measure_.wheel_drop_m);
    m.max_rocker_deg = std::max(m.max_rocker_deg, measure_.rocker_deg);
    m.max_bogie_deg = std::max(m.max_bogie_deg, measure_.max_bogie_deg);
    const SafetyLimits& L = limits_;
    if (st.belly_clearance_m < L.min_clearance_m)
      out.push_back(at(s, "clearance", st.belly_clearance_m, L.min_clearance_m,
                       "belly clearance %.3f m below the %.3f m limit"));
    if (tilt > L.max_tilt_deg)
      out.push_back(at(s, "tilt", tilt, L.max_tilt_deg, "tilt %.2f deg over the %.2f deg limit"));
    if (measure_.wheel_drop_m > L.max_wheel_drop_m)
      out.push_back(at(s, "wheel_drop", measure_.wheel_drop_m, L.max_wheel_drop_m,
                       "wheel drop %.3f m over the %.3f m limit"));
    if (measure_.rocker_deg > L.max_rocker_deg)
      out.push_back(at(s, "rocker", measure_.rocker_deg, L.max_rocker_deg,
                       "rocker differential %.2f deg over the %.2f deg limit"));
    if (measure_.max_bogie_deg > L.max_bogie_deg)
      out.push_back(at(s, "bogie", measure_.max_bogie_deg, L.max_bogie_deg,
                       "bogie angle %.2f deg over the %.2f deg limit"));
  }
  summary_.violations.insert(summary_.violations.end(), out.begin(), out.end());
  return out;
}

}  // namespace rp::ground
