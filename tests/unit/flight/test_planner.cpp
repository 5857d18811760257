#include <gtest/gtest.h>

#include <cmath>

#include "flight/app/cycle_record.hpp"
#include "flight/math/fmath.hpp"
#include "flight/planner/planner.hpp"
#include "map_fixture.hpp"

namespace rp::flight {

namespace {
const double kDeg = fm::kPi / 180.0;

CycleResult plan_on(const test::HeightFn& h, PlannerParams p, double gx, double gy,
                    Planner** keep = nullptr) {
  ParamError err;
  EXPECT_TRUE(validate(p, err)) << err.message;
  static std::vector<Point3f> pts;
  pts = test::cloud(h, 0.05 * p.map.size_cells - 0.1);
  auto* planner = new Planner(p);
  CycleInput in;
  in.points = pts.data();
  in.point_count = static_cast<int>(pts.size());
  in.goal = {gx, gy, 1.0};
  NullClock clock;
  CycleResult r = planner->plan(in, clock);
  if (keep)
    *keep = planner;
  else
    delete planner;
  return r;
}
}  // namespace

TEST(Planner, FlatGroundStraightAheadDrivesTheFirstMetreStraight) {
  const CycleResult r = plan_on([](double, double) { return 0.0; }, PlannerParams{}, 20, 0);
  EXPECT_EQ(r.outcome, CycleOutcome::kPathFound);
  EXPECT_EQ(r.stats.ranking.paths_ranked, 1694);
  EXPECT_EQ(r.maneuver.kind, Maneuver::Kind::kArc);
  EXPECT_EQ(r.maneuver.curvature, 0.0);
  EXPECT_EQ(r.maneuver.length_m, 1.0);
  EXPECT_EQ(r.selected_rank, 0);
  // The stop rule: feasible and at least M = 250 evaluations.
  EXPECT_GE(r.stats.ace_evaluations, 250);
  EXPECT_LT(r.stats.ace_evaluations, 250 + 24);
}

TEST(Planner, FirstFeasibleStopsAtTheFirstValidatedPath) {
  PlannerParams p;
  p.search.first_feasible = true;
  const CycleResult r = plan_on([](double, double) { return 0.0; }, p, 20, 0);
  EXPECT_EQ(r.stats.ace_evaluations, 24);  // one straight 6 m path
  EXPECT_EQ(r.stats.paths_evaluated, 1);
}

TEST(Planner, WholeBaselineTreeCostsOver22ThousandAceCalls) {
  // The paper: evaluating the entire tree "would call ACE over 22 thousand times". With shared
  // prefixes evaluated once: 70 turn poses + 154 × 12 + 1694 × 12 = 22246.
  PlannerParams p;
  p.search.min_evaluations = 1000000;
  p.search.max_evaluations = 1000000;
  const CycleResult r = plan_on([](double, double) { return 0.0; }, p, 20, 0);
  EXPECT_EQ(r.stats.ace_evaluations, 22246);
  EXPECT_EQ(r.stats.paths_feasible, 1694);
}

TEST(Planner, BroadTreeRanks4050Paths) {
  PlannerParams p;
  p.tree = PathTreeParams::broad();
  const CycleResult r = plan_on([](double, double) { return 0.0; }, p, 20, 0);
  EXPECT_EQ(r.stats.ranking.paths_ranked, 4050);
  EXPECT_EQ(r.outcome, CycleOutcome::kPathFound);
}

TEST(Planner, DeepTreeRanks1694NineMetrePaths) {
  PlannerParams p;
  p.tree = PathTreeParams::deep();
  p.map.size_cells = 240;  // 9 m horizon + the wheel boxes needs a 24 m map
  p.search.first_feasible = true;
  const CycleResult r = plan_on([](double, double) { return 0.0; }, p, 20, 0);
  EXPECT_EQ(r.stats.ranking.paths_ranked, 1694);
  EXPECT_EQ(r.stats.ace_evaluations, 36);  // one straight 9 m path
}

TEST(Planner, GoalBehindTurnsInPlaceFirst) {
  const CycleResult r = plan_on([](double, double) { return 0.0; }, PlannerParams{}, -20, 0);
  EXPECT_EQ(r.outcome, CycleOutcome::kPathFound);
  EXPECT_EQ(r.maneuver.kind, Maneuver::Kind::kTurn);
  EXPECT_NEAR(std::fabs(r.maneuver.turn_rad), 30 * kDeg, 1e-12);  // first 30 deg of the turn
}

TEST(Planner, WallAheadLeavesNoFeasiblePath) {
  // A 1 m wall all around beyond 1.5 m: every path crosses it.
  const CycleResult r = plan_on(
      [](double x, double y) {
        return std::sqrt((x) * (x) + (y) * (y)) > 2.8 && std::sqrt((x) * (x) + (y) * (y)) < 3.6
                   ? 1.0
                   : 0.0;
      },
      PlannerParams{}, 20, 0);
  EXPECT_EQ(r.outcome, CycleOutcome::kNoFeasiblePath);
  EXPECT_EQ(r.maneuver.kind, Maneuver::Kind::kNone);
}

TEST(Planner, RockStraightAheadIsAvoided) {
  // A 0.5 m tall block 3 m ahead: whether the costmap ranks the straight path down or ACE rejects
  // it, the selected path must keep the rover's body (half-width 1.35 m) off the block.
  const auto rock = [](double x, double y) {
    return std::fabs(x - 3.0) < 0.3 && std::fabs(y) < 0.3 ? 0.5 : 0.0;
  };
  Planner* planner = nullptr;
  const CycleResult r = plan_on(rock, PlannerParams{}, 20, 0, &planner);
  ASSERT_EQ(r.outcome, CycleOutcome::kPathFound);
  Pose2 poses[256];
  const int n = planner->path_poses(r.path, Pose2{}, poses, 256);
  double closest = 1e9;
  for (int i = 0; i < n; ++i)
    closest = std::fmin(closest,
                        std::sqrt((poses[i].x - 3) * (poses[i].x - 3) + poses[i].y * poses[i].y));
  delete planner;
  EXPECT_GT(closest, 1.3);
}

TEST(Planner, StepThroughTheGoalCircleStopsClosestToTheGoal) {
  // A tree of one straight path; the goal 0.9 m to the side of its 0.6 m point, tolerance 1 m:
  // the 1 m step would pass the goal, so it stops at 0.6 m, inside the circle.
  PlannerParams p;
  p.tree.n_turns = 1;
  p.tree.n_arcs = 1;
  const CycleResult r = plan_on([](double, double) { return 0.0; }, p, 0.6, 0.9);
  ASSERT_EQ(r.outcome, CycleOutcome::kPathFound);
  EXPECT_EQ(r.maneuver.kind, Maneuver::Kind::kArc);
  EXPECT_NEAR(r.maneuver.length_m, 0.6, 1e-12);
  // Far goals keep the full 1 m step.
  EXPECT_EQ(plan_on([](double, double) { return 0.0; }, p, 20, 0).maneuver.length_m, 1.0);
}

TEST(Planner, NearGoalIsRankedByReachingItNotByWherePathsEnd) {
  // Goal 3 m to the left: every 6 m path ends beyond it. The best-ranked path must pass through
  // the goal circle (ranking by the end point alone made the rover circle the goal).
  Planner* planner = nullptr;
  const CycleResult r =
      plan_on([](double, double) { return 0.0; }, PlannerParams{}, 0.0, 3.0, &planner);
  ASSERT_EQ(r.outcome, CycleOutcome::kPathFound);
  Pose2 poses[256];
  const int n = planner->path_poses(planner->ranking().path(planner->ranking().at(0).index),
                                    Pose2{}, poses, 256);
  double closest = 1e9;
  for (int i = 0; i < n; ++i)
    closest = std::fmin(closest,
                        std::sqrt(poses[i].x * poses[i].x + (poses[i].y - 3) * (poses[i].y - 3)));
  delete planner;
  EXPECT_LE(closest, 1.0);
}

TEST(Planner, AceStopsAtTheGoalCircle) {
  // Flat ground mapped only to x = 4.5 m; the goal at 2.5 m. Every 6 m path runs off the map, but
  // the rover stops at the goal (the straight path's closest approach, x = 2.5 m, its front wheel
  // box reaching x = 4.2 m): ACE judges the poses up to there, so the straight path is feasible
  // and chosen.
  PlannerParams p;
  ParamError err;
  ASSERT_TRUE(validate(p, err)) << err.message;
  std::vector<Point3f> pts;
  for (const Point3f& q : test::cloud([](double, double) { return 0.0; }, 7.9))
    if (q.x > -2.5f && q.x < 4.5f && std::fabs(q.y) < 2.5f) pts.push_back(q);
  Planner planner(p);
  CycleInput in;
  in.points = pts.data();
  in.point_count = static_cast<int>(pts.size());
  in.goal = {2.5, 0.0, 1.0};
  NullClock clock;
  const CycleResult r = planner.plan(in, clock);
  ASSERT_EQ(r.outcome, CycleOutcome::kPathFound);
  EXPECT_EQ(r.maneuver.kind, Maneuver::Kind::kArc);
  EXPECT_EQ(r.maneuver.curvature, 0.0);
  // Far goals on the same map find nothing: their paths must be safe to their end.
  in.goal = {20.0, 0.0, 1.0};
  EXPECT_EQ(planner.plan(in, clock).outcome, CycleOutcome::kNoFeasiblePath);
}

TEST(Planner, GoalWithinToleranceIsReached) {
  const CycleResult r = plan_on([](double, double) { return 0.0; }, PlannerParams{}, 0.5, 0);
  EXPECT_EQ(r.outcome, CycleOutcome::kGoalReached);
}

TEST(Planner, GradientHeuristicRunsAndKeepsTheTreeSize) {
  PlannerParams p;
  p.gradient.enabled = true;
  const auto bumpy = [](double x, double y) { return 0.05 * fm::sin(3 * x) * fm::cos(2 * y); };
  const CycleResult r = plan_on(bumpy, p, 20, 0);
  EXPECT_EQ(r.stats.ranking.paths_ranked, 1694);
  EXPECT_EQ(r.outcome, CycleOutcome::kPathFound);
}

TEST(Params, ValidationNamesTheField) {
  PlannerParams p;
  p.ace.max_tilt_deg = 120;
  ParamError err;
  EXPECT_FALSE(validate(p, err));
  EXPECT_STREQ(err.message, "ace.max_tilt_deg = 120 is outside [1, 89] deg");
  PlannerParams q;
  q.search.min_evaluations = 10;
  q.search.max_evaluations = 5;
  ParamError err2;
  EXPECT_FALSE(validate(q, err2));
  EXPECT_STREQ(err2.message, "search: max_evaluations must be >= min_evaluations");
}

TEST(CycleRecord, RoundTripsBitExactly) {
  CycleRecord rec;
  rec.params.tree = PathTreeParams::broad();
  rec.params.gradient.enabled = true;
  rec.pose = {1.5, -2.25, 0.3};
  rec.goal = {40, 3, 0.5};
  rec.keep_out.n = 1;
  rec.keep_out.zone[0].n = 3;
  rec.keep_out.zone[0].x[1] = 1.0;
  rec.keep_out.zone[0].y[2] = 1.0;
  rec.points = {{1.0f, 2.0f, 0.125f}, {-3.0f, 0.5f, -1e-7f}};
  const auto bytes = encode_record(rec);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RPCY");
  CycleRecord back;
  std::string err;
  ASSERT_TRUE(decode_record(bytes.data(), bytes.size(), back, err)) << err;
  EXPECT_EQ(back.params.tree.n_arcs, 15);
  EXPECT_TRUE(back.params.gradient.enabled);
  EXPECT_EQ(back.pose.heading, 0.3);
  EXPECT_EQ(back.keep_out.zone[0].n, 3);
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.points[1].z, -1e-7f);
  EXPECT_EQ(encode_record(back), bytes);
}

TEST(CycleRecord, CorruptionIsRejectedWithWhereItHappened) {
  CycleRecord rec;
  rec.points = {{1.0f, 2.0f, 0.125f}};
  auto bytes = encode_record(rec);
  std::string err;
  CycleRecord back;
  auto truncated = bytes;
  truncated.resize(bytes.size() - 5);
  EXPECT_FALSE(decode_record(truncated.data(), truncated.size(), back, err));
  EXPECT_NE(err.find("point count"), std::string::npos) << err;
  auto renamed = bytes;
  renamed[11] ^= 0x20;  // magic, version, "map" section name, then the first field name
  err.clear();
  EXPECT_FALSE(decode_record(renamed.data(), renamed.size(), back, err));
  EXPECT_NE(err.find("parameter map."), std::string::npos) << err;
  auto bad_magic = bytes;
  bad_magic[0] = 'X';
  err.clear();
  EXPECT_FALSE(decode_record(bad_magic.data(), bad_magic.size(), back, err));
  EXPECT_NE(err.find("magic"), std::string::npos);
}

}  // namespace rp::flight
