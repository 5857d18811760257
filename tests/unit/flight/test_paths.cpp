#include <gtest/gtest.h>

#include <cmath>

#include "flight/math/fmath.hpp"
#include "flight/paths/path_tree.hpp"

namespace rp::flight {

namespace {
const double kDeg = fm::kPi / 180.0;
}

TEST(PathTree, TreeSizesMatchThePaper) {
  EXPECT_EQ(PathTree(PathTreeParams::baseline(), 0.25, 10, 0.5).path_count(), 1694);
  EXPECT_EQ(PathTree(PathTreeParams::broad(), 0.25, 10, 0.5).path_count(), 4050);
  const PathTree deep(PathTreeParams::deep(), 0.25, 10, 0.5);
  EXPECT_EQ(deep.path_count(), 1694);
  EXPECT_EQ(deep.depth(), 3);
}

TEST(PathTree, StraightSixMetrePathHas24AcePoses) {
  const PathTree t(PathTreeParams::baseline(), 0.25, 10, 0.5);
  Pose2 poses[64];
  EXPECT_EQ(t.turn_ace_poses(0, Pose2{}, poses), 0);  // turn 0: nothing to evaluate
  const int n1 = t.arc_poses(0, Pose2{}, 0, poses);
  const Pose2 mid = t.arc_end(0, Pose2{});
  const int n2 = t.arc_poses(0, mid, 0, poses);
  EXPECT_EQ(n1 + n2, 24);
  EXPECT_NEAR(poses[n2 - 1].x, 6.0, 1e-12);
  EXPECT_NEAR(poses[n2 - 1].y, 0.0, 1e-12);
}

TEST(PathTree, TurnsAreSampledEveryTenDegrees) {
  const PathTree t(PathTreeParams::baseline(), 0.25, 10, 0.5);
  Pose2 poses[64];
  int total = 0;
  for (int i = 0; i < t.turns(); ++i) total += t.turn_ace_poses(i, Pose2{}, poses);
  // 0, ±10, ±20, ±30, ±45, ±60, ±90, 180 → 0+2·(1+2+3+5+6+9)+18
  EXPECT_EQ(total, 70);
  const int n = t.turn_ace_poses(7, Pose2{}, poses);  // +45
  ASSERT_EQ(n, 5);
  EXPECT_NEAR(poses[3].heading, 40 * kDeg, 1e-12);
  EXPECT_NEAR(poses[4].heading, 45 * kDeg, 1e-12);
}

TEST(PathTree, ArcEndsAtTheAnalyticPose) {
  const PathTree t(PathTreeParams::baseline(), 0.25, 10, 0.5);
  const int a = 9;  // +60 deg over 3 m
  const double k = 60 * kDeg / 3.0;
  Pose2 start{1.0, -2.0, 30 * kDeg};
  const Pose2 e = t.arc_end(a, start);
  // Centre of the turning circle is 1/k to the left of the start.
  const double cx = start.x - fm::sin(start.heading) / k, cy = start.y + fm::cos(start.heading) / k;
  EXPECT_NEAR(e.heading, 90 * kDeg, 1e-12);
  EXPECT_NEAR(e.x, cx + fm::sin(e.heading) / k, 1e-9);
  EXPECT_NEAR(e.y, cy - fm::cos(e.heading) / k, 1e-9);
  EXPECT_NEAR(t.curvature(a), k, 1e-15);
}

TEST(PathTree, BroadTreeAddsFourChoicesPerLevel) {
  const PathTreeParams b = PathTreeParams::broad();
  EXPECT_EQ(b.n_turns, 14 + 4);
  EXPECT_EQ(b.n_arcs, 11 + 4);
}

}  // namespace rp::flight
