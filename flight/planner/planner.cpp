#include "flight/planner/planner.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

bool validate(PlannerParams& params, ParamError& error) {
  bool ok = true;
  params.each([&](const char* name, auto& sub) { ok = ok && validate_params(name, sub, error); });
  return ok;
}

const char* to_string(CycleOutcome o) {
  switch (o) {
    case CycleOutcome::kPathFound:
      return "path_found";
    case CycleOutcome::kNoFeasiblePath:
      return "no_feasible_path";
    case CycleOutcome::kGoalReached:
      return "goal_reached";
  }
  return "?";
}

const char* phase_name(int phase) {
  static const char* const kNames[kPhaseCount] = {"map", "terrain_analysis", "ranking", "ace",
                                                  "heuristic"};
  return kNames[phase];
}

Planner::Planner(const PlannerParams& params)
    : p_(params),
      map_(params.map),
      gradient_(params.gradient, params.rover, params.map),
      learned_(params.learned, params.map),
      costmap_(params.terrain),
      ctg_(params.terrain.size_cells),
      tree_(params.tree, params.ace.step_m, params.ace.turn_step_deg, params.ranking.sample_m),
      ranking_(params.ranking, tree_),
      ace_(params.ace, params.rover) {
  const int T = tree_.turns(), A = tree_.arcs();
  memo_turn_.reset(new Memo[T]);
  memo_arc1_.reset(new Memo[T * A]);
  memo_arc2_.reset(new Memo[T * A * A]);
  memo_arc3_.reset(new Memo[T * A * A]);
}

bool Planner::configure(const OperatorSettings& settings, ParamError& error) {
  SearchParams search = p_.search;
  search.min_evaluations = settings.min_evaluations;
  search.first_feasible = settings.first_feasible;
  if (!validate_params("search", search, error)) return false;
  if (settings.learned && !learned_.loaded()) {
    std::snprintf(error.message, sizeof error.message,
                  "heuristic learned: no model was loaded at boot");
    error.failed = true;
    return false;
  }
  p_.search = search;
  p_.gradient.enabled = settings.gradient;
  p_.learned.enabled = settings.learned;
  learned_.set_params(p_.learned);
  return true;
}

bool Planner::load_model(const std::uint8_t* bytes, std::size_t size, std::string& error) {
  LearnedModel model;
  if (!parse_model(bytes, size, p_, model, error)) return false;
  learned_.load(std::move(model));
  return true;
}

void Planner::reset_memo() {
  const int T = tree_.turns(), A = tree_.arcs();
  for (int i = 0; i < T; ++i) memo_turn_[i] = Memo{};
  for (int i = 0; i < T * A; ++i) memo_arc1_[i] = Memo{};
  for (int i = 0; i < T * A * A; ++i) memo_arc2_[i] = memo_arc3_[i] = Memo{};
}

bool Planner::evaluate_segment(Memo& memo, const Pose2* poses, int n, CycleStats& stats) {
  if (memo.state != 0) return memo.state > 0;
  memo.cost = 0.0;
  for (int k = 0; k < n; ++k) {
    const AceResult r = ace_.evaluate(map_, costmap_.plane_at(poses[k].x, poses[k].y), poses[k]);
    ++stats.ace_evaluations;
    ++stats.verdicts[static_cast<int>(r.verdict)];
    if (!r.feasible()) {
      memo.state = -1;
      memo.cost = kInf;
      return false;
    }
    memo.cost += r.cost;
  }
  memo.state = 1;
  return true;
}

// Walks the path's segments, evaluating each (shared prefixes once: their results are memoised
// per tree node), and stops at the first infeasible pose.
namespace {

// Poses of a segment up to where the rover can stop at the goal (all n if it never enters the
// goal circle): the rover stops at the goal, so ACE need not judge ground beyond it — ground the
// cameras have often not seen, which made every path through the goal look unsafe and the rover
// orbit it. But the executed maneuver stops at its closest approach to the goal
// (first_maneuver), not where it enters the circle: so the poses run on, inside the circle, to
// the one closest to the goal (the stop lies within half a pose spacing of it, as everywhere
// between ACE's poses). Judging only up to the circle's edge let the rover drive unchecked ground
// inside it (two belly-clearance violations at 80 m goals, issue 9).
int poses_to_goal(const Pose2* poses, int n, const Goal& goal, bool* reached) {
  const double r2 = goal.tolerance_m * goal.tolerance_m;
  bool inside = false;
  double last = 0;
  for (int i = 0; i < n; ++i) {
    const double dx = poses[i].x - goal.x, dy = poses[i].y - goal.y, d2 = dx * dx + dy * dy;
    if (inside && d2 > last) {
      *reached = true;
      return i;  // poses 0 .. i-1: up to the closest
    }
    inside = inside || d2 <= r2;
    last = d2;
  }
  *reached = inside;
  return n;
}

}  // namespace

bool Planner::evaluate_path(const PathId& id, const Pose2& start, const Goal& goal,
                            double* ace_cost, CycleStats& stats) {
  const int A = tree_.arcs();
  Pose2 poses[kMaxArcSteps > 64 ? kMaxArcSteps : 64];
  bool reached = false;
  int n = poses_to_goal(poses, tree_.turn_ace_poses(id.turn, start, poses), goal, &reached);
  if (!evaluate_segment(memo_turn_[id.turn], poses, n, stats)) return false;
  double total = memo_turn_[id.turn].cost;
  Pose2 at = tree_.turn_end(id.turn, start);
  const int id1 = id.turn * A + id.arc[0];
  Memo* memos[3] = {&memo_arc1_[id1], &memo_arc2_[id1 * A + id.arc[1]], nullptr};
  if (tree_.depth() == 3) memos[2] = &memo_arc3_[id1 * A + id.arc[2]];
  // A segment's truncation depends only on its poses and the cycle's goal, so the memo of a
  // shared prefix stays valid for every path through it.
  for (int level = 0; level < tree_.depth() && !reached; ++level) {
    const int a = id.arc[level];
    n = poses_to_goal(poses, tree_.arc_poses(a, at, 0, poses), goal, &reached);
    if (!evaluate_segment(*memos[level], poses, n, stats)) return false;
    total += memos[level]->cost;
    at = tree_.arc_end(a, at);
  }
  *ace_cost = total;
  return true;
}

Maneuver Planner::first_maneuver(const PathId& id, const Pose2& start, const Goal& goal) const {
  Maneuver m;
  const double turn = tree_.turn_rad(id.turn);
  if (turn != 0.0) {
    const double limit = fm::deg2rad(p_.search.executed_turn_deg);
    m.kind = Maneuver::Kind::kTurn;
    m.turn_rad = std::fabs(turn) > limit ? (turn < 0 ? -limit : limit) : turn;
    return m;
  }
  m.kind = Maneuver::Kind::kArc;
  m.curvature = tree_.curvature(id.arc[0]);
  m.length_m = std::fmin(p_.search.executed_arc_m, tree_.arc_length());
  // An arc that passes through the goal circle stops where it comes closest to the goal, so the
  // rover does not drive past a goal its 1 m steps would skip.
  constexpr int kSamples = 20;
  double best_d2 = kInf, best_s = m.length_m;
  for (int i = 1; i <= kSamples; ++i) {
    const double s = m.length_m * i / kSamples, k = m.curvature;
    const Pose2 p = k == 0.0
                        ? compose(start, s, 0.0, 0.0)
                        : compose(start, fm::sin(k * s) / k, (1.0 - fm::cos(k * s)) / k, k * s);
    const double d2 = (p.x - goal.x) * (p.x - goal.x) + (p.y - goal.y) * (p.y - goal.y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s;
    }
  }
  if (best_d2 <= goal.tolerance_m * goal.tolerance_m) m.length_m = best_s;
  return m;
}

CycleResult Planner::plan(const CycleInput& in, Clock& clock) {
  CycleResult out;
  CycleStats& st = out.stats;
  double t0 = clock.now_s();
  std::uint32_t cycles0 = 0, instructions0 = 0;
  const bool counting = clock.counters(cycles0, instructions0);
  auto lap = [&](int phase) {
    const double t = clock.now_s();
    st.phase_s[phase] = t - t0;
    t0 = t;
    std::uint32_t cycles = 0, instructions = 0;
    if (!counting || !clock.counters(cycles, instructions)) return;
    st.phase_cycles[phase] = cycles - cycles0;  // modulo 2^32, as the counters wrap
    st.phase_instructions[phase] = instructions - instructions0;
    cycles0 = cycles;
    instructions0 = instructions;
  };

  const Pose2& start = in.plan_from;
  map_.recentre(start.x, start.y);
  st.map = map_.fold(in.points, in.point_count, in.pose);
  lap(kPhaseMap);

  // The app refuses to boot with the learned heuristic on and no model (load_model_file).
  const LearnedLayer* learned = p_.learned.enabled && learned_.loaded() ? &learned_ : nullptr;
  if (learned) learned_.infer(map_);
  lap(kPhaseHeuristic);

  costmap_.recentre(start.x, start.y);
  const GradientLayer* gradient = nullptr;
  if (p_.gradient.enabled) {
    gradient_.compute_gsq(map_);
    gradient = &gradient_;
  }
  st.costmap = costmap_.update(map_, gradient, learned, in.keep_out);
  lap(kPhaseTerrain);

  const double dx = in.goal.x - start.x, dy = in.goal.y - start.y;
  if (std::sqrt(dx * dx + dy * dy) <= in.goal.tolerance_m) {
    out.outcome = CycleOutcome::kGoalReached;
    return out;
  }
  st.dijkstra_expanded = ctg_.compute(costmap_, in.goal, p_.ranking.base_s_per_m());
  st.ranking = ranking_.rank(costmap_, ctg_, learned, start, in.current_curvature, in.goal);
  lap(kPhaseRanking);

  reset_memo();
  double best = kInf;
  for (int i = 0; i < ranking_.count(); ++i) {
    const RankedPath& rp = ranking_.at(i);
    if (std::isinf(rp.cost)) break;  // the rest sample lethal costmap cells
    if (st.ace_evaluations >= p_.search.max_evaluations) break;
    const PathId id = ranking_.path(rp.index);
    double ace_cost = 0.0;
    ++st.paths_evaluated;
    if (evaluate_path(id, start, in.goal, &ace_cost, st)) {
      ++st.paths_feasible;
      if (rp.cost + ace_cost < best) {
        best = rp.cost + ace_cost;
        out.path = id;
        out.selected_rank = i;
        out.rank_cost = rp.cost;
        out.ace_cost = ace_cost;
      }
    }
    const bool have = out.selected_rank >= 0;
    if (have && (p_.search.first_feasible || st.ace_evaluations >= p_.search.min_evaluations))
      break;
  }
  if (out.selected_rank >= 0) {
    out.outcome = CycleOutcome::kPathFound;
    out.maneuver = first_maneuver(out.path, start, in.goal);
  }
  lap(kPhaseAce);
  return out;
}

int Planner::path_poses(const PathId& id, const Pose2& start, Pose2* out, int max) const {
  Pose2 buf[kMaxArcSteps > 64 ? kMaxArcSteps : 64];
  int count = 0;
  auto append = [&](const Pose2* p, int n) {
    for (int k = 0; k < n && count < max; ++k) out[count++] = p[k];
  };
  append(buf, tree_.turn_ace_poses(id.turn, start, buf));
  Pose2 at = tree_.turn_end(id.turn, start);
  for (int level = 0; level < tree_.depth(); ++level) {
    append(buf, tree_.arc_poses(id.arc[level], at, 0, buf));
    at = tree_.arc_end(id.arc[level], at);
  }
  return count;
}

}  // namespace rp::flight
