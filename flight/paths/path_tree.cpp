#include "flight/paths/path_tree.hpp"

#include <cmath>

#include "flight/math/fmath.hpp"

namespace rp::flight {

PathTreeParams PathTreeParams::broad() {
  PathTreeParams p;
  const double turns[] = {0,  10,  -10, 20,  -20, 30,  -30, 45,   -45,
                          60, -60, 75,  -75, 90,  -90, 135, -135, 180};
  const double arcs[] = {0, 5, -5, 10, -10, 15, -15, 20, -20, 30, -30, 45, -45, 60, -60};
  p.n_turns = 18;
  p.n_arcs = 15;
  for (int i = 0; i < p.n_turns; ++i) p.turns_deg[i] = turns[i];
  for (int i = 0; i < p.n_arcs; ++i) p.arcs_deg[i] = arcs[i];
  return p;
}

PathTreeParams PathTreeParams::deep() {
  PathTreeParams p;
  p.depth = 3;
  return p;
}

Pose2 compose(const Pose2& start, double dx, double dy, double dh) {
  double s, c;
  fm::sincos(start.heading, &s, &c);
  return {start.x + c * dx - s * dy, start.y + s * dx + c * dy, start.heading + dh};
}

namespace {
// Pose on a constant-curvature arc after distance d, in the arc's start frame.
void arc_offset(double kappa, double d, double* dx, double* dy, double* dh) {
  *dh = kappa * d;
  if (kappa == 0.0) {
    *dx = d;
    *dy = 0.0;
    return;
  }
  double s, c;
  fm::sincos(*dh, &s, &c);
  *dx = s / kappa;
  *dy = (1.0 - c) / kappa;
}
}  // namespace

PathTree::PathTree(const PathTreeParams& params, double ace_step_m, double turn_step_deg,
                   double rank_step_m)
    : p_(params) {
  for (int t = 0; t < p_.n_turns; ++t) turn_rad_[t] = fm::deg2rad(p_.turns_deg[t]);
  turn_step_rad_ = fm::deg2rad(turn_step_deg);
  step_[0] = ace_step_m;
  step_[1] = rank_step_m;
  for (int kind = 0; kind < 2; ++kind) {
    int n = static_cast<int>(std::ceil(p_.arc_length_m / step_[kind] - 1e-9));
    steps_[kind] = n > kMaxArcSteps ? kMaxArcSteps : n;
  }
  for (int a = 0; a < p_.n_arcs; ++a) {
    curvature_[a] = fm::deg2rad(p_.arcs_deg[a]) / p_.arc_length_m;
    for (int kind = 0; kind < 2; ++kind) {
      for (int k = 0; k < steps_[kind]; ++k) {
        const double d = std::fmin((k + 1) * step_[kind], p_.arc_length_m);
        Offset& o = samples_[kind][a][k];
        arc_offset(curvature_[a], d, &o.dx, &o.dy, &o.dh);
      }
    }
    arc_offset(curvature_[a], p_.arc_length_m, &end_[a].dx, &end_[a].dy, &end_[a].dh);
  }
}

Pose2 PathTree::turn_end(int t, const Pose2& start) const {
  return {start.x, start.y, start.heading + turn_rad_[t]};
}

Pose2 PathTree::arc_end(int a, const Pose2& start) const {
  return compose(start, end_[a].dx, end_[a].dy, end_[a].dh);
}

int PathTree::turn_ace_poses(int t, const Pose2& start, Pose2* out) const {
  const double total = turn_rad_[t];
  const double mag = std::fabs(total), sign = total < 0 ? -1.0 : 1.0;
  const int n = static_cast<int>(std::ceil(mag / turn_step_rad_ - 1e-9));
  for (int k = 0; k < n; ++k) {
    const double done = std::fmin((k + 1) * turn_step_rad_, mag);
    out[k] = {start.x, start.y, start.heading + sign * done};
  }
  return n;
}

int PathTree::arc_poses(int a, const Pose2& start, int kind, Pose2* out) const {
  double s, c;
  fm::sincos(start.heading, &s, &c);
  for (int k = 0; k < steps_[kind]; ++k) {
    const Offset& o = samples_[kind][a][k];
    out[k] = {start.x + c * o.dx - s * o.dy, start.y + s * o.dx + c * o.dy, start.heading + o.dh};
  }
  return steps_[kind];
}

}  // namespace rp::flight
