#pragma once
// One ENav planning cycle (paper, "Baseline Navigation"): map → terrain analysis → ranking →
// ACE along the sorted paths until the stop rule → the first maneuver of the best validated path.
// Pure computation: no OS, no DDS, no files; all buffers are allocated at construction, none in
// plan(). Time reaches it only through the Clock port.
#include <cstdint>
#include <memory>

#include "flight/ace/ace.hpp"
#include "flight/core/params.hpp"
#include "flight/core/rover_geometry.hpp"
#include "flight/core/types.hpp"
#include "flight/learned/learned.hpp"
#include "flight/map/heightmap.hpp"
#include "flight/paths/path_tree.hpp"
#include "flight/ranking/cost_to_go.hpp"
#include "flight/ranking/ranking.hpp"
#include "flight/terrain/costmap.hpp"
#include "flight/terrain/gradient.hpp"

namespace rp::flight {

struct SearchParams {
  int min_evaluations = 250;  // FACTS §1 [A]: stop at a feasible path once this many ACE poses ran
  bool first_feasible = false;      // paper exp. 2: stop at the first feasible path
  int max_evaluations = 40000;      // hard cap (the whole baseline tree needs ~22k)
  double executed_turn_deg = 30.0;  // FACTS §1: first 30 deg of a turn in place
  double executed_arc_m = 1.0;      // FACTS §1: first 1 m of an arc

  template <class V>
  void visit(V& v) {
    v("min_evaluations", min_evaluations, "poses", 0, 1e7);
    v("first_feasible", first_feasible);
    v("max_evaluations", max_evaluations, "poses", 1, 1e8);
    v("executed_turn_deg", executed_turn_deg, "deg", 1.0, 360.0);
    v("executed_arc_m", executed_arc_m, "m", 0.05, 10.0);
  }
  template <class V>
  void check(V& v) {
    v.require(max_evaluations >= min_evaluations, "max_evaluations must be >= min_evaluations");
  }
};

struct PlannerParams {
  MapParams map;
  TerrainParams terrain;
  GradientParams gradient;
  PathTreeParams tree;
  RankingParams ranking;
  AceParams ace;
  SearchParams search;
  RoverGeometry rover;
  LearnedParams learned;

  // Visits every subsystem struct with its name (validation, codec, JSON, scenario loading).
  template <class F>
  void each(F&& f) {
    f("map", map);
    f("terrain", terrain);
    f("gradient", gradient);
    f("tree", tree);
    f("ranking", ranking);
    f("ace", ace);
    f("search", search);
    f("rover", rover);
    f("learned", learned);
  }
};

bool validate(PlannerParams& params, ParamError& error);

enum class CycleOutcome : std::uint8_t { kPathFound = 0, kNoFeasiblePath, kGoalReached };
const char* to_string(CycleOutcome o);

// Indices are those of the cycle report (interfaces/codec/messages.hpp); the learned
// heuristic's inference came later, so it is last although it runs right after the map.
enum Phase { kPhaseMap = 0, kPhaseTerrain, kPhaseRanking, kPhaseAce, kPhaseHeuristic, kPhaseCount };
const char* phase_name(int phase);

constexpr int kVerdictCount = 8;

struct CycleStats {
  MapUpdateStats map;
  CostmapStats costmap;
  int dijkstra_expanded = 0;
  RankingStats ranking;
  int paths_evaluated = 0;            // paths whose ACE evaluation was started
  int paths_feasible = 0;             // of those, fully feasible
  int ace_evaluations = 0;            // ACE poses evaluated (shared prefixes evaluated once)
  int verdicts[kVerdictCount] = {0};  // per AceVerdict, over all evaluated poses
  double phase_s[kPhaseCount] = {0};  // per-phase time on the cycle's clock
  // Per phase, from the clock's event counters (0 without them): processor cycles and
  // instructions completed from the counter read that ended the previous phase to the one that
  // ends this one (docs/flight.md, "Phase counters").
  std::uint32_t phase_cycles[kPhaseCount] = {0};
  std::uint32_t phase_instructions[kPhaseCount] = {0};
};

struct CycleResult {
  CycleOutcome outcome = CycleOutcome::kNoFeasiblePath;
  Maneuver maneuver;
  PathId path;
  int selected_rank = -1;  // position of the selected path in the ranked list
  double rank_cost = 0, ace_cost = 0;
  CycleStats stats;
};

struct CycleInput {
  Pose2 pose;       // where the points were taken (places them in the map)
  Pose2 plan_from;  // where the planned paths start (the end of the maneuver being driven)
  const Point3f* points = nullptr;
  int point_count = 0;
  Goal goal;
  KeepOutZones keep_out;
  double current_curvature = 0;  // steering state at the start of the cycle [1/m]
};

// What operators may change between cycles (`set` steps of a drive sequence): switches that need
// no new buffers. The map, the path tree and ACE's geometry are fixed at boot.
struct OperatorSettings {
  bool gradient = false;      // the gradient-convolution heuristic layer
  bool learned = false;       // the learned heuristic (needs a model loaded at boot)
  int min_evaluations = 250;  // the stop rule's M (FACTS §1)
  bool first_feasible = false;
};

class Planner {
 public:
  explicit Planner(const PlannerParams& params);  // params must be validated
  CycleResult plan(const CycleInput& in, Clock& clock);
  // Applies the settings for the cycles that follow; on invalid settings returns false, keeps the
  // previous ones and says why in `error`.
  bool configure(const OperatorSettings& settings, ParamError& error);
  // Boot only (allocates): the learned heuristic's model file, checked against this planner's
  // ACE, map and architecture; false with the reason on any mismatch (the model stays unloaded).
  bool load_model(const std::uint8_t* bytes, std::size_t size, std::string& error);

  const PlannerParams& params() const { return p_; }
  const Heightmap& heightmap() const { return map_; }
  const Costmap& costmap() const { return costmap_; }
  const GradientLayer& gradient() const { return gradient_; }
  const LearnedLayer& learned() const { return learned_; }
  const PathTree& tree() const { return tree_; }
  const Ranking& ranking() const { return ranking_; }
  const CostToGo& cost_to_go() const { return ctg_; }
  const Ace& ace() const { return ace_; }
  // Poses along a path (ACE spacing), for figures and tests. Returns the count.
  int path_poses(const PathId& path, const Pose2& start, Pose2* out, int max) const;

 private:
  struct Memo {
    std::int8_t state = 0;  // 0 not evaluated, 1 feasible, -1 infeasible
    double cost = 0;
  };
  bool evaluate_segment(Memo& memo, const Pose2* poses, int n, CycleStats& stats);
  // ACE along the path up to the goal circle; false at the first unsafe pose.
  bool evaluate_path(const PathId& id, const Pose2& start, const Goal& goal, double* ace_cost,
                     CycleStats& stats);
  Maneuver first_maneuver(const PathId& id, const Pose2& start, const Goal& goal) const;
  void reset_memo();

  PlannerParams p_;
  Heightmap map_;
  GradientLayer gradient_;
  LearnedLayer learned_;
  Costmap costmap_;
  CostToGo ctg_;
  PathTree tree_;
  Ranking ranking_;
  Ace ace_;
  std::unique_ptr<Memo[]> memo_turn_, memo_arc1_, memo_arc2_, memo_arc3_;
};

}  // namespace rp::flight
