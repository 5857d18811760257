#include "flight/ace/ace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on the body origin's shift along the plane [m]: lets a nearly level plane pass the
// shift check without a vanishing allowance (the boxes and the pan are grown by it too).
constexpr double kShiftSlack = 0.005;

double sq(double x) {
  return x * x;
}

AceResult infeasible(AceResult r, AceVerdict why) {
  r.verdict = why;
  r.cost = kInf;
  return r;
}

bool decide(AceResult& r, AceVerdict why) {
  r = infeasible(r, why);
  return true;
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

BogieState SideKinematics::bogie(double zm, double zr) const {
  BogieState b;
  const double qb = (zm - zr) / bogie_len_;
  if (!(std::fabs(qb) <= 1.0)) return b;
  const double cb = std::sqrt(1.0 - qb * qb);
  // Rotation of the bogie from nominal: angle difference of (asin qb) and the nominal base angle.
  const double sbog = qb * bogie_cos0_ - cb * bogie_sin0_;
  const double cbog = cb * bogie_cos0_ + qb * bogie_sin0_;
  b.valid = true;
  b.rad = fm::asin(qb);  // nominal base angle is 0 for a level bogie
  b.pivot_z_m = zr + sbog * rb_dx_ + cbog * rb_dz_;
  b.pivot_x_m = rear_x_ + cbog * rb_dx_ - sbog * rb_dz_;
  return b;
}

SideState SideKinematics::rocker(const BogieState& b, double zf) const {
  SideState s;
  if (!b.valid) return s;
  const double qr = (zf - b.pivot_z_m) / rocker_len_;
  if (!(std::fabs(qr) <= 1.0)) return s;
  const double cr = std::sqrt(1.0 - qr * qr);
  const double srock = qr * rocker_cos0_ - cr * rocker_sin0_;
  const double crock = cr * rocker_cos0_ + qr * rocker_sin0_;
  const double rock_rad = fm::atan2(srock, crock);

  s.valid = true;
  s.rocker_rad = rock_rad;
  s.bogie_rad = b.rad - rock_rad;
  s.sin_rocker = srock;
  s.cos_rocker = crock;
  s.pivot_z_m = b.pivot_z_m + srock * bp_dx_ + crock * bp_dz_;
  s.pivot_x_m = b.pivot_x_m + crock * bp_dx_ - srock * bp_dz_;
  return s;
}

SideState SideKinematics::solve(double zf, double zm, double zr) const {
  return rocker(bogie(zm, zr), zf);
}

// ---- The plane frame -------------------------------------------------------------------------

PlaneFrame::PlaneFrame(const TerrainPlane& plane, const Pose2& pose) {
  double s, c;
  fm::sincos(pose.heading, &s, &c);
  const double gx = plane.slope_x, gy = plane.slope_y;
  const double along = gx * c + gy * s;  // the plane's slope along the heading
  const double kx = 1.0 / std::sqrt(1.0 + along * along);
  const double kn = 1.0 / std::sqrt(1.0 + gx * gx + gy * gy);
  ex[0] = c * kx, ex[1] = s * kx, ex[2] = along * kx;
  n[0] = -gx * kn, n[1] = -gy * kn, n[2] = kn;
  ey[0] = n[1] * ex[2] - n[2] * ex[1];  // ey = n x ex
  ey[1] = n[2] * ex[0] - n[0] * ex[2];
  ey[2] = n[0] * ex[1] - n[1] * ex[0];
  ox = pose.x, oy = pose.y, oz = plane.z_m;
}

// ---- Articulation range → wheel travel -------------------------------------------------------
// Each axle's position in the plane frame for a rocker rotation, a bogie rotation (relative to the
// rocker) and a body attitude off the plane, the body origin on the plane. The function is smooth
// in its four angles; its extremes over the box of angles are found by sampling it on a grid and
// adding kGridSlack (above the curvature bound for the lever arms and grid steps involved,
// l * (step)^2 / 8 < 1 mm, and the model's own error).

namespace {

struct AxleXYZ {
  double x, y, z;
};

// Rotation about the y axis by a (positive: front end down), in the x-z plane.
void rotate_y(double a, double* x, double* z) {
  double s, c;
  fm::sincos(a, &s, &c);
  const double x1 = c * *x + s * *z, z1 = -s * *x + c * *z;
  *x = x1, *z = z1;
}

// Axles of the left side (front, middle, rear), off the plane, for the body pitched by p, the
// rocker rotated by d and the bogie by b (rotations off the plane, not joint angles).
void side_axles(const RoverGeometry& g, double p, double d, double b, AxleXYZ out[3]) {
  const double r = g.wheel_radius_m;
  double px = g.rocker_pivot_x_m, pz = g.rocker_pivot_z_m;
  rotate_y(p, &px, &pz);  // the pivot is a body point
  double fx = g.front_x_m - g.rocker_pivot_x_m, fz = r - g.rocker_pivot_z_m;
  rotate_y(d, &fx, &fz);
  double bx = g.bogie_pivot_x_m - g.rocker_pivot_x_m, bz = g.bogie_pivot_z_m - g.rocker_pivot_z_m;
  rotate_y(d, &bx, &bz);
  double mx = g.middle_x_m - g.bogie_pivot_x_m, mz = r - g.bogie_pivot_z_m;
  double rx = g.rear_x_m - g.bogie_pivot_x_m, rz = r - g.bogie_pivot_z_m;
  rotate_y(b, &mx, &mz);
  rotate_y(b, &rx, &rz);
  out[0] = {px + fx, g.front_rear_y_m, pz + fz};
  out[1] = {px + bx + mx, g.middle_y_m, pz + bz + mz};
  out[2] = {px + bx + rx, g.front_rear_y_m, pz + bz + rz};
}

// The body rolled by q (off the plane) about its origin; pitch is in side_axles.
AxleXYZ rolled(AxleXYZ a, double q) {
  double s, c;
  fm::sincos(q, &s, &c);
  return {a.x, c * a.y - s * a.z, s * a.y + c * a.z};
}

// [m] What the grid can miss (< 1 mm) and what the planar side linkage modelled here misses of
// the real three-dimensional one (0.6 mm seen in the harsh audit, tests/property) [A].
constexpr double kGridSlack = 0.005;
constexpr int kGrid = 5;  // samples per angle, ends included

}  // namespace

WheelTravel wheel_travel(const RoverGeometry& g, double max_rocker, double max_bogie,
                         double max_roll) {
  WheelTravel t{};
  const double nominal_x[3] = {g.front_x_m, g.middle_x_m, g.rear_x_m};
  const double nominal_y[3] = {g.front_rear_y_m, g.middle_y_m, g.front_rear_y_m};
  auto at = [](int i, double range) { return range * (2.0 * i / (kGrid - 1) - 1.0); };
  // The body pitch is the mean of the two rockers' rotations (the differential): for this side's
  // rotation d, the other side's 2p − d must lie in the range too, so p in [(d − R)/2, (d + R)/2].
  for (int ir = 0; ir < kGrid; ++ir)
    for (int ip = 0; ip < kGrid; ++ip)
      for (int ib = 0; ib < kGrid; ++ib) {
        const double d = at(ir, max_rocker);
        const double p = 0.5 * d + 0.5 * at(ip, max_rocker);
        AxleXYZ ax[3];
        side_axles(g, p, d, at(ib, max_bogie), ax);
        for (int iq = 0; iq < kGrid; ++iq)
          for (int w = 0; w < 3; ++w) {
            const AxleXYZ a = rolled(ax[w], at(iq, max_roll));
            t.along_m[w] = greater(t.along_m[w], std::fabs(a.x - nominal_x[w]));
            t.across_m[w] = greater(t.across_m[w], std::fabs(a.y - nominal_y[w]));
          }
      }
  for (int w = 0; w < 3; ++w) t.along_m[w] += kGridSlack, t.across_m[w] += kGridSlack;
  t.max_rocker_rad = max_rocker;
  t.max_bogie_rad = max_bogie;
  t.lateral_tilt_rad = max_roll;
  fm::sincos(max_roll, &t.lateral_sin, &t.lateral_cos);
  return t;
}

// ---- Map queries -----------------------------------------------------------------------------

// The cells a scan visits: map columns [x0, x1] × rows [y0, y1], of them those whose place in the
// plane frame lies within |u − uc| <= hu and |v − vc| <= hv.
struct ScanWindow {
  int x0, x1, y0, y1;     // map cells
  double uc, hu, vc, hv;  // the plane-frame rectangle of the cells visited
};

namespace {

constexpr int kChunk = 64;  // columns per pass of a scan: the column terms live on the stack

// The heights of map row iy, columns [c0, c1] (at most kChunk): the map's own row where it holds
// them all, else copied into `buf` with unknown cells off the map.
const float* row_heights(const Heightmap& map, int iy, int c0, int c1, float* buf) {
  const int n = map.size();
  const bool row_inside = iy >= 0 && iy < n;
  if (row_inside && c0 >= 0 && c1 < n) return map.data() + iy * n + c0;
  for (int ix = c0; ix <= c1; ++ix)
    buf[ix - c0] = row_inside && ix >= 0 && ix < n ? map.data()[iy * n + ix] : Heightmap::unknown();
  return buf;
}

// Visits the cells of a window with their height z (NaN: unknown or off the map) and their place
// (u, v, w) in the plane frame relative to a plane point (px, py, pz). The place is the cell's
// offset from that point dotted with each axis, the same products summed in the same order as
// (dx, dy, dz) · axis, so the same bits, but each column's x terms and each row's y terms are
// computed once per scan instead of once per cell, and v and w only for the cells inside on u
// (the scans are most of ACE's cost, docs/performance.md).
template <class Visit>
void scan_plane(const Heightmap& map, const PlaneFrame& f, double px, double py, double pz,
                const ScanWindow& s, Visit&& visit) {
  double cu[kChunk], cv[kChunk], cw[kChunk];
  float zs[kChunk];
  for (int c0 = s.x0; c0 <= s.x1; c0 += kChunk) {
    const int c1 = lesser(s.x1, c0 + kChunk - 1);
    for (int ix = c0; ix <= c1; ++ix) {
      const double dx = map.cell_x(ix) - px;
      cu[ix - c0] = dx * f.ex[0], cv[ix - c0] = dx * f.ey[0], cw[ix - c0] = dx * f.n[0];
    }
    for (int iy = s.y0; iy <= s.y1; ++iy) {
      const double dy = map.cell_y(iy) - py;
      const double ru = dy * f.ex[1], rv = dy * f.ey[1], rw = dy * f.n[1];
      const float* z = row_heights(map, iy, c0, c1, zs);
      for (int k = 0; k <= c1 - c0; ++k) {
        const double dz = z[k] == z[k] ? double(z[k]) - pz : 0.0;  // unknown: placed on the plane
        const double u = cu[k] + ru + dz * f.ex[2];
        if (std::fabs(u - s.uc) > s.hu) continue;
        const double v = cv[k] + rv + dz * f.ey[2];
        if (std::fabs(v - s.vc) > s.hv) continue;
        visit(z[k], u, v, static_cast<float>(cw[k] + rw + dz * f.n[2]));
      }
    }
  }
}

// floor(a / d), the quotient rounded as a division rounds it, from a multiply by inv = 1 / d: the
// product lies within a few ulps of that quotient, so their floors can differ only next to an
// integer, where the division decides (divisions cost the belly's binning more than its loads).
int floor_quotient(double a, double d, double inv) {
  const double q = a * inv;
  const int k = floor_to_int(q);
  const double frac = q - k;
  if (frac > 1e-9 && frac < 1.0 - 1e-9) return k;
  return floor_to_int(a / d);
}

// i clamped to [0, n − 1].
int clamped(int i, int n) {
  return greater(0, lesser(n - 1, i));
}

}  // namespace

// Where ground cells fall among the belly's patches (nu × nv of du × dv, from (u0, v0)): a cell's
// span, half gu × gv along the plane axes, overlaps a range of patches, and the pan's possible
// movement (ku, kv whole patches) spreads it over more.
struct PatchBins {
  struct Span {
    int i0, i1, j0, j1;  // patches, inclusive
  };
  int nu, nv, ku, kv;
  double gu, gv, u0, v0, du, dv, inv_du, inv_dv;
  Span span(double u, double v) const;
  Span spread(Span s) const;
};

// The known ground under the pan's reach (Ace::belly_ground).
constexpr int kBellyCells = 1024;
struct BellyGround {
  struct Cell {
    double u, v;  // plane frame
    float w;      // off the plane
  };
  PatchBins bins;
  ScanWindow window;
  int total, known;  // cells scanned; known ones
  int kept;          // known ones in `cell` (all of them, unless more than kBellyCells)
  float top;         // the highest ground
  int top_patch;     // the first patch (index order) it can be under; −1: no known ground
  Cell cell[kBellyCells];
};

void box_heights(const Heightmap& map, const PlaneFrame& f, const BoxShape* shapes, int count,
                 double relief_m, BoxHeights* out) {
  const BoxShape& outer = shapes[count - 1];  // the boxes share their centre
  // The box's centre on the plane, world frame; cells are measured from it along the plane axes.
  const double px = f.ox + outer.u * f.ex[0] + outer.v * f.ey[0];
  const double py = f.oy + outer.u * f.ex[1] + outer.v * f.ey[1];
  const double pz = f.oz + outer.u * f.ex[2] + outer.v * f.ey[2];
  // A cell (a level square of side h) spans 0.5h(|a_x| + |a_y|) along a plane axis a: it
  // overlaps a box iff its span meets the box on both plane axes (the world axes are the scan).
  // An inner box takes only cells lying wholly inside it, the others any overlapping cell.
  const double h = map.cell_m();
  const double gu = 0.5 * h * (std::fabs(f.ex[0]) + std::fabs(f.ex[1]));
  const double gv = 0.5 * h * (std::fabs(f.ey[0]) + std::fabs(f.ey[1]));
  double hx[Ace::kTravelLevels], hy[Ace::kTravelLevels], ix_in[Ace::kTravelLevels],
      iy_in[Ace::kTravelLevels];
  // The sums live in a local array, not in `out`: stores through it could alias the map's
  // heights and would keep the compiler from holding them in registers across the scan.
  BoxHeights acc[Ace::kTravelLevels];
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < count; ++k) {
    hx[k] = shapes[k].half_x + gu, hy[k] = shapes[k].half_y + gv;
    ix_in[k] = shapes[k].inner_half_x - gu, iy_in[k] = shapes[k].inner_half_y - gv;
    acc[k] = BoxHeights{inf, -inf, -inf, 0, 0};
  }
  // The window holds the outer box grown by a cell's span, as the test below takes it (without
  // the span it missed cells at the box's edge). Ground w off the plane lies w·n away,
  // horizontally, from the plane point it is measured at.
  const int last = count - 1;
  const double ex =
      std::fabs(f.ex[0]) * hx[last] + std::fabs(f.ey[0]) * hy[last] + std::fabs(f.n[0]) * relief_m;
  const double ey =
      std::fabs(f.ex[1]) * hx[last] + std::fabs(f.ey[1]) * hy[last] + std::fabs(f.n[1]) * relief_m;
  const ScanWindow window{map.index_x(px - ex),
                          map.index_x(px + ex),
                          map.index_y(py - ey),
                          map.index_y(py + ey),
                          0.0,
                          hx[last],
                          0.0,
                          hy[last]};
  auto add = [](BoxHeights& b, float z, float w, bool inner) {
    ++b.total;
    if (z != z) return;
    ++b.known;
    b.lo = lesser(b.lo, w);
    b.hi = greater(b.hi, w);
    if (inner) b.inner_hi = greater(b.inner_hi, w);
  };
  scan_plane(map, f, px, py, pz, window, [&](float z, double u, double v, float w) {
    const double lu = std::fabs(u), lv = std::fabs(v);
    add(acc[last], z, w, lu <= ix_in[last] && lv <= iy_in[last]);
    // The boxes nest: a cell outside one is outside every narrower one.
    for (int k = last - 1; k >= 0 && lu <= hx[k] && lv <= hy[k]; --k)
      add(acc[k], z, w, lu <= ix_in[k] && lv <= iy_in[k]);
  });
  for (int k = 0; k < count; ++k) out[k] = acc[k];
}

// ---- ACE -------------------------------------------------------------------------------------

Ace::Ace(const AceParams& params, const RoverGeometry& rover)
    : p_(params), g_(rover), side_(rover), travel_{} {
  for (int k = 0; k < kTravelLevels; ++k) {
    const double scale = double(k + 1) / kTravelLevels;
    travel_[k] = wheel_travel(rover, scale * fm::deg2rad(params.box_rocker_deg),
                              scale * fm::deg2rad(params.box_bogie_deg),
                              scale * fm::deg2rad(params.box_roll_deg));
  }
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

namespace {

// out = the maximum of `in` over ±k neighbours along one axis of a grid: `lines` lines of `n`
// cells (n <= kMaxBellyPatches), cell i of line l at l·line_step + i·stride. The line, padded by k
// cells of −inf on each side, is cut into blocks of the window's width w = 2k + 1; a window spans
// the end of one block and the start of the next, so its maximum is the first's suffix maximum
// and the second's prefix maximum (van Herk, Gil and Werman): three comparisons a cell for any k.
void running_max(const float* in, float* out, int n, int stride, int lines, int line_step, int k) {
  const float lowest = -std::numeric_limits<float>::infinity();
  k = lesser(k, n - 1);  // a wider window sees the whole line either way
  const int w = 2 * k + 1;
  const int len = (n + 2 * k + w - 1) / w * w;  // whole blocks
  float pad[4 * kMaxBellyPatches], prefix[4 * kMaxBellyPatches], suffix[4 * kMaxBellyPatches];
  for (int q = 0; q < len; ++q) pad[q] = lowest;
  for (int l = 0; l < lines; ++l) {
    for (int i = 0; i < n; ++i) pad[k + i] = in[l * line_step + i * stride];
    for (int b = 0; b < len; b += w) {
      prefix[b] = pad[b];
      for (int q = b + 1; q < b + w; ++q) prefix[q] = greater(prefix[q - 1], pad[q]);
      suffix[b + w - 1] = pad[b + w - 1];
      for (int q = b + w - 2; q >= b; --q) suffix[q] = greater(suffix[q + 1], pad[q]);
    }
    for (int i = 0; i < n; ++i)
      out[l * line_step + i * stride] = greater(suffix[i], prefix[i + w - 1]);
  }
}

}  // namespace

// The ground the pan can reach: every cell whose span (a level square, seen along the plane axes)
// can lie under some patch once the pan moves by (grow_u, grow_v), counted against
// max_unknown_fraction; the known ones are kept (up to kBellyCells) with their height off the
// plane, and the highest is placed among the patches at once (BellyGround).
bool Ace::belly_ground(const Heightmap& map, const PlaneFrame& f, double grow_u, double grow_v,
                       BellyGround* g) const {
  const double h = map.cell_m();
  PatchBins& bins = g->bins;
  bins.gu = 0.5 * h * (std::fabs(f.ex[0]) + std::fabs(f.ex[1]));
  bins.gv = 0.5 * h * (std::fabs(f.ey[0]) + std::fabs(f.ey[1]));
  bins.nu = patch_nu_, bins.nv = patch_nv_;
  bins.u0 = patch_u_[0], bins.v0 = patch_v_[0];
  bins.du = patch_u_[1] - patch_u_[0], bins.dv = patch_v_[1] - patch_v_[0];
  bins.inv_du = 1.0 / bins.du, bins.inv_dv = 1.0 / bins.dv;
  bins.ku = static_cast<int>(std::ceil(grow_u / bins.du));
  bins.kv = static_cast<int>(std::ceil(grow_v / bins.dv));
  const int nu = patch_nu_, nv = patch_nv_;
  const double uc = 0.5 * (patch_u_[0] + patch_u_[nu]), vc = 0.5 * (patch_v_[0] + patch_v_[nv]);
  // Grown by a cell's span, as the test takes it (the window missed cells at the edge without it).
  const double hu = 0.5 * (patch_u_[nu] - patch_u_[0]) + grow_u + bins.gu;
  const double hv = 0.5 * (patch_v_[nv] - patch_v_[0]) + grow_v + bins.gv;
  const double cx = f.ox + uc * f.ex[0] + vc * f.ey[0], cy = f.oy + uc * f.ex[1] + vc * f.ey[1];
  const double ex =
      std::fabs(f.ex[0]) * hu + std::fabs(f.ey[0]) * hv + std::fabs(f.n[0]) * p_.max_relief_m;
  const double ey =
      std::fabs(f.ex[1]) * hu + std::fabs(f.ey[1]) * hv + std::fabs(f.n[1]) * p_.max_relief_m;
  const ScanWindow window{map.index_x(cx - ex),
                          map.index_x(cx + ex),
                          map.index_y(cy - ey),
                          map.index_y(cy + ey),
                          uc,
                          hu,
                          vc,
                          hv};
  g->window = window;
  // Counts and the highest ground live in locals while scanning: stores through `g` could alias
  // the map's heights and would keep the compiler from holding them in registers.
  int total = 0, known = 0, kept = 0, top_patch = -1;
  float top = -std::numeric_limits<float>::infinity();
  BellyGround::Cell* cells = g->cell;
  scan_plane(map, f, f.ox, f.oy, f.oz, window, [&](float z, double u, double v, float w) {
    ++total;
    if (z != z) return;
    ++known;
    if (kept < kBellyCells) cells[kept++] = {u, v, w};

    if (w < top) return;
    // The first patch (in index order) the highest ground reaches.
    const PatchBins::Span sp = bins.spread(bins.span(u, v));
    const int first = sp.i0 + sp.j0 * nu;
    if (w > top || first < top_patch) top_patch = first;
    top = w;
  });
  g->total = total, g->known = known, g->kept = kept;
  g->top = top, g->top_patch = top_patch;
  return g->known > 0 && g->total - g->known <= p_.max_unknown_fraction * g->total;
}

// The patches a cell's span overlaps, edge-clamped: ground beyond the pan's nominal edge (up to
// the growth) goes to the edge patch, from which the pan's movement spreads it.
PatchBins::Span PatchBins::span(double u, double v) const {
  return {clamped(floor_quotient(u - gu - u0, du, inv_du), nu),
          clamped(floor_quotient(u + gu - u0, du, inv_du), nu),
          clamped(floor_quotient(v - gv - v0, dv, inv_dv), nv),
          clamped(floor_quotient(v + gv - v0, dv, inv_dv), nv)};
}

// The patches a cell can be under once the pan moves: its span grown by (ku, kv) patches.
PatchBins::Span PatchBins::spread(Span s) const {
  return {greater(0, s.i0 - ku), lesser(nu - 1, s.i1 + ku), greater(0, s.j0 - kv),
          lesser(nv - 1, s.j1 + kv)};
}

namespace {

// The 8 corner states of one side from its axle-height intervals; false if a link cannot reach.
bool corner_states(const SideKinematics& side, const double* lo, const double* hi,
                   SideState st[8]) {
  BogieState bogie[4];  // the bogie sees only the middle and rear axles: 4 of the 8 corners
  for (int k = 0; k < 4; ++k) bogie[k] = side.bogie(k & 1 ? hi[1] : lo[1], k & 2 ? hi[2] : lo[2]);
  for (int k = 0; k < 8; ++k) {
    st[k] = side.rocker(bogie[k >> 1], k & 1 ? hi[0] : lo[0]);
    if (!st[k].valid) return false;
  }
  return true;
}

// A body attitude off the plane and the pan's placement for one joint left/right combination.
struct Combination {
  double sin_roll, cos_roll, sin_pitch, cos_pitch;
  double pan_base;  // pan bottom height at u = 0, v = 0 (plane frame)
  double origin_w;  // body origin off the plane
};

Combination combine(const SideState& L, const SideState& R, double track, double pan_depth,
                    double origin_depth) {
  Combination k;
  // Each side's pivot height comes from its own wheels, so the pivots' height difference spans
  // the wheel track: roll = atan(dz / track).
  const double dz = L.pivot_z_m - R.pivot_z_m;  // left up = positive roll
  const double hyp = std::sqrt(dz * dz + track * track);
  k.sin_roll = dz / hyp, k.cos_roll = track / hyp;
  // Body pitch is the mean rocker rotation: the bisector of the two rocker directions.
  const double X = L.cos_rocker + R.cos_rocker, Y = L.sin_rocker + R.sin_rocker;
  const double nrm = std::sqrt(X * X + Y * Y);
  k.sin_pitch = Y / nrm, k.cos_pitch = X / nrm;
  // A body point d below the pivot axis and at x = 0: mean pivot − d·cp·cr − ox·sp.
  const double ox = 0.5 * (L.pivot_x_m + R.pivot_x_m);
  const double mid = 0.5 * (L.pivot_z_m + R.pivot_z_m) - ox * k.sin_pitch;
  k.pan_base = mid - pan_depth * k.cos_pitch * k.cos_roll;
  k.origin_w = mid - origin_depth * k.cos_pitch * k.cos_roll;
  return k;
}

// The height of every patch higher than `cut` (lower ones may read lower, down to −inf): the
// maximum over the cells above the cut whose spread reaches it. A few cells are spread one by one;
// many are binned by their spans and spread by a separable running maximum.
void patches_above(const BellyGround& g, const Heightmap& map, const PlaneFrame& f, double cut,
                   float* patch_h) {
  const PatchBins& b = g.bins;
  const int count = b.nu * b.nv;
  const float lowest = -std::numeric_limits<float>::infinity();
  for (int p = 0; p < count; ++p) patch_h[p] = lowest;
  int high = 0;
  for (int c = 0; c < g.kept; ++c) high += g.cell[c].w > cut;
  const int area = (2 * b.ku + 2) * (2 * b.kv + 2);  // patches a cell's spread covers, about
  const bool one_by_one = g.kept == g.known && high * area < 4 * count;
  float raw[kMaxBellyPatches * kMaxBellyPatches];
  float* bin = one_by_one ? patch_h : raw;
  if (!one_by_one)
    for (int p = 0; p < count; ++p) raw[p] = lowest;
  auto add = [&](double u, double v, float w) {
    if (!(w > cut)) return;
    PatchBins::Span s = b.span(u, v);
    if (one_by_one) s = b.spread(s);
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i) bin[i + j * b.nu] = greater(bin[i + j * b.nu], w);
  };
  if (g.kept == g.known) {
    for (int c = 0; c < g.kept; ++c) add(g.cell[c].u, g.cell[c].v, g.cell[c].w);
  } else {  // too many to keep: scan again
    scan_plane(map, f, f.ox, f.oy, f.oz, g.window, [&](float z, double u, double v, float w) {
      if (z == z) add(u, v, w);
    });
  }
  if (one_by_one) return;
  // Spread along u, then along v (a rectangular running maximum is separable).
  float along[kMaxBellyPatches * kMaxBellyPatches];
  running_max(raw, along, b.nu, 1, b.nv, b.nu, b.ku);
  running_max(along, patch_h, b.nv, b.nu, b.nu, 1, b.kv);
}

// The lowest pan-to-ground distance over the 64 combinations and the patches. Pan bottom height
// at plane-frame (u, v): base + u·sp + v·sr·cp, taken at the patch corner where it is lowest.
// The tilt term of a combination lies within [lin_min, lin_max] over the pan, so a patch h lower
// than the best found so far can only win by the tilt term's spread. The highest patch gives every
// combination a clearance it reaches; their least bounds the answer, and only the patches high
// enough to beat it are built and searched, highest first, each combination stopping at the first
// that cannot do better (exact: the minimum is the same whatever the order or the pruning).
double min_clearance(const Combination* combo, const BellyGround& g, const Heightmap& map,
                     const PlaneFrame& f, const double* patch_u, const double* patch_v) {
  const int nu = g.bins.nu, nv = g.bins.nv;
  if (g.top_patch < 0) return kInf;
  auto at = [&](const Combination& k, int p, double h) {
    const double sp = k.sin_pitch, sv = k.sin_roll * k.cos_pitch;
    const int i = p % nu, j = p / nu;
    const double low =
        lesser(patch_u[i] * sp, patch_u[i + 1] * sp) + lesser(patch_v[j] * sv, patch_v[j + 1] * sv);
    return k.pan_base + low - h;
  };
  double lin_min[64], best = kInf, lowest_base = kInf;
  for (int c = 0; c < 64; ++c) {
    const Combination& k = combo[c];
    const double sp = k.sin_pitch, sv = k.sin_roll * k.cos_pitch;
    lin_min[c] =
        lesser(patch_u[0] * sp, patch_u[nu] * sp) + lesser(patch_v[0] * sv, patch_v[nv] * sv);
    best = lesser(best, at(k, g.top_patch, g.top));
    lowest_base = lesser(lowest_base, k.pan_base + lin_min[c]);
  }
  // A patch no higher than lowest_base − best is beaten by `best` in every combination (1 nm
  // below, so that rounding cannot drop a patch that would tie).
  const double cut = lowest_base - best - 1e-9;
  float patch_h[kMaxBellyPatches * kMaxBellyPatches];
  patches_above(g, map, f, cut, patch_h);
  int order[kMaxBellyPatches * kMaxBellyPatches], n = 0;
  for (int p = 0; p < nu * nv; ++p)
    if (patch_h[p] > cut) order[n++] = p;
  std::sort(order, order + n, [&](int a, int b) {
    return patch_h[a] > patch_h[b] || (patch_h[a] == patch_h[b] && a < b);
  });
  for (int c = 0; c < 64; ++c) {
    const Combination& k = combo[c];
    for (int q = 0; q < n; ++q) {
      if (k.pan_base + lin_min[c] - patch_h[order[q]] >= best) break;  // no lower patch can win
      best = lesser(best, at(k, order[q], patch_h[order[q]]));
    }
  }
  return best;
}
}  // namespace

// Planes tilted by 12° or more (n_z below cos 12°) scan three articulation ranges at once: on
// rough terrain at 12–21° of tilt, 72–81 % of poses needed the third range; below 12°, 0–16 % did
// (docs/performance.md, "ACE").
constexpr double kSteepCos = 0.9781476007338057;

AceResult Ace::evaluate(const Heightmap& map, const TerrainPlane& plane, const Pose2& pose) const {
  const PlaneFrame f(plane, pose);
  AceResult r;
  // Boxes of the narrowest articulation range first; a wider range only where the bounds the
  // narrower boxes give leave it (a verdict of infeasible is final at any range: wider boxes only
  // widen the bounds).
  // Ranges share scans: the first scan holds the narrowest two, or three on a plane tilted by
  // 12° or more, where most poses need the third (docs/performance.md, "ACE"); the second
  // the rest. A scan of nested boxes finds in each what a scan of its own would, so the grouping
  // changes the cost, not the bounds, for ground within max_relief_m of the plane
  // (host.Ace.BoxScansFindEveryCellWhoseSpanMeetsTheBox).
  BoxHeights boxes[kTravelLevels][6];
  const int first_scan = f.n[2] < kSteepCos ? 3 : 2;
  int scanned = 0;  // ranges whose boxes are filled
  for (int level = 0; level < kTravelLevels; ++level) {
    if (level == scanned) {
      const int count = level == 0 ? first_scan : kTravelLevels - level;
      for (int k = 0; k < 6; ++k) {
        BoxShape shapes[kTravelLevels];
        BoxHeights heights[kTravelLevels];
        for (int c = 0; c < count; ++c) shapes[c] = wheel_box(f, travel_[level + c], k / 3, k % 3);
        box_heights(map, f, shapes, count, p_.max_relief_m, heights);
        for (int c = 0; c < count; ++c) boxes[level + c][k] = heights[c];
      }
      scanned += count;
    }
    r = AceResult{};
    if (evaluate_at(map, f, travel_[level], boxes[level], r)) return r;
  }
  return infeasible(r, AceVerdict::kGeometry);  // beyond the widest range the boxes hold
}

// One evaluation with boxes sized for `travel`'s articulation range. False when the bounds leave
// that range (the boxes may then miss a wheel); true when `r` holds the verdict.
// A body origin Δ above the plane (vertically) sits Δ·(ex_z, ey_z) along the plane's axes from
// where it rests rigidly on the plane: the boxes allow for |Δ| up to max_origin_offset_m.
double Ace::shift_u(const PlaneFrame& f) const {
  return p_.max_origin_offset_m * std::fabs(f.ex[2]);
}
double Ace::shift_v(const PlaneFrame& f) const {
  return p_.max_origin_offset_m * std::fabs(f.ey[2]);
}

// Ground every possible footprint covers lies within rad·sin 45° of the axle along the heading.
constexpr double kInnerReach = 0.70710678118654752;

// The box of one wheel (side 0 = left, +v) for an articulation range: the footprint (±r along,
// ±(w/2 + r·sin φ) across for a wheel rolled by φ) grown by the axle's travel, the origin's shift
// and the execution margin.
BoxShape Ace::wheel_box(const PlaneFrame& f, const WheelTravel& travel, int side, int w) const {
  const double rad = g_.wheel_radius_m, half_w = 0.5 * g_.wheel_width_m;
  const double lat_s = travel.lateral_sin, lat_c = travel.lateral_cos;
  const double tu = travel.along_m[w] + shift_u(f) + p_.position_margin_m;
  const double tv = travel.across_m[w] + shift_v(f) + p_.position_margin_m;
  return {wheel_x_[w],
          (side == 0 ? 1.0 : -1.0) * wheel_y_[w],
          rad + tu,
          half_w + rad * lat_s + tv,
          rad * kInnerReach - tu,
          half_w * lat_c - tv};
}

bool Ace::evaluate_at(const Heightmap& map, const PlaneFrame& f, const WheelTravel& travel,
                      const BoxHeights* boxes, AceResult& r) const {
  const double rad = g_.wheel_radius_m, m = p_.perception_margin_m;
  const double half_w = 0.5 * g_.wheel_width_m;
  const double shift_u = Ace::shift_u(f), shift_v = Ace::shift_v(f);
  const double margin = p_.position_margin_m;
  const double lat_s = travel.lateral_sin, lat_c = travel.lateral_cos;
  // A wheel rolled by φ off the plane: its axle stands at most max(r, r·cosφ + w/2·sinφ) above a
  // contact point; ground every footprint covers lifts it by at least
  // rad·cos 45°·cosφ − w/2·sinφ.
  const double above_contact = greater(rad, rad * lat_c + half_w * lat_s);
  const double inner_lift = rad * kInnerReach * lat_c - half_w * lat_s;

  // 1-2. Wheel boxes → axle height intervals [lo, hi] per wheel (index: side*3 + wheel).
  double lo[6], hi[6];
  for (int k = 0; k < 6; ++k) {
    {
      const BoxHeights& b = boxes[k];
      if (b.known == 0 || b.total - b.known > p_.max_unknown_fraction * b.total)
        return decide(r, AceVerdict::kUnknownTerrain);
      const double rest_lo = greater(double(b.lo) + rad, double(b.inner_hi) + inner_lift);
      lo[k] = rest_lo - m;
      hi[k] = b.hi + above_contact + m;
      // The footprint may stand anywhere in the box, so the drop it could meet is the box's
      // range along the plane normal (docs/rover-model.md, "Wheel drop"; the largest range under
      // any footprint placement was measured and bought under 0.5 points, docs/validation.md).
      r.wheel_drop_max_m = greater(r.wheel_drop_max_m, double(b.hi) - b.lo + 2.0 * m);
    }
  }
  if (r.wheel_drop_max_m > p_.max_wheel_drop_m) return decide(r, AceVerdict::kWheelDrop);

  // 3. The 8 corner states of each side.
  SideState st[2][8];
  double max_rocker = 0, max_bogie = 0;  // rotations off the plane
  for (int side = 0; side < 2; ++side) {
    if (!corner_states(side_, lo + side * 3, hi + side * 3, st[side]))
      return decide(r, AceVerdict::kGeometry);
    for (int k = 0; k < 8; ++k) {
      const SideState& q = st[side][k];
      r.bogie_max_deg = std::fmax(r.bogie_max_deg, std::fabs(fm::rad2deg(q.bogie_rad)));
      max_rocker = greater(max_rocker, std::fabs(q.rocker_rad));
      max_bogie = greater(max_bogie, std::fabs(q.rocker_rad + q.bogie_rad));  // off the plane
    }
  }

  // 4. The 64 joint combinations: attitude off the plane, the pan, the body origin.
  Combination combo[64];
  double max_sin_roll = 0, max_sin_pitch = 0, max_diff = 0, max_origin = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) {
      const Combination k =
          combine(st[0][a], st[1][b], track_m_, pan_depth_m_, g_.rocker_pivot_z_m);
      combo[a * 8 + b] = k;
      max_sin_roll = greater(max_sin_roll, std::fabs(k.sin_roll));
      max_sin_pitch = greater(max_sin_pitch, std::fabs(k.sin_pitch));
      max_diff = greater(max_diff, 0.5 * std::fabs(st[0][a].rocker_rad - st[1][b].rocker_rad));
      max_origin = greater(max_origin, std::fabs(k.origin_w));
    }
  const double rel_roll = fm::asin(max_sin_roll), rel_pitch = fm::asin(max_sin_pitch);
  const double rel_tilt =
      fm::acos(std::sqrt(1.0 - sq(max_sin_roll)) * std::sqrt(1.0 - sq(max_sin_pitch)));
  const double plane_tilt = fm::acos(f.n[2]);
  r.relative_tilt_deg = fm::rad2deg(rel_tilt);
  r.plane_tilt_deg = fm::rad2deg(plane_tilt);
  r.roll_max_deg = fm::rad2deg(std::fabs(fm::asin(f.ey[2])) + rel_roll);
  r.pitch_max_deg = fm::rad2deg(std::fabs(fm::asin(f.ex[2])) + rel_pitch);
  r.tilt_max_deg = fm::rad2deg(plane_tilt + rel_tilt);
  r.rocker_max_deg = fm::rad2deg(max_diff);
  // The boxes hold the wheels only within the articulation range they were sized for.
  if (rel_roll > travel.lateral_tilt_rad || max_rocker > travel.max_rocker_rad ||
      max_bogie > travel.max_bogie_rad)
    return false;
  // The body origin's shift along a sloped plane, |Δ|·(ex_z, ey_z) with Δ = w / n_z, must stay
  // within what the boxes allow for.
  const double offset = max_origin / f.n[2];
  if (offset * std::fabs(f.ex[2]) > shift_u + kShiftSlack ||
      offset * std::fabs(f.ey[2]) > shift_v + kShiftSlack)
    return decide(r, AceVerdict::kGeometry);

  // 5. Highest ground (+ margin) in each patch under the pan. The pan moves, relative to where it
  // sits rigidly on the plane, with the body's attitude off the plane (a pan point at height zb
  // and distance l from the origin moves by at most l·(1 − cos a) + zb·sin a) and the origin's
  // shift.
  const double zb = g_.belly_clearance_m;
  const double lu = greater(std::fabs(patch_u_[0]), std::fabs(patch_u_[patch_nu_]));
  const double lv = 0.5 * g_.belly_width_m;
  const double cos_p = std::sqrt(1.0 - sq(max_sin_pitch)),
               cos_r = std::sqrt(1.0 - sq(max_sin_roll));
  const double grow_u = shift_u + kShiftSlack + margin + lu * (1.0 - cos_p) + zb * max_sin_pitch;
  const double grow_v = shift_v + kShiftSlack + margin + lv * (1.0 - cos_r) + zb * max_sin_roll;
  BellyGround ground;
  if (!belly_ground(map, f, grow_u, grow_v, &ground)) return decide(r, AceVerdict::kUnknownTerrain);
  r.clearance_min_m = min_clearance(combo, ground, map, f, patch_u_, patch_v_) - m;

  if (r.tilt_max_deg > p_.max_tilt_deg) return decide(r, AceVerdict::kTilt);
  if (r.rocker_max_deg > p_.max_rocker_deg) return decide(r, AceVerdict::kRocker);
  if (r.bogie_max_deg > p_.max_bogie_deg) return decide(r, AceVerdict::kBogie);
  if (!(r.clearance_min_m >= p_.min_clearance_m)) return decide(r, AceVerdict::kClearance);

  // 6. Cost from proximity to the limits.
  const double susp =
      std::fmax(r.rocker_max_deg / p_.max_rocker_deg, r.bogie_max_deg / p_.max_bogie_deg);
  r.cost = p_.tilt_weight_s * sq(r.tilt_max_deg / p_.max_tilt_deg) +
           p_.clearance_weight_s * sq(p_.min_clearance_m / r.clearance_min_m) +
           p_.suspension_weight_s * sq(susp) +
           p_.drop_weight_s * sq(r.wheel_drop_max_m / p_.max_wheel_drop_m);
  return true;
}

}  // namespace rp::flight
