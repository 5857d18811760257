#include "flight/ranking/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Ranking::Ranking(const RankingParams& params, const PathTree& tree) : p_(params), tree_(tree) {
  const std::size_t t = tree.turns(), a = tree.arcs();
  sorted_.resize(t * a * a);
  level1_cost_.resize(t * a);
  level1_end_.resize(t * a);
  level2_cost_.resize(t * a * a);
  level2_end_.resize(t * a * a);
  level1_goal_.resize(t * a);
  level2_goal_.resize(t * a * a);
  best_arc2_.resize(t * a);
}

Ranking::ArcCost Ranking::arc_cost(int a, const Pose2& start, double prev_curvature,
                                   bool prev_is_turn, const Costmap& costmap,
                                   const LearnedLayer* learned, const Goal& goal) const {
  Pose2 samples[kMaxArcSteps];
  const int n = tree_.arc_poses(a, start, 1, samples);
  const bool steer = prev_is_turn || tree_.curvature(a) != prev_curvature;
  const double fixed = steer ? p_.steer_time_s : 0.0, ds = tree_.step_m(1);
  const double tol2 = goal.tolerance_m * goal.tolerance_m;
  ArcCost out{kInf, kInf};
  double map_cost = 0.0;
  // The learned prediction counts as terrain cost [s/m] at each sample, like the costmap's.
  const double learned_weight = learned ? learned->params().path_cost_s_per_m : 0.0;
  for (int k = 0; k < n; ++k) {
    map_cost += costmap.cost_at(samples[k].x, samples[k].y);
    if (learned)
      map_cost +=
          learned_weight * learned->probability(samples[k].x, samples[k].y, samples[k].heading);
    const double dx = samples[k].x - goal.x, dy = samples[k].y - goal.y;
    if (std::isinf(out.to_goal) && dx * dx + dy * dy <= tol2 && !std::isinf(map_cost))
      out.to_goal = fixed + (k + 1) * ds / p_.drive_speed_mps + p_.costmap_weight * map_cost * ds;
  }
  if (!std::isinf(map_cost))
    out.full = fixed + tree_.arc_length() / p_.drive_speed_mps + p_.costmap_weight * map_cost * ds;
  return out;
}

// A turn in place sweeps the rover's footprint through every heading between: its learned cost is
// the prediction at each of ACE's poses along it, each weighted as one ranking sample of an arc.
double Ranking::turn_learned_cost(int t, const Pose2& start, const LearnedLayer& learned) const {
  Pose2 poses[kMaxArcSteps > 64 ? kMaxArcSteps : 64];
  const int n = tree_.turn_ace_poses(t, start, poses);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += learned.probability(poses[k].x, poses[k].y, poses[k].heading);
  return p_.costmap_weight * learned.params().path_cost_s_per_m * sum * tree_.step_m(1);
}

RankingStats Ranking::rank(const Costmap& costmap, const CostToGo& ctg, const LearnedLayer* learned,
                           const Pose2& start, double initial_curvature, const Goal& goal) {
  const int T = tree_.turns(), A = tree_.arcs();
  const double base = p_.base_s_per_m();
  auto end_cost = [&](const Pose2& end) {
    return p_.cost_to_go_weight * ctg.estimate(costmap, end.x, end.y, base);
  };
  // A path that passes through the goal circle costs what it takes to get there: paths are 6 m
  // long, and ranking a goal nearer than that by where the path ends would circle it for ever.
  auto total = [](double to_goal, double full, double ctg_end) {
    return std::isinf(to_goal) ? full + ctg_end : to_goal;
  };
  RankingStats stats;
  count_ = 0;
  for (int t = 0; t < T; ++t) {
    const double turn = tree_.turn_rad(t);
    const bool turned = turn != 0.0;
    const double turn_cost =
        (turned ? std::fabs(fm::rad2deg(turn)) / p_.turn_rate_deg_s + p_.steer_time_s : 0.0) +
        (turned && learned ? turn_learned_cost(t, start, *learned) : 0.0);
    const Pose2 after_turn = tree_.turn_end(t, start);
    for (int a1 = 0; a1 < A; ++a1) {
      const int id1 = t * A + a1;
      const ArcCost c1 =
          arc_cost(a1, after_turn, initial_curvature, turned, costmap, learned, goal);
      level1_cost_[id1] = turn_cost + c1.full;
      level1_goal_[id1] = turn_cost + c1.to_goal;
      level1_end_[id1] = tree_.arc_end(a1, after_turn);
      for (int a2 = 0; a2 < A; ++a2) {
        const int id2 = id1 * A + a2;
        const ArcCost c2 =
            arc_cost(a2, level1_end_[id1], tree_.curvature(a1), false, costmap, learned, goal);
        level2_cost_[id2] = level1_cost_[id1] + c2.full;
        level2_goal_[id2] = std::fmin(level1_goal_[id1], level1_cost_[id1] + c2.to_goal);
        level2_end_[id2] = tree_.arc_end(a2, level1_end_[id1]);
        if (tree_.depth() == 2)
          sorted_[count_++] = {
              total(level2_goal_[id2], level2_cost_[id2], end_cost(level2_end_[id2])), id2};
      }
    }
  }
  if (tree_.depth() == 3) {
    // Paper exp. 4: keep the cheapest second arc of each first-level node, then extend it.
    for (int id1 = 0; id1 < T * A; ++id1) {
      int best = 0;
      double best_cost = kInf;
      for (int a2 = 0; a2 < A; ++a2) {
        const int id2 = id1 * A + a2;
        const double c = total(level2_goal_[id2], level2_cost_[id2], end_cost(level2_end_[id2]));
        if (c < best_cost) {
          best_cost = c;
          best = a2;
        }
      }
      best_arc2_[id1] = static_cast<std::uint8_t>(best);
      const int id2 = id1 * A + best;
      for (int a3 = 0; a3 < A; ++a3) {
        const ArcCost c3 =
            arc_cost(a3, level2_end_[id2], tree_.curvature(best), false, costmap, learned, goal);
        const double to_goal = std::fmin(level2_goal_[id2], level2_cost_[id2] + c3.to_goal);
        sorted_[count_++] = {total(to_goal, level2_cost_[id2] + c3.full,
                                   end_cost(tree_.arc_end(a3, level2_end_[id2]))),
                             id1 * A + a3};
      }
    }
  }
  std::sort(sorted_.begin(), sorted_.begin() + count_,
            [](const RankedPath& x, const RankedPath& y) {
              return x.cost < y.cost || (x.cost == y.cost && x.index < y.index);
            });
  stats.paths_ranked = count_;
  for (int i = 0; i < count_; ++i) stats.paths_lethal += std::isinf(sorted_[i].cost) ? 1 : 0;
  return stats;
}

PathId Ranking::path(std::int32_t index) const {
  const int A = tree_.arcs();
  PathId id;
  const int last = index % A, id1 = index / A;
  id.turn = static_cast<std::uint8_t>(id1 / A);
  id.arc[0] = static_cast<std::uint8_t>(id1 % A);
  if (tree_.depth() == 3) {
    id.arc[1] = best_arc2_[id1];
    id.arc[2] = static_cast<std::uint8_t>(last);
  } else {
    id.arc[1] = static_cast<std::uint8_t>(last);
  }
  return id;
}

}  // namespace rp::flight
