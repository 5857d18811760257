#pragma once
// Step 3: the tree of candidate paths (paper, "Candidate Paths"; FACTS §1), generated from
// parameters: a turn in place, then `depth` fixed-curvature arcs of arc_length_m each.
//   baseline 14 × 11 × 11 = 1694; broad 18 × 15 × 15 = 4050; deep: the baseline's two levels,
//   pruned to the cheapest second arc per first arc, then a third level of 11 arcs (1694 paths).
#include <cstdint>

#include "flight/core/types.hpp"

namespace rp::flight {

constexpr int kMaxTurns = 24;
constexpr int kMaxArcs = 24;
constexpr int kMaxArcSteps = 64;

struct PathTreeParams {
  int n_turns = 14;
  double turns_deg[kMaxTurns] = {0,  10,  -10, 20,  -20, 30,  -30,
                                 45, -45, 60,  -60, 90,  -90, 180};  // FACTS §1
  int n_arcs = 11;
  double arcs_deg[kMaxArcs] = {0,   10, -10, 20, -20, 30,
                               -30, 45, -45, 60, -60};  // heading change per arc, FACTS §1
  double arc_length_m = 3.0;                            // FACTS §1
  int depth = 2;  // arcs per path: 2, or 3 for the deeper tree (with pruning)

  static PathTreeParams baseline() { return {}; }
  // Paper exp. 3: four more choices per level (FACTS §1); the added ones fill the gaps.
  static PathTreeParams broad();
  // Paper exp. 4: a third arc level after pruning to the cheapest second arc per first arc.
  static PathTreeParams deep();

  template <class V>
  void visit(V& v) {
    v.list("turns_deg", turns_deg, n_turns, kMaxTurns, "deg", -180.0, 180.0);
    v.list("arcs_deg", arcs_deg, n_arcs, kMaxArcs, "deg", -180.0, 180.0);
    v("arc_length_m", arc_length_m, "m", 0.25, 10.0);
    v("depth", depth, "arcs", 2, 3);
  }
  template <class V>
  void check(V& v) {
    v.require(n_turns >= 1 && n_arcs >= 1, "the tree needs at least one turn and one arc");
  }
};

// A path through the tree: the turn and one arc index per level (arc[2] only when depth == 3).
struct PathId {
  std::uint8_t turn = 0;
  std::uint8_t arc[3] = {0, 0, 0};
};

// Relative geometry of every primitive, sampled once at construction (no trigonometry per cycle
// beyond one sincos per segment start).
class PathTree {
 public:
  PathTree(const PathTreeParams& params, double ace_step_m, double turn_step_deg,
           double rank_step_m);

  const PathTreeParams& params() const { return p_; }
  int turns() const { return p_.n_turns; }
  int arcs() const { return p_.n_arcs; }
  int depth() const { return p_.depth; }
  // Paths in the ranked list: turns × arcs^2 (the deep tree keeps that count by pruning).
  int path_count() const { return p_.n_turns * p_.n_arcs * p_.n_arcs; }
  double turn_rad(int t) const { return turn_rad_[t]; }
  double curvature(int a) const { return curvature_[a]; }
  double arc_length() const { return p_.arc_length_m; }

  Pose2 turn_end(int t, const Pose2& start) const;
  Pose2 arc_end(int a, const Pose2& start) const;
  // ACE poses along a turn (every turn step, excluding the start) → count written to out.
  int turn_ace_poses(int t, const Pose2& start, Pose2* out) const;
  // Poses along an arc every ACE step (kind 0) or every ranking step (kind 1), excluding the start.
  int arc_poses(int a, const Pose2& start, int kind, Pose2* out) const;
  int arc_steps(int kind) const { return steps_[kind]; }
  double step_m(int kind) const { return step_[kind]; }

 private:
  struct Offset {
    double dx, dy, dh;
  };
  PathTreeParams p_;
  double turn_rad_[kMaxTurns];
  double curvature_[kMaxArcs];
  double turn_step_rad_;
  int steps_[2];
  double step_[2];
  Offset samples_[2][kMaxArcs][kMaxArcSteps];
  Offset end_[kMaxArcs];
};

Pose2 compose(const Pose2& start, double dx, double dy, double dh);

}  // namespace rp::flight
