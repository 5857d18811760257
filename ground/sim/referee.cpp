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

double SafetyReferee::wheel_drop_m(const SettledState& s, int wheel) const {
  const Vec3& a = s.axle_m[wheel];
  const double c = std::cos(s.pose.heading_rad), sn = std::sin(s.pose.heading_rad);
  const double hx = geometry_.wheel_radius_m, hy = 0.5 * geometry_.wheel_width_m;
  // Cells whose centre lies in the oriented footprint; scan its bounding box.
  const double ex = std::fabs(c) * hx + std::fabs(sn) * hy,
               ey = std::fabs(sn) * hx + std::fabs(c) * hy;
  const double r = terrain_.res_m();
  const int x0 = std::max(0, static_cast<int>(std::floor((a.x - ex - terrain_.x0_m()) / r)));
  const int x1 =
      std::min(terrain_.nx() - 1, static_cast<int>(std::ceil((a.x + ex - terrain_.x0_m()) / r)));
  const int y0 = std::max(0, static_cast<int>(std::floor((a.y - ey - terrain_.y0_m()) / r)));
  const int y1 =
      std::min(terrain_.ny() - 1, static_cast<int>(std::ceil((a.y + ey - terrain_.y0_m()) / r)));
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = terrain_.cell_x_m(ix) - a.x, dy = terrain_.cell_y_m(iy) - a.y;
      if (std::fabs(c * dx + sn * dy) > hx || std::fabs(-sn * dx + c * dy) > hy) continue;
      lo = std::min(lo, terrain_.at(ix, iy));
      hi = std::max(hi, terrain_.at(ix, iy));
    }
  }
  return hi >= lo ? static_cast<double>(hi) - lo : 0.0;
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
      measure_.wheel_drop_m = std::max(measure_.wheel_drop_m, wheel_drop_m(st, w));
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
