#include "flight/ace/ace.hpp"

#include <cmath>
#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double sq(double x) {
  return x * x;
}

AceResult infeasible(AceResult r, AceVerdict why) {
  r.verdict = why;
  r.cost = kInf;
  return r;
}
}  // namespace

const char* to_string(AceVerdict v) {
  switch (v) {
    case AceVerdict::kSafe:
      return "safe";
    case AceVerdict::kUnknownTerrain:
      return "unknown_terrain";
    case AceVerdict::kGeometry:
      return "geometry";
    case AceVerdict::kWheelDrop:
      return "wheel_drop";
    case AceVerdict::kBogie:
      return "bogie";
    case AceVerdict::kRocker:
      return "rocker";
    case AceVerdict::kTilt:
      return "tilt";
    case AceVerdict::kClearance:
      return "clearance";
  }
  return "?";
}

// ---- Triangle kinematics ---------------------------------------------------------------------
// A rigid link whose two ends rest at known heights rotates by asin(Δz / l) − (its nominal base
// angle); the third vertex follows the rotation. The bogie (rear → middle axle) comes first, its
// pivot then carries the rocker (bogie pivot → front axle), whose pivot is the body's.

SideKinematics::SideKinematics(const RoverGeometry& g) {
  const double r = g.wheel_radius_m;
  rear_x_ = g.rear_x_m;
  const double bx = g.middle_x_m - g.rear_x_m;  // rear → middle axle, nominally level
  bogie_len_ = bx;
  bogie_sin0_ = 0.0;
  bogie_cos0_ = 1.0;
  rb_dx_ = g.bogie_pivot_x_m - g.rear_x_m;  // rear axle → bogie pivot
  rb_dz_ = g.bogie_pivot_z_m - r;
  const double fx = g.front_x_m - g.bogie_pivot_x_m, fz = r - g.bogie_pivot_z_m;
  rocker_len_ = std::sqrt(fx * fx + fz * fz);  // bogie pivot → front axle
  rocker_sin0_ = fz / rocker_len_;
  rocker_cos0_ = fx / rocker_len_;
  bp_dx_ = g.rocker_pivot_x_m - g.bogie_pivot_x_m;  // bogie pivot → rocker pivot
  bp_dz_ = g.rocker_pivot_z_m - g.bogie_pivot_z_m;
}

SideState SideKinematics::solve(double zf, double zm, double zr) const {
  SideState s;
  const double qb = (zm - zr) / bogie_len_;
  if (!(std::fabs(qb) <= 1.0)) return s;
  const double cb = std::sqrt(1.0 - qb * qb);
  // Rotation of the bogie from nominal: angle difference of (asin qb) and the nominal base angle.
  const double sbog = qb * bogie_cos0_ - cb * bogie_sin0_;
  const double cbog = cb * bogie_cos0_ + qb * bogie_sin0_;
  const double bog_rad = fm::asin(qb);  // nominal base angle is 0 for a level bogie
  const double pivot_bz = zr + sbog * rb_dx_ + cbog * rb_dz_;
  const double pivot_bx = rear_x_ + cbog * rb_dx_ - sbog * rb_dz_;

  const double qr = (zf - pivot_bz) / rocker_len_;
  if (!(std::fabs(qr) <= 1.0)) return s;
  const double cr = std::sqrt(1.0 - qr * qr);
  const double srock = qr * rocker_cos0_ - cr * rocker_sin0_;
  const double crock = cr * rocker_cos0_ + qr * rocker_sin0_;
  const double rock_rad = fm::atan2(srock, crock);

  s.valid = true;
  s.rocker_rad = rock_rad;
  s.bogie_rad = bog_rad - rock_rad;
  s.sin_rocker = srock;
  s.cos_rocker = crock;
  s.pivot_z_m = pivot_bz + srock * bp_dx_ + crock * bp_dz_;
  s.pivot_x_m = pivot_bx + crock * bp_dx_ - srock * bp_dz_;
  return s;
}

// ---- Map queries -----------------------------------------------------------------------------

BoxHeights box_heights(const Heightmap& map, double cx, double cy, double c, double s,
                       const BoxShape& shape) {
  // A cell (an axis-aligned square of side h) overlaps the oriented box iff the two overlap on
  // the box's axes (cell half-projection 0.5h(|c|+|s|)) and on the world axes (the AABB loop).
  // The inner box takes only cells lying wholly inside it, the others any overlapping cell.
  const double h = map.cell_m();
  const double grow = 0.5 * h * (std::fabs(c) + std::fabs(s));
  const double hx = shape.half_x + grow, hy = shape.half_y + grow;
  const double fx = shape.foot_half_x + grow, fy = shape.foot_half_y + grow;
  const double ix_in = shape.inner_half_x - grow, iy_in = shape.inner_half_y - grow;
  const double ex = std::fabs(c) * shape.half_x + std::fabs(s) * shape.half_y;
  const double ey = std::fabs(s) * shape.half_x + std::fabs(c) * shape.half_y;
  const int x0 = map.index_x(cx - ex), x1 = map.index_x(cx + ex);
  const int y0 = map.index_y(cy - ey), y1 = map.index_y(cy + ey);
  const float inf = std::numeric_limits<float>::infinity();
  BoxHeights b{inf, -inf, inf, -inf, -inf, 0, 0};
  const int n = map.size();
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = map.cell_y(iy) - cy;
    const bool row_inside = iy >= 0 && iy < n;
    const float* row = map.data() + (row_inside ? iy * n : 0);
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = map.cell_x(ix) - cx;
      const double lx = std::fabs(c * dx + s * dy), ly = std::fabs(c * dy - s * dx);
      if (lx > hx || ly > hy) continue;
      ++b.total;
      if (!row_inside || ix < 0 || ix >= n) continue;
      const float z = row[ix];
      if (z != z) continue;  // unknown
      ++b.known;
      b.lo = lesser(b.lo, z);
      b.hi = greater(b.hi, z);
      if (lx <= fx && ly <= fy) {
        b.foot_lo = lesser(b.foot_lo, z);
        b.foot_hi = greater(b.foot_hi, z);
      }
      if (lx <= ix_in && ly <= iy_in) b.inner_hi = greater(b.inner_hi, z);
    }
  }
  return b;
}

// ---- ACE -------------------------------------------------------------------------------------

Ace::Ace(const AceParams& params, const RoverGeometry& rover)
    : p_(params), g_(rover), side_(rover) {
  wheel_x_[0] = rover.front_x_m;
  wheel_x_[1] = rover.middle_x_m;
  wheel_x_[2] = rover.rear_x_m;
  wheel_y_[0] = rover.front_rear_y_m;
  wheel_y_[1] = rover.middle_y_m;
  wheel_y_[2] = rover.front_rear_y_m;
  patch_nu_ = static_cast<int>(std::ceil(rover.belly_length_m / params.belly_patch_m - 1e-9));
  patch_nv_ = static_cast<int>(std::ceil(rover.belly_width_m / params.belly_patch_m - 1e-9));
  if (patch_nu_ > kMaxPatches) patch_nu_ = kMaxPatches;
  if (patch_nv_ > kMaxPatches) patch_nv_ = kMaxPatches;
  const double u0 = rover.belly_center_x_m - 0.5 * rover.belly_length_m;
  const double v0 = -0.5 * rover.belly_width_m;
  for (int i = 0; i <= patch_nu_; ++i) patch_u_[i] = u0 + rover.belly_length_m * i / patch_nu_;
  for (int j = 0; j <= patch_nv_; ++j) patch_v_[j] = v0 + rover.belly_width_m * j / patch_nv_;
  pan_depth_m_ = rover.rocker_pivot_z_m - rover.belly_clearance_m;
  track_m_ = 2.0 * (2.0 * rover.front_rear_y_m + rover.middle_y_m) / 3.0;
}

// One pass over the cells under the pan: each cell raises the maximum of every patch it overlaps
// (a cell's half-projection on the rover axes is 0.5h(|c|+|s|)). Unknown cells count against
// max_unknown_fraction; patches with no known cell stay at -inf and cannot limit clearance.
bool Ace::belly_patches(const Heightmap& map, const Pose2& pose, double c, double s,
                        float* patch_h) const {
  const int nu = patch_nu_, nv = patch_nv_;
  for (int k = 0; k < nu * nv; ++k) patch_h[k] = -std::numeric_limits<float>::infinity();
  const double h = map.cell_m(), grow = 0.5 * h * (std::fabs(c) + std::fabs(s));
  const double u0 = patch_u_[0], v0 = patch_v_[0];
  const double du = patch_u_[1] - patch_u_[0], dv = patch_v_[1] - patch_v_[0];
  const double uc = 0.5 * (patch_u_[0] + patch_u_[nu]), vc = 0.5 * (patch_v_[0] + patch_v_[nv]);
  const double hu = 0.5 * (patch_u_[nu] - patch_u_[0]), hv = 0.5 * (patch_v_[nv] - patch_v_[0]);
  const double cx = pose.x + c * uc - s * vc, cy = pose.y + s * uc + c * vc;
  const double ex = std::fabs(c) * hu + std::fabs(s) * hv,
               ey = std::fabs(s) * hu + std::fabs(c) * hv;
  const int x0 = map.index_x(cx - ex), x1 = map.index_x(cx + ex);
  const int y0 = map.index_y(cy - ey), y1 = map.index_y(cy + ey);
  const int n = map.size();
  int total = 0, known = 0;
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = map.cell_y(iy) - pose.y;
    const bool row_inside = iy >= 0 && iy < n;
    const float* row = map.data() + (row_inside ? iy * n : 0);
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = map.cell_x(ix) - pose.x;
      const double u = c * dx + s * dy, v = c * dy - s * dx;  // rover frame
      if (std::fabs(u - uc) > hu + grow || std::fabs(v - vc) > hv + grow) continue;
      ++total;
      if (!row_inside || ix < 0 || ix >= n) continue;
      const float z = row[ix];
      if (z != z) continue;
      ++known;
      const int i0 = greater(0, static_cast<int>(std::floor((u - grow - u0) / du)));
      const int i1 = lesser(nu - 1, static_cast<int>(std::floor((u + grow - u0) / du)));
      const int j0 = greater(0, static_cast<int>(std::floor((v - grow - v0) / dv)));
      const int j1 = lesser(nv - 1, static_cast<int>(std::floor((v + grow - v0) / dv)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) patch_h[i + j * nu] = greater(patch_h[i + j * nu], z);
    }
  }
  return known > 0 && total - known <= p_.max_unknown_fraction * total;
}

AceResult Ace::evaluate(const Heightmap& map, const Pose2& pose) const {
  AceResult r;
  double s, c;
  fm::sincos(pose.heading, &s, &c);
  const double rad = g_.wheel_radius_m, m = p_.perception_margin_m;

  // 1-2. Wheel boxes → axle height intervals [lo, hi] per wheel (index: side*3 + wheel).
  double lo[6], hi[6];
  const double half_w = 0.5 * g_.wheel_width_m;
  const BoxShape wheel{rad + p_.box_margin_x_m, half_w + p_.box_margin_y_m, rad, half_w,
                       rad - p_.box_margin_x_m, half_w - p_.box_margin_y_m};
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;  // 0 = left (+y), 1 = right
    for (int w = 0; w < 3; ++w) {
      const double lx = wheel_x_[w], ly = sign * wheel_y_[w];
      const BoxHeights b =
          box_heights(map, pose.x + c * lx - s * ly, pose.y + s * lx + c * ly, c, s, wheel);
      if (b.known == 0 || b.total - b.known > p_.max_unknown_fraction * b.total)
        return infeasible(r, AceVerdict::kUnknownTerrain);
      const float rest_lo = greater(b.lo, b.inner_hi);
      lo[side * 3 + w] = rest_lo - m + rad;
      hi[side * 3 + w] = b.hi + m + rad;
      // The wheel may stand anywhere in its box, so the drop it could meet is the box's range
      // (the nominal footprint alone missed drops the settled rover met: tests/property).
      r.wheel_drop_max_m = greater(r.wheel_drop_max_m, double(b.hi) - b.lo + 2.0 * m);
    }
  }
  if (r.wheel_drop_max_m > p_.max_wheel_drop_m) return infeasible(r, AceVerdict::kWheelDrop);

  // 3. The 8 corner states of each side.
  SideState st[2][8];
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 8; ++k) {
      const double* L = lo + side * 3;
      const double* H = hi + side * 3;
      st[side][k] = side_.solve(k & 1 ? H[0] : L[0], k & 2 ? H[1] : L[1], k & 4 ? H[2] : L[2]);
      if (!st[side][k].valid) return infeasible(r, AceVerdict::kGeometry);
      r.bogie_max_deg = std::fmax(r.bogie_max_deg, std::fabs(fm::rad2deg(st[side][k].bogie_rad)));
    }
  }

  // 5 (setup). Highest ground (+ margin) in each patch under the pan.
  float patch_h[kMaxPatches * kMaxPatches];
  if (!belly_patches(map, pose, c, s, patch_h)) return infeasible(r, AceVerdict::kUnknownTerrain);
  for (int k = 0; k < patch_nu_ * patch_nv_; ++k) patch_h[k] += static_cast<float>(m);

  // 4-5. The 64 joint combinations.
  // Each side's pivot height comes from its own wheels' plane, so the pivots' height difference
  // spans the wheel track: roll = atan(Δz / track).
  const double track = track_m_, track2 = track_m_ * track_m_;
  double max_sin_roll = 0, max_sin_pitch = 0, max_diff = 0, min_clear = kInf;
  for (int a = 0; a < 8; ++a) {
    const SideState& L = st[0][a];
    for (int b = 0; b < 8; ++b) {
      const SideState& R = st[1][b];
      const double dz = L.pivot_z_m - R.pivot_z_m;  // left up = positive roll
      const double hyp = std::sqrt(dz * dz + track2);
      const double sr = dz / hyp, cr = track / hyp;
      // Body pitch is the mean rocker rotation: the bisector of the two rocker directions.
      const double X = L.cos_rocker + R.cos_rocker, Y = L.sin_rocker + R.sin_rocker;
      const double nrm = std::sqrt(X * X + Y * Y);
      const double sp = Y / nrm, cp = X / nrm;
      max_sin_roll = greater(max_sin_roll, std::fabs(sr));
      max_sin_pitch = greater(max_sin_pitch, std::fabs(sp));
      max_diff = greater(max_diff, 0.5 * std::fabs(L.rocker_rad - R.rocker_rad));
      // Pan bottom height at rover-frame (u, v): oz − d·cp·cr + (u − ox)·sp + v·sr·cp.
      const double ox = 0.5 * (L.pivot_x_m + R.pivot_x_m);
      const double base = 0.5 * (L.pivot_z_m + R.pivot_z_m) - pan_depth_m_ * cp * cr - ox * sp;
      const double sv = sr * cp;
      double col_low[kMaxPatches], row_low[kMaxPatches];
      for (int i = 0; i < patch_nu_; ++i)
        col_low[i] = lesser(patch_u_[i] * sp, patch_u_[i + 1] * sp);
      for (int j = 0; j < patch_nv_; ++j)
        row_low[j] = lesser(patch_v_[j] * sv, patch_v_[j + 1] * sv);
      for (int j = 0; j < patch_nv_; ++j)
        for (int i = 0; i < patch_nu_; ++i)
          min_clear =
              lesser(min_clear, base + col_low[i] + row_low[j] - patch_h[i + j * patch_nu_]);
    }
  }
  r.roll_max_deg = fm::rad2deg(fm::asin(max_sin_roll));
  r.pitch_max_deg = fm::rad2deg(fm::asin(max_sin_pitch));
  r.rocker_max_deg = fm::rad2deg(max_diff);
  r.tilt_max_deg =
      fm::rad2deg(fm::acos(std::sqrt(1.0 - sq(max_sin_roll)) * std::sqrt(1.0 - sq(max_sin_pitch))));
  r.clearance_min_m = min_clear;
  if (r.tilt_max_deg > p_.max_tilt_deg) return infeasible(r, AceVerdict::kTilt);
  if (r.rocker_max_deg > p_.max_rocker_deg) return infeasible(r, AceVerdict::kRocker);
  if (r.bogie_max_deg > p_.max_bogie_deg) return infeasible(r, AceVerdict::kBogie);
  if (!(r.clearance_min_m >= p_.min_clearance_m)) return infeasible(r, AceVerdict::kClearance);

  // 6. Cost from proximity to the limits.
  const double susp =
      std::fmax(r.rocker_max_deg / p_.max_rocker_deg, r.bogie_max_deg / p_.max_bogie_deg);
  r.cost = p_.tilt_weight_s * sq(r.tilt_max_deg / p_.max_tilt_deg) +
           p_.clearance_weight_s * sq(p_.min_clearance_m / r.clearance_min_m) +
           p_.suspension_weight_s * sq(susp) +
           p_.drop_weight_s * sq(r.wheel_drop_max_m / p_.max_wheel_drop_m);
  return r;
}

}  // namespace rp::flight
