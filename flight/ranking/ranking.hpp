#pragma once
// Step 4: initial path ranking (paper, "Initial Path Ranking"): each path's cost [s] is its
// drive and steering time + the costmap sampled along it (terrain cost [s/m] × spacing) + the
// Dijkstra cost-to-go from its end; paths are sorted by that cost (ties by index, so the order is
// the same on every target). A path that samples a lethal cell costs +inf and sorts last.
#include <cstdint>
#include <vector>

#include "flight/learned/learned.hpp"
#include "flight/paths/path_tree.hpp"
#include "flight/ranking/cost_to_go.hpp"
#include "flight/terrain/costmap.hpp"

namespace rp::flight {

struct RankingParams {
  double drive_speed_mps = 0.042;  // FACTS §1: wheel speed max 4.2 cm/s
  double turn_rate_deg_s = 1.5;    // FACTS §1: turn in place <= 1.5 deg/s
  double steer_time_s = 10.0;      // [A] per change of steering (curvature)
  double sample_m = 0.5;           // [A] costmap sample spacing along arcs
  double costmap_weight = 1.0;     // weight of the sampled terrain cost
  double cost_to_go_weight = 1.0;  // weight of the Dijkstra cost-to-go

  double base_s_per_m() const { return 1.0 / drive_speed_mps; }

  template <class V>
  void visit(V& v) {
    v("drive_speed_mps", drive_speed_mps, "m/s", 0.001, 1.0);
    v("turn_rate_deg_s", turn_rate_deg_s, "deg/s", 0.01, 90.0);
    v("steer_time_s", steer_time_s, "s", 0.0, 1000.0);
    v("sample_m", sample_m, "m", 0.05, 3.0);
    v("costmap_weight", costmap_weight, "", 0.0, 1e6);
    v("cost_to_go_weight", cost_to_go_weight, "", 0.0, 1e6);
  }
  template <class V>
  void check(V&) {}
};

struct RankedPath {
  double cost;
  std::int32_t index;  // ((turn·A + arc1)·A + arc2), or ((turn·A + arc1)·A + arc3) in the deep tree
};

struct RankingStats {
  int paths_ranked = 0;
  int paths_lethal = 0;  // sampled a lethal costmap cell
};

class Ranking {
 public:
  Ranking(const RankingParams& params, const PathTree& tree);

  // `learned` (null when off): its probability map is sampled along every path (paper,
  // "Integration"), at the ranking's spacing along arcs and at ACE's along turns in place.
  RankingStats rank(const Costmap& costmap, const CostToGo& ctg, const LearnedLayer* learned,
                    const Pose2& start, double initial_curvature, const Goal& goal);
  int count() const { return count_; }
  const RankedPath& at(int rank) const { return sorted_[rank]; }
  PathId path(std::int32_t index) const;

 private:
  struct ArcCost {
    double full;     // the whole arc [s]; +inf through a lethal cell
    double to_goal;  // up to its first sample inside the goal circle; +inf if none
  };
  ArcCost arc_cost(int a, const Pose2& start, double prev_curvature, bool prev_is_turn,
                   const Costmap& costmap, const LearnedLayer* learned, const Goal& goal) const;
  double turn_learned_cost(int t, const Pose2& start, const LearnedLayer& learned) const;
  RankingParams p_;
  const PathTree& tree_;
  int count_ = 0;
  std::vector<RankedPath> sorted_;
  std::vector<double> level1_cost_, level2_cost_;
  std::vector<double> level1_goal_, level2_goal_;  // cost to reach the goal circle, +inf if never
  std::vector<Pose2> level1_end_, level2_end_;
  std::vector<std::uint8_t> best_arc2_;  // deep tree: kept second arc per first-level node
};

}  // namespace rp::flight
