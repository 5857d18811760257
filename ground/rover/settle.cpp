// Quasi-static settling: six wheel-terrain gap equations in six unknowns (body height, roll, pitch,
// rocker differential, two bogie angles), solved by KINSOL's Newton method (docs/rover-model.md).
#include "ground/rover/settle.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace rp::ground {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kUnknowns = 6;

Vector3d v(const Vec3& p) {
  return {p.x, p.y, p.z};
}
Vec3 v3(const Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

// Rotation about +y; positive takes +x toward -z (nose down, REP 103).
Matrix3d rot_y(double a) {
  Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}

Matrix3d body_rotation(double heading, double pitch, double roll) {
  return (Eigen::AngleAxisd(heading, Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Vector3d::UnitX()))
      .toRotationMatrix();
}

// Axle centre of one wheel in the body frame for the given suspension angles.
Vector3d axle_body(const RoverGeometry& g, int wheel, const SuspensionState& s) {
  const bool left = wheel < kRightFront;
  const double side = left ? 1.0 : -1.0;
  const double rocker = left ? s.rocker_diff_rad : -s.rocker_diff_rad;  // differential bar
  const double bogie = left ? s.bogie_left_rad : s.bogie_right_rad;
  const Vector3d pr(g.rocker_pivot_m.x, side * g.rocker_pivot_m.y, g.rocker_pivot_m.z);
  const Vector3d pb(g.bogie_pivot_m.x, side * g.bogie_pivot_m.y, g.bogie_pivot_m.z);
  const Vector3d a = v(g.axle_nominal_m(wheel));
  if (wheel % 3 == 0) return pr + rot_y(rocker) * (a - pr);
  return pr + rot_y(rocker) * ((pb - pr) + rot_y(bogie) * (a - pb));
}

SuspensionState from_vector(const double* u) {
  return {u[0], u[1], u[2], u[3], u[4], u[5]};
}

constexpr int kMaxSlices = 15;
constexpr int kMaxCandidates = 48;

// A local minimum of one slice's gap along its circle (a slice = a circle across the width).
struct SliceContact {
  double gap_m = std::numeric_limits<double>::infinity();
  double offset_m = 0;   // along the axle from the wheel's mid-plane
  double alpha_rad = 0;  // angle on the circle, body-relative, 0 = straight down in the wheel frame
};

// Every candidate contact of one wheel; the gap is the lowest. The others matter for the Jacobian
// where two contacts are nearly tied (two slices, or the ground and a rock under one slice).
struct WheelGap {
  double gap_m = std::numeric_limits<double>::infinity();
  int best = 0;
  int count = 0;
  std::array<SliceContact, kMaxCandidates> cand;

  void add(const SliceContact& c) {
    int at = count;
    if (count == kMaxCandidates) {  // full: replace the worst if this one is better
      at = 0;
      for (int i = 1; i < count; ++i) at = cand[i].gap_m > cand[at].gap_m ? i : at;
      if (cand[at].gap_m <= c.gap_m) return;
    } else {
      ++count;
    }
    cand[at] = c;
    if (c.gap_m < gap_m || best == at) {
      best = 0;
      for (int i = 1; i < count; ++i) best = cand[i].gap_m < cand[best].gap_m ? i : best;
      gap_m = cand[best].gap_m;
    }
  }
};

Vector3d circle_point(const Vector3d& axle, const Matrix3d& rot, double r, double offset,
                      double sin_alpha, double cos_alpha) {
  return axle + offset * rot.col(1) + r * (sin_alpha * rot.col(0) - cos_alpha * rot.col(2));
}

Vector3d circle_point(const Vector3d& axle, const Matrix3d& rot, double r, double offset,
                      double alpha) {
  return circle_point(axle, rot, r, offset, std::sin(alpha), std::cos(alpha));
}

// The truth grid as the wheels feel it: Catmull-Rom interpolation between cell centres. Unlike
// bilinear it is C1, so Newton's Jacobian does not jump at every cell edge; it still passes
// through every cell centre and reproduces planes exactly.
struct SmoothSample {
  double z, gx, gy;
};

inline void catmull_rom(double t, double* w) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t), w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t), w[3] = 0.5 * (t3 - t2);
}

void catmull_rom(double t, double* w, double* dw) {
  catmull_rom(t, w);
  const double t2 = t * t;
  dw[0] = 0.5 * (-3 * t2 + 4 * t - 1), dw[1] = 0.5 * (9 * t2 - 10 * t);
  dw[2] = 0.5 * (-9 * t2 + 8 * t + 1), dw[3] = 0.5 * (3 * t2 - 2 * t);
}

SmoothSample smooth_height(const HeightGrid& g, double x, double y) {
  const double fx = std::clamp((x - g.x0_m()) / g.res_m(), 0.0, g.nx() - 1.0);
  const double fy = std::clamp((y - g.y0_m()) / g.res_m(), 0.0, g.ny() - 1.0);
  const int ix = std::min(static_cast<int>(fx), g.nx() - 2),
            iy = std::min(static_cast<int>(fy), g.ny() - 2);
  double wx[4], dwx[4], wy[4], dwy[4];
  catmull_rom(fx - ix, wx, dwx);
  catmull_rom(fy - iy, wy, dwy);
  SmoothSample s{0, 0, 0};
  for (int b = 0; b < 4; ++b) {
    const int yy = std::clamp(iy - 1 + b, 0, g.ny() - 1);
    double row = 0, drow = 0;
    for (int a = 0; a < 4; ++a) {
      const double z = g.at(std::clamp(ix - 1 + a, 0, g.nx() - 1), yy);
      row += wx[a] * z, drow += dwx[a] * z;
    }
    s.z += wy[b] * row, s.gx += wy[b] * drow, s.gy += dwy[b] * row;
  }
  s.gx /= g.res_m(), s.gy /= g.res_m();
  return s;
}

// smooth_height's z alone, computed in the same order (so bit-identical): the wheel-gap search
// needs no gradient, and it is most of a settle's terrain lookups.
double smooth_z(const HeightGrid& g, double x, double y) {
  const double fx = std::clamp((x - g.x0_m()) / g.res_m(), 0.0, g.nx() - 1.0);
  const double fy = std::clamp((y - g.y0_m()) / g.res_m(), 0.0, g.ny() - 1.0);
  const int ix = std::min(static_cast<int>(fx), g.nx() - 2),
            iy = std::min(static_cast<int>(fy), g.ny() - 2);
  double wx[4], wy[4];
  catmull_rom(fx - ix, wx);
  catmull_rom(fy - iy, wy);
  double z = 0;
  if (ix >= 1 && iy >= 1 && ix + 2 < g.nx() && iy + 2 < g.ny()) {  // no clamping needed
    // The four rows side by side (each summed in the same order as below).
    const int nx = g.nx();
    const float* c = g.data() + static_cast<std::size_t>(iy - 1) * nx + (ix - 1);
    double row[4] = {0, 0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) row[b] += wx[a] * c[b * nx + a];
    for (int b = 0; b < 4; ++b) z += wy[b] * row[b];
    return z;
  }
  for (int b = 0; b < 4; ++b) {
    const int yy = std::clamp(iy - 1 + b, 0, g.ny() - 1);
    double row = 0;
    for (int a = 0; a < 4; ++a) row += wx[a] * g.at(std::clamp(ix - 1 + a, 0, g.nx() - 1), yy);
    z += wy[b] * row;
  }
  return z;
}

void terrain_gradient(const HeightGrid& t, double x, double y, double* gx, double* gy) {
  const SmoothSample s = smooth_height(t, x, y);
  *gx = s.gx, *gy = s.gy;
}

// Golden-section search for the circle's lowest gap in [lo, hi].
template <class F>
void golden_refine(F gap_at, double lo, double hi, int iterations, SliceContact& best) {
  constexpr double kInvPhi = 0.6180339887498949;
  double a1 = hi - kInvPhi * (hi - lo), a2 = lo + kInvPhi * (hi - lo);
  double d1 = gap_at(a1), d2 = gap_at(a2);
  for (int i = 0; i < iterations; ++i) {
    if (d1 < d2) {
      hi = a2, a2 = a1, d2 = d1, a1 = hi - kInvPhi * (hi - lo), d1 = gap_at(a1);
    } else {
      lo = a1, a1 = a2, d1 = d2, a2 = lo + kInvPhi * (hi - lo), d2 = gap_at(a2);
    }
  }
  if (d1 < best.gap_m) best.gap_m = d1, best.alpha_rad = a1;
  if (d2 < best.gap_m) best.gap_m = d2, best.alpha_rad = a2;
}

// The coarse samples' angles over the lower half circle, centred on its world-lowest point:
// the same for every slice of every wheel at one attitude, so their sines and cosines are taken
// once per attitude.
struct ArcSamples {
  double step, alpha0;
  int half, n;
  double sin_a[2 * 180 + 1], cos_a[2 * 180 + 1];
  ArcSamples(const SettleParams& p, const Matrix3d& rot)
      : step(p.arc_step_deg * kDeg),
        alpha0(std::atan2(-rot(2, 0), rot(2, 2))),
        half(static_cast<int>(std::lround(90.0 / p.arc_step_deg))),
        n(2 * half + 1) {
    for (int k = 0; k < n; ++k) {
      const double a = alpha0 + (k - half) * step;
      sin_a[k] = std::sin(a), cos_a[k] = std::cos(a);
    }
  }
};

// The lowest points of one slice: samples every arc_step over the lower half circle, centred on
// its world-lowest point, then a golden-section search around every sampled local minimum that
// could be the lowest (a wheel against a rock has one on the rock and one on the ground). Refining
// all candidates, not just the best sample, keeps the gap continuous as the contact moves from
// one to the other, which Newton needs; the search makes it accurate to ~1e-8 m.
void slice_contacts(const SettleParams& p, const HeightGrid& terrain, const Vector3d& axle,
                    const Matrix3d& rot, double r, double offset, const ArcSamples& arc,
                    WheelGap& out) {
  const double step = arc.step, alpha0 = arc.alpha0;
  const int half = arc.half, n = arc.n;
  auto gap_of = [&](const Vector3d& pt) { return pt.z() - smooth_z(terrain, pt.x(), pt.y()); };
  auto gap_at = [&](double a) { return gap_of(circle_point(axle, rot, r, offset, a)); };
  double d[2 * 180 + 1];
  double dmin = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    d[k] = gap_of(circle_point(axle, rot, r, offset, arc.sin_a[k], arc.cos_a[k]));
    dmin = std::min(dmin, d[k]);
  }
  // A sample can undercut its neighbours by at most ~ the terrain's rise over one step; 2 cm is
  // far above that on 0.05 m grids and still skips most far-away minima.
  constexpr double kCandidateMargin = 0.02;
  for (int k = 0; k < n; ++k) {
    const bool local_min = (k == 0 || d[k] <= d[k - 1]) && (k == n - 1 || d[k] <= d[k + 1]);
    if (!local_min || d[k] > dmin + kCandidateMargin) continue;
    const double a = alpha0 + (k - half) * step;
    SliceContact c{d[k], offset, a};
    golden_refine(gap_at, std::max(a - step, alpha0 - half * step),
                  std::min(a + step, alpha0 + half * step), p.refine_iterations, c);
    out.add(c);
  }
}

// Vertical gap between one wheel (a cylinder, axis along body y) and the terrain: the minimum over
// slices across the width of each slice's lowest point above the terrain. `arc`: the body
// attitude's coarse samples (ArcSamples(p, rot)), shared by the six wheels.
WheelGap wheel_gap(const RoverGeometry& g, const SettleParams& p, const HeightGrid& terrain,
                   const Vector3d& axle, const Matrix3d& rot, const ArcSamples& arc) {
  WheelGap out;
  for (int j = 0; j < p.width_samples; ++j) {
    const double off =
        p.width_samples > 1
            ? g.wheel_width_m * (static_cast<double>(j) / (p.width_samples - 1) - 0.5)
            : 0.0;
    slice_contacts(p, terrain, axle, rot, g.wheel_radius_m, off, arc, out);
  }
  return out;
}

std::string pose_text(const Pose2& pose) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "settle at x=%.3f m, y=%.3f m, heading=%.2f deg", pose.x_m,
                pose.y_m, pose.heading_rad / kDeg);
  return buf;
}

std::string deg_text(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f deg", rad / kDeg);
  return buf;
}

}  // namespace

std::array<Vec3, kWheels> axle_positions(const RoverGeometry& g, const Pose2& pose,
                                         const SuspensionState& s) {
  const Matrix3d rot = body_rotation(pose.heading_rad, s.pitch_rad, s.roll_rad);
  const Vector3d t(pose.x_m, pose.y_m, s.z_m);
  std::array<Vec3, kWheels> out;
  for (int w = 0; w < kWheels; ++w) out[w] = v3(t + rot * axle_body(g, w, s));
  return out;
}

double belly_clearance(const RoverGeometry& g, const HeightGrid& terrain, const Pose2& pose,
                       const SuspensionState& s) {
  const Matrix3d rot = body_rotation(pose.heading_rad, s.pitch_rad, s.roll_rad);
  const Vector3d t(pose.x_m, pose.y_m, s.z_m);
  const double hx = 0.5 * g.belly_length_m, hy = 0.5 * g.belly_width_m;
  // Grid window covering the pan's horizontal footprint.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Vector3d c =
          t + rot * Vector3d(g.belly_center_x_m + sx * hx, sy * hy, g.belly_height_m);
      x0 = std::min(x0, c.x()), x1 = std::max(x1, c.x()), y0 = std::min(y0, c.y()),
      y1 = std::max(y1, c.y());
    }
  }
  const double res = terrain.res_m();
  const int ix0 = std::max(0, static_cast<int>(std::floor((x0 - terrain.x0_m()) / res)));
  const int ix1 =
      std::min(terrain.nx() - 1, static_cast<int>(std::ceil((x1 - terrain.x0_m()) / res)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((y0 - terrain.y0_m()) / res)));
  const int iy1 =
      std::min(terrain.ny() - 1, static_cast<int>(std::ceil((y1 - terrain.y0_m()) / res)));
  double best = std::numeric_limits<double>::infinity();
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Vector3d p(terrain.cell_x_m(ix), terrain.cell_y_m(iy), terrain.at(ix, iy));
      const Vector3d b = rot.transpose() * (p - t);  // the ground point in the body frame
      if (std::fabs(b.x() - g.belly_center_x_m) > hx || std::fabs(b.y()) > hy) continue;
      best = std::min(best, g.belly_height_m - b.z());
    }
  }
  return best;
}

double footprint_drop_m(const RoverGeometry& g, const HeightGrid& terrain, const LocalPlane& plane,
                        const Vec3& axle, double heading_rad) {
  // Plane axes for the heading (as the flight's ACE takes them): u along the heading's projection
  // onto the plane, n the plane's normal, v = n × u.
  const double c = std::cos(heading_rad), sn = std::sin(heading_rad);
  const double along = plane.slope_x * c + plane.slope_y * sn;
  const Vector3d u = Vector3d(c, sn, along).normalized();
  const Vector3d n = Vector3d(-plane.slope_x, -plane.slope_y, 1.0).normalized();
  const Vector3d v = n.cross(u);
  const double hl = g.wheel_radius_m, hw = 0.5 * g.wheel_width_m;
  // Ground under the footprint lies within about a wheel diameter of the axle along n; it sits
  // that much times n's horizontal part away from the axle horizontally.
  const double reach = 4.0 * hl;
  const double ex = std::fabs(u.x()) * hl + std::fabs(v.x()) * hw + std::fabs(n.x()) * reach;
  const double ey = std::fabs(u.y()) * hl + std::fabs(v.y()) * hw + std::fabs(n.y()) * reach;
  const double res = terrain.res_m();
  const int ix0 = std::max(0, static_cast<int>(std::floor((axle.x - ex - terrain.x0_m()) / res)));
  const int ix1 =
      std::min(terrain.nx() - 1, static_cast<int>(std::ceil((axle.x + ex - terrain.x0_m()) / res)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((axle.y - ey - terrain.y0_m()) / res)));
  const int iy1 =
      std::min(terrain.ny() - 1, static_cast<int>(std::ceil((axle.y + ey - terrain.y0_m()) / res)));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Vector3d d(terrain.cell_x_m(ix) - axle.x, terrain.cell_y_m(iy) - axle.y,
                       static_cast<double>(terrain.at(ix, iy)) - axle.z);
      if (std::fabs(d.dot(u)) > hl || std::fabs(d.dot(v)) > hw) continue;
      const double w = d.dot(n);
      lo = std::min(lo, w);
      hi = std::max(hi, w);
    }
  }
  return hi >= lo ? hi - lo : 0.0;
}

// KINSOL objects, created once and reused for every settle.
struct RoverSettler::Kinsol {
  SUNContext ctx = nullptr;
  N_Vector u = nullptr, scale = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  std::string last_error;  // KINSOL's own message, kept for context
  // Per-call inputs of the residual function.
  const RoverSettler* self = nullptr;
  const HeightGrid* terrain = nullptr;
  Pose2 pose;
  // The gaps at the last residual evaluation: KINSOL asks for the Jacobian at the iterate it has
  // just evaluated, and the gap search is most of the cost.
  bool cached = false;
  std::array<double, kUnknowns> cached_u{};
  std::array<WheelGap, kWheels> cached_gaps;

  void fresh_solver(const SettleParams& p);
  ~Kinsol() {
    if (mem) KINFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (scale) N_VDestroy(scale);
    if (u) N_VDestroy(u);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

std::string flag_name(long flag) {
  char* name = KINGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  std::string s = name ? name : "unknown";
  std::free(name);
  return s + " (" + std::to_string(flag) + ")";
}

void check(int flag, const char* call) {
  if (flag < 0)
    throw SettleError(std::string("KINSOL setup: ") + call + " failed: " + flag_name(flag));
}

template <class T>
T* check_ptr(T* p, const char* call) {
  if (!p) throw SettleError(std::string("KINSOL setup: ") + call + " returned NULL");
  return p;
}

void record_error(int, const char* module, const char* function, char* msg, void* data) {
  static_cast<std::string*>(data)->assign(std::string(module) + "/" + function + ": " + msg);
}

}  // namespace

namespace {

std::array<WheelGap, kWheels> all_gaps(const RoverGeometry& g, const SettleParams& p,
                                       const HeightGrid& terrain, const Pose2& pose,
                                       const SuspensionState& q) {
  const Matrix3d rot = body_rotation(pose.heading_rad, q.pitch_rad, q.roll_rad);
  const Vector3d t(pose.x_m, pose.y_m, q.z_m);
  const ArcSamples arc(p, rot);
  std::array<WheelGap, kWheels> out;
  for (int w = 0; w < kWheels; ++w)
    out[w] = wheel_gap(g, p, terrain, t + rot * axle_body(g, w, q), rot, arc);
  return out;
}

const std::array<WheelGap, kWheels>& gaps_at(RoverSettler::Kinsol& k, const double* u) {
  if (!k.cached || !std::equal(u, u + kUnknowns, k.cached_u.begin())) {
    k.cached_gaps =
        all_gaps(k.self->geometry(), k.self->params(), *k.terrain, k.pose, from_vector(u));
    std::copy(u, u + kUnknowns, k.cached_u.begin());
    k.cached = true;
  }
  return k.cached_gaps;
}

int residual(N_Vector uu, N_Vector ff, void* data) {
  auto* k = static_cast<RoverSettler::Kinsol*>(data);
  const auto& gaps = gaps_at(*k, N_VGetArrayPointer(uu));
  double* f = N_VGetArrayPointer(ff);
  for (int w = 0; w < kWheels; ++w) {
    f[w] = gaps[w].gap_m;
    if (!std::isfinite(f[w])) return 1;  // recoverable: the line search backs off
  }
  return 0;
}

// The body at one point of the Jacobian's central differences: its attitude and axle centres.
struct BodyAt {
  Matrix3d rot;
  std::array<Vector3d, kWheels> axle;
  void set(const RoverGeometry& g, const Pose2& pose, const double* u) {
    const SuspensionState q = from_vector(u);
    rot = body_rotation(pose.heading_rad, q.pitch_rad, q.roll_rad);
    for (int w = 0; w < kWheels; ++w)
      axle[w] = Vector3d(pose.x_m, pose.y_m, q.z_m) + rot * axle_body(g, w, q);
  }
};

// The state u and each unknown moved by ±kStep: the same thirteen bodies for every wheel and
// every candidate contact, so they are computed once per Jacobian.
constexpr double kStep = 1e-6;  // [m] or [rad]; the kinematics are smooth
struct DifferenceBodies {
  BodyAt at;
  std::array<BodyAt, kUnknowns> plus, minus;
  DifferenceBodies(const RoverGeometry& g, const Pose2& pose, const double* u) {
    at.set(g, pose, u);
    for (int k = 0; k < kUnknowns; ++k) {
      double up[kUnknowns], um[kUnknowns];
      std::copy(u, u + kUnknowns, up);
      std::copy(u, u + kUnknowns, um);
      up[k] += kStep, um[k] -= kStep;
      plus[k].set(g, pose, up);
      minus[k].set(g, pose, um);
    }
  }
};

// Gap of one slice with its deciding point (on the circle at sin_a, cos_a) held fixed on the
// wheel and the terrain replaced by its tangent plane there (gradient gx, gy). By the envelope
// theorem its derivative is that of the slice's true gap (a min over the circle).
double linearised_gap(const RoverGeometry& g, const BodyAt& body, int w, const SliceContact& c,
                      double sin_a, double cos_a, double gx, double gy) {
  const Vector3d pt =
      circle_point(body.axle[w], body.rot, g.wheel_radius_m, c.offset_m, sin_a, cos_a);
  return pt.z() - gx * pt.x() - gy * pt.y();
}

// d(gap)/du of one wheel. Where two candidate contacts are nearly tied (the two edges of a wheel
// almost parallel to the ground, or a wheel on the ground touching a step's edge) the exact
// Jacobian jumps between them and Newton cycles; blending the candidates' rows with weights
// exp(-(gap_j - gap_min) / blend) gives a continuous Jacobian in the convex hull of the two, with
// which the iteration settles onto the kink.
void wheel_jacobian_row(const RoverGeometry& g, const SettleParams& p, const HeightGrid& terrain,
                        const DifferenceBodies& bodies, int w, const WheelGap& wg, double* row) {
  std::fill(row, row + kUnknowns, 0.0);
  double wsum = 0;
  for (int j = 0; j < wg.count; ++j) {
    const SliceContact& c = wg.cand[j];
    const double weight = std::exp(-(c.gap_m - wg.gap_m) / p.jacobian_blend_m);
    if (weight < 1e-9) continue;
    const double sin_a = std::sin(c.alpha_rad), cos_a = std::cos(c.alpha_rad);
    const Vector3d pt =
        circle_point(bodies.at.axle[w], bodies.at.rot, g.wheel_radius_m, c.offset_m, sin_a, cos_a);
    double gx = 0, gy = 0;
    terrain_gradient(terrain, pt.x(), pt.y(), &gx, &gy);
    for (int k = 0; k < kUnknowns; ++k) {
      row[k] += weight *
                (linearised_gap(g, bodies.plus[k], w, c, sin_a, cos_a, gx, gy) -
                 linearised_gap(g, bodies.minus[k], w, c, sin_a, cos_a, gx, gy)) /
                (2 * kStep);
    }
    wsum += weight;
  }
  for (int k = 0; k < kUnknowns; ++k) row[k] /= wsum;
}

int jacobian(N_Vector uu, N_Vector, SUNMatrix jac, void* data, N_Vector, N_Vector) {
  auto* k = static_cast<RoverSettler::Kinsol*>(data);
  const RoverGeometry& g = k->self->geometry();
  const double* u = N_VGetArrayPointer(uu);
  const auto& gaps = gaps_at(*k, u);
  const DifferenceBodies bodies(g, k->pose, u);
  for (int w = 0; w < kWheels; ++w) {
    double row[kUnknowns];
    wheel_jacobian_row(g, k->self->params(), *k->terrain, bodies, w, gaps[w], row);
    for (int j = 0; j < kUnknowns; ++j) SM_ELEMENT_D(jac, w, j) = row[j];
  }
  return 0;
}

}  // namespace

namespace {

void validate(const SettleParams& p) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("SettleParams: " + what); };
  if (p.width_samples < 1 || p.width_samples > kMaxSlices) bad("width_samples must be in [1, 15]");
  if (!(p.arc_step_deg >= 0.5 && p.arc_step_deg <= 45)) bad("arc_step_deg must be in [0.5, 45]");
  if (p.refine_iterations < 0) bad("refine_iterations must be >= 0");
  if (!(p.residual_tol_m > 0) || !(p.contact_tol_m > 0) || !(p.jacobian_blend_m > 0)) {
    bad("tolerances must be > 0");
  }
  if (p.max_iterations < 1) bad("max_iterations must be >= 1");
  if (!(p.stall_tol_m >= p.residual_tol_m && p.stall_tol_m <= 0.01))
    bad("stall_tol_m must be in [residual_tol_m, 0.01]");
}

}  // namespace

RoverSettler::RoverSettler(const RoverGeometry& geometry, const SettleParams& params)
    : geometry_(geometry), params_(params), kin_(std::make_unique<Kinsol>()) {
  validate(params_);
  Kinsol& k = *kin_;
  check(SUNContext_Create(nullptr, &k.ctx), "SUNContext_Create");
  k.u = check_ptr(N_VNew_Serial(kUnknowns, k.ctx), "N_VNew_Serial");
  k.scale = check_ptr(N_VNew_Serial(kUnknowns, k.ctx), "N_VNew_Serial");
  N_VConst(1.0, k.scale);  // unknowns are metres and radians, residuals metres: all O(1)
  k.fresh_solver(params_);
}

// Every solve starts from new KINSOL memory, so that a result can depend on nothing but the pose
// and the terrain, whatever was solved before (cheap next to the solve itself).
void RoverSettler::Kinsol::fresh_solver(const SettleParams& p) {
  if (mem) KINFree(&mem);
  if (ls) SUNLinSolFree(ls), ls = nullptr;
  if (jac) SUNMatDestroy(jac), jac = nullptr;
  mem = check_ptr(KINCreate(ctx), "KINCreate");
  check(KINSetErrHandlerFn(mem, record_error, &last_error), "KINSetErrHandlerFn");
  check(KINInit(mem, residual, u), "KINInit");
  check(KINSetUserData(mem, this), "KINSetUserData");
  jac = check_ptr(SUNDenseMatrix(kUnknowns, kUnknowns, ctx), "SUNDenseMatrix");
  ls = check_ptr(SUNLinSol_Dense(u, jac, ctx), "SUNLinSol_Dense");
  check(KINSetLinearSolver(mem, ls, jac), "KINSetLinearSolver");
  check(KINSetJacFn(mem, jacobian), "KINSetJacFn");
  check(KINSetFuncNormTol(mem, 0.1 * p.residual_tol_m), "KINSetFuncNormTol");
  check(KINSetScaledStepTol(mem, 1e-13), "KINSetScaledStepTol");
  check(KINSetMaxSetupCalls(mem, 1), "KINSetMaxSetupCalls");  // fresh Jacobian every step
  check(KINSetNumMaxIters(mem, p.max_iterations), "KINSetNumMaxIters");
  // One Newton step moves the body at most ~0.5 m / 0.5 rad: keeps it from leaping to a root
  // with the links wound round several times.
  check(KINSetMaxNewtonStep(mem, 0.5), "KINSetMaxNewtonStep");
  check(KINSetPrintLevel(mem, 0), "KINSetPrintLevel");
}

RoverSettler::~RoverSettler() = default;

namespace {

// Initial guess: the plane through the terrain heights under the nominal axles.
void initial_guess(const RoverGeometry& g, const HeightGrid& terrain, const Pose2& pose,
                   double* u) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  Eigen::Matrix<double, kWheels, 3> a;
  Eigen::Matrix<double, kWheels, 1> h;
  for (int w = 0; w < kWheels; ++w) {
    const Vec3 b = g.axle_nominal_m(w);
    a.row(w) << 1.0, b.x, b.y;
    h(w) = terrain.height_m(pose.x_m + c * b.x - s * b.y, pose.y_m + s * b.x + c * b.y);
  }
  const Eigen::Vector3d fit = a.colPivHouseholderQr().solve(h);
  u[0] = fit(0);
  u[1] = std::atan(fit(2));   // ground rising to the left: left side up, roll > 0
  u[2] = -std::atan(fit(1));  // ground rising ahead: nose up, pitch < 0
  u[3] = u[4] = u[5] = 0.0;
}

void check_inside(const RoverGeometry& g, const HeightGrid& terrain, const Pose2& pose) {
  // Farthest reach of any wheel (corner of its footprint) or belly corner from the body origin.
  double reach = 0;
  for (int w = 0; w < kWheels; ++w) {
    const Vec3 a = g.axle_nominal_m(w);
    reach = std::max(reach, std::hypot(std::fabs(a.x) + g.wheel_radius_m,
                                       std::fabs(a.y) + 0.5 * g.wheel_width_m));
  }
  reach = std::max(reach, std::hypot(std::fabs(g.belly_center_x_m) + 0.5 * g.belly_length_m,
                                     0.5 * g.belly_width_m));
  if (pose.x_m - reach < terrain.x0_m() || pose.x_m + reach > terrain.x_max_m() ||
      pose.y_m - reach < terrain.y0_m() || pose.y_m + reach > terrain.y_max_m()) {
    throw SettleError(pose_text(pose) + ": the rover's footprint leaves the terrain grid");
  }
}

}  // namespace

SettledState RoverSettler::settle(const HeightGrid& terrain, const Pose2& pose) {
  check_inside(geometry_, terrain, pose);
  // Newton from the plane-fit guess nearly always converges (0 failures in 2000 random poses on
  // CFA 0.2 / 15 deg, docs/rover-model.md). Where a wheel meets a rock flank it can stall or run to
  // a far, unphysical root; two more starts (lifted clear of the terrain; plain Newton steps)
  // rescue most of those before the pose is declared to have no settled state.
  std::string first;
  for (int attempt = 0; attempt < 3; ++attempt) {
    try {
      return solve_from(terrain, pose, attempt, params_.residual_tol_m);
    } catch (const SettleError& e) {
      if (attempt == 0) first = e.what();
    }
  }
  try {  // the first start once more, its stalled iterate judged by stall_tol_m
    return solve_from(terrain, pose, 0, params_.stall_tol_m);
  } catch (const SettleError&) {
  }
  throw SettleError(first + " [also from 2 other starts, and within " +
                    std::to_string(params_.stall_tol_m) + " m]");
}

SettledState RoverSettler::solve_from(const HeightGrid& terrain, const Pose2& pose, int attempt,
                                      double tol_m) {
  Kinsol& k = *kin_;
  k.fresh_solver(params_);
  k.self = this, k.terrain = &terrain, k.pose = pose, k.last_error.clear();
  k.cached = false;
  double* u = N_VGetArrayPointer(k.u);
  initial_guess(geometry_, terrain, pose, u);
  if (attempt == 1) u[0] += 0.5 * geometry_.wheel_radius_m;  // every wheel starts in the air
  const int flag = KINSol(k.mem, k.u, attempt == 2 ? KIN_NONE : KIN_LINESEARCH, k.scale, k.scale);
  // KINSOL stops on its own norm, ten times tighter than the physical test below. A line search
  // that stalls there (a contact switching wheel-rim slices makes the residual kinked) can leave
  // an iterate that already rests on the terrain: the gaps decide, not the solver's flag.
  const std::string kinsol_failure =
      flag < 0 ? "KINSOL " + flag_name(flag) + (k.last_error.empty() ? "" : ": " + k.last_error)
               : "";
  const SuspensionState q = from_vector(u);
  SettledState out;
  out.pose = pose;
  out.z_m = q.z_m, out.roll_rad = q.roll_rad, out.pitch_rad = q.pitch_rad;
  out.rocker_diff_rad = q.rocker_diff_rad;
  out.bogie_left_rad = q.bogie_left_rad, out.bogie_right_rad = q.bogie_right_rad;
  out.tilt_rad = std::acos(std::clamp(std::cos(q.roll_rad) * std::cos(q.pitch_rad), -1.0, 1.0));
  long iters = 0;
  KINGetNumNonlinSolvIters(k.mem, &iters);
  out.iterations = static_cast<int>(iters);
  const Matrix3d rot = body_rotation(pose.heading_rad, q.pitch_rad, q.roll_rad);
  const auto axles = axle_positions(geometry_, pose, q);
  const LocalPlane plane = fit_local_plane(terrain, pose.x_m, pose.y_m);
  // KINSOL's last residual was almost always evaluated at the iterate it returns: those gaps are
  // the ones all_gaps computes here (the same axles and attitude), so they are reused.
  const auto& gaps = gaps_at(k, u);
  double worst = 0;
  int worst_wheel = 0;
  for (int w = 0; w < kWheels; ++w) {
    const WheelGap& wg = gaps[w];
    const SliceContact& c = wg.cand[wg.best];
    out.axle_m[w] = axles[w], out.gap_m[w] = wg.gap_m;
    out.contact_m[w] =
        v3(circle_point(v(axles[w]), rot, geometry_.wheel_radius_m, c.offset_m, c.alpha_rad));
    out.in_contact[w] = std::fabs(wg.gap_m) <= params_.contact_tol_m;
    out.wheel_drop_m[w] = footprint_drop_m(geometry_, terrain, plane, axles[w], pose.heading_rad);
    if (std::fabs(wg.gap_m) > worst) worst = std::fabs(wg.gap_m), worst_wheel = w;
  }
  if (!(worst <= tol_m)) {
    throw SettleError(pose_text(pose) + ": no settled state (" +
                      (kinsol_failure.empty() ? "" : kinsol_failure + "; ") + "the " +
                      wheel_name(worst_wheel) + " wheel stays " + std::to_string(worst) +
                      " m off the terrain after " + std::to_string(iters) + " iterations)");
  }
  auto beyond = [&](const char* what, double a, double lim_deg) {
    if (std::fabs(a) > lim_deg * kDeg) {
      throw SettleError(pose_text(pose) + ": no settled state (" + what + " " + deg_text(a) +
                        " beyond the mechanical stop " + deg_text(lim_deg * kDeg) + ")");
    }
  };
  beyond("rocker differential", q.rocker_diff_rad, params_.max_rocker_deg);
  beyond("left bogie angle", q.bogie_left_rad, params_.max_bogie_deg);
  beyond("right bogie angle", q.bogie_right_rad, params_.max_bogie_deg);
  beyond("tilt", out.tilt_rad, params_.max_tilt_deg);
  out.belly_clearance_m = belly_clearance(geometry_, terrain, pose, q);
  return out;
}

}  // namespace rp::ground
