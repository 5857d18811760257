// ACE against hand-computed cases (FACTS §2-3 geometry).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "flight/ace/ace.hpp"
#include "flight/math/fmath.hpp"
#include "map_fixture.hpp"

namespace rp::flight {

namespace {
const double kDeg = fm::kPi / 180.0;
const RoverGeometry kRover;

// ACE as the planner runs it: the plane from the costmap's 2 m fit at the pose.
AceResult ace_on(const test::HeightFn& h, AceParams p = {}, Pose2 pose = {}) {
  Heightmap map(MapParams{});
  test::fill(map, h);
  const Costmap costmap = test::costmap_of(map);
  return Ace(p, kRover).evaluate(map, costmap.plane_at(pose.x, pose.y), pose);
}
}  // namespace

TEST(SideKinematics, NominalHeightsGiveTheNominalLinkage) {
  const SideKinematics k(kRover);
  const double r = kRover.wheel_radius_m;
  const SideState s = k.solve(r, r, r);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.rocker_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.bogie_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.pivot_z_m, kRover.rocker_pivot_z_m, 1e-12);
  EXPECT_NEAR(s.pivot_x_m, kRover.rocker_pivot_x_m, 1e-12);
}

TEST(SideKinematics, RigidlyRotatedHeightsGiveThatPitch) {
  // Axle heights of the whole side rotated by 12 deg about the origin: the linkage must come out
  // undeflected and pitched by exactly 12 deg.
  const SideKinematics k(kRover);
  const double th = 12 * kDeg, r = kRover.wheel_radius_m;
  auto z = [&](double x) { return x * fm::sin(th) + r * fm::cos(th); };
  const SideState s = k.solve(z(kRover.front_x_m), z(kRover.middle_x_m), z(kRover.rear_x_m));
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.rocker_rad, th, 1e-12);
  EXPECT_NEAR(s.bogie_rad, 0.0, 1e-12);
  const double px = kRover.rocker_pivot_x_m, pz = kRover.rocker_pivot_z_m;
  EXPECT_NEAR(s.pivot_z_m, px * fm::sin(th) + pz * fm::cos(th), 1e-12);
}

TEST(SideKinematics, MiddleWheelOnAStepByHand) {
  // Middle wheel up h = 0.20 m, front and rear on flat ground.
  const SideKinematics k(kRover);
  const double h = 0.20, r = kRover.wheel_radius_m;
  const SideState s = k.solve(r, r + h, r);
  ASSERT_TRUE(s.valid);
  // Bogie: rear → middle axle is 1.075 m long; it tips up by asin(h / 1.075).
  const double beta = fm::asin(h / 1.075);
  // Its pivot (0.625 m ahead of, 0.4005 m above the rear axle) rotates with it.
  const double bz = r + 0.625 * fm::sin(beta) + 0.4005 * fm::cos(beta);
  // Rocker: bogie pivot → front axle, 1.6833 m nominally at atan2(-0.4005, 1.635).
  const double lr = std::sqrt((1.635) * (1.635) + (0.4005) * (0.4005));
  const double rocker = fm::asin((r - bz) / lr) - fm::atan2(-0.4005, 1.635);
  EXPECT_NEAR(beta / kDeg, 10.7222, 1e-3);  // the numbers, for a reader checking by hand
  EXPECT_NEAR(rocker / kDeg, -3.8646, 1e-3);
  EXPECT_NEAR(s.rocker_rad, rocker, 1e-12);
  EXPECT_NEAR(s.bogie_rad, beta - rocker, 1e-12);
}

TEST(SideKinematics, UnreachableHeightsAreInvalid) {
  const SideKinematics k(kRover);
  EXPECT_FALSE(k.solve(0.26, 1.5, 0.26).valid);  // middle 1.24 m above rear: beyond the bogie
}

// The roll of articulation range `level` (0 = narrowest): (level + 1) / kTravelLevels of the
// widest (ace.hpp).
double range_roll_rad(int level) {
  return AceParams{}.box_roll_deg * (level + 1) / Ace::kTravelLevels * kDeg;
}

// The pivots' largest height difference from wheels resting on ground `dz` apart across the
// track, with the boxes of range `level`: a wheel rolled up to φ off the plane has its axle
// between r and r·cos φ + w/2·sin φ above the ground it rests on.
double roll_bound_deg(double dz, int level = 0) {
  const double phi = range_roll_rad(level), r = kRover.wheel_radius_m;
  const double above = r * fm::cos(phi) + 0.5 * kRover.wheel_width_m * fm::sin(phi);
  const double track = 2.0 * (2 * 1.0625 + 1.1845) / 3.0;  // mean wheel track, 2.2067 m
  return fm::atan((dz + above - r) / track) / kDeg;
}

// The narrowest articulation range whose roll holds the roll bound its own boxes give.
int kept_level(double dz) {
  for (int level = 0; level < Ace::kTravelLevels; ++level)
    if (roll_bound_deg(dz, level) <= range_roll_rad(level) / kDeg) return level;
  return -1;
}

TEST(Ace, FlatGroundIsSafeWithTheHandComputedBounds) {
  AceParams p;
  p.perception_margin_m = 0.0;
  const AceResult r = ace_on([](double, double) { return 0.0; }, p);
  ASSERT_TRUE(r.feasible()) << to_string(r.verdict);
  EXPECT_EQ(r.plane_tilt_deg, 0.0);
  EXPECT_EQ(r.wheel_drop_max_m, 0.0);
  // The narrowest range (roll 12°/4 = 3°): atan((0.2625·cos 3° + 0.165·sin 3° − 0.2625) / 2.2067)
  // = 0.2149 deg.
  ASSERT_EQ(kept_level(0.0), 0);
  EXPECT_NEAR(r.roll_max_deg, roll_bound_deg(0.0, 0), 1e-9);
  EXPECT_NEAR(r.roll_max_deg, 0.2149, 1e-4);
  EXPECT_LT(r.tilt_max_deg, 1.0);
  EXPECT_LT(r.rocker_max_deg, 1.0);
  EXPECT_NEAR(r.clearance_min_m, kRover.belly_clearance_m, 0.02);
}

TEST(Ace, PerceptionMarginWidensTheBoundsConservatively) {
  const AceResult r = ace_on([](double, double) { return 0.0; });
  ASSERT_TRUE(r.feasible());
  EXPECT_GT(r.tilt_max_deg, 0.0);
  EXPECT_LT(r.tilt_max_deg, 3.0);
  EXPECT_LT(r.clearance_min_m, kRover.belly_clearance_m);
  EXPECT_GT(r.clearance_min_m, kRover.belly_clearance_m - 0.1);
}

TEST(Ace, PlaneOfKnownSlopeBoundsTiltFromAboveAndTightly) {
  // On a plane, every height off the plane is 0: the bounds come only from what a wheel rolled
  // off the plane could do (its axle up to r·cos φ + w/2·sin φ above a contact, φ = 15 deg, vs r:
  // 0.0337 m of spread per wheel), so the world tilt is the slope plus about a degree, and the
  // wheel drop is 0 (it was 0.30·tan(slope) in the world-vertical frame).
  for (double deg : {5.0, 10.0, 20.0, 25.0}) {
    AceParams p;
    p.perception_margin_m = 0.0;
    const double g = fm::tan(deg * kDeg);
    const AceResult pitch = ace_on([&](double x, double) { return g * x; }, p);
    ASSERT_TRUE(pitch.feasible()) << deg << " " << to_string(pitch.verdict);
    EXPECT_NEAR(pitch.plane_tilt_deg, deg, 1e-4);
    EXPECT_GE(pitch.pitch_max_deg, deg - 1e-9);
    EXPECT_LT(pitch.pitch_max_deg, deg + 1.5);
    EXPECT_GE(pitch.tilt_max_deg, deg - 1e-9);
    EXPECT_LT(pitch.tilt_max_deg, deg + 2.0);
    EXPECT_LT(pitch.wheel_drop_max_m, 1e-5);
    const AceResult roll = ace_on([&](double, double y) { return g * y; }, p);
    ASSERT_TRUE(roll.feasible()) << deg;
    EXPECT_GE(roll.roll_max_deg, deg - 1e-9);
    EXPECT_LT(roll.roll_max_deg, deg + 1.5);
    EXPECT_GE(roll.tilt_max_deg, deg - 1e-9);
  }
}

TEST(Ace, UniformPlanesAreFeasibleAtEveryHeadingUpTo25DegAndTiltInfeasibleFrom31) {
  for (double deg : {15.0, 25.0, 31.0, 35.0}) {
    const double g = fm::tan(deg * kDeg);
    for (int k = 0; k < 8; ++k) {
      const AceResult r = ace_on([&](double x, double y) { return g * (0.6 * x + 0.8 * y); }, {},
                                 {0, 0, k * 45 * kDeg});
      if (deg <= 25.0)
        EXPECT_TRUE(r.feasible()) << deg << " deg, heading " << 45 * k << ": "
                                  << to_string(r.verdict);
      else
        EXPECT_EQ(r.verdict, AceVerdict::kTilt) << deg << " deg, heading " << 45 * k;
    }
  }
}

TEST(Ace, HeightsAreMeasuredPerpendicularToThePlane) {
  // A block 0.30 m tall (vertically) on a 20 deg slope stands 0.30·cos 20° = 0.2819 m off the
  // plane. Under the left front wheel only, its top face (0.6 m square) covers the whole box on
  // the plane axes, so the front wheel's box holds the block's top and the slope around it: the
  // drop is the block's perpendicular height.
  AceParams p;
  p.perception_margin_m = 0.0;
  p.max_wheel_drop_m = 1.0;
  const double g = fm::tan(20 * kDeg);
  const double fx = kRover.front_x_m, fy = kRover.front_rear_y_m;
  const AceResult r = ace_on(
      [&](double x, double y) {
        return g * x + ((std::fabs(x - fx) < 0.2 && std::fabs(y - fy) < 0.1) ? 0.30 : 0.0);
      },
      p);
  EXPECT_NEAR(r.plane_tilt_deg, 20.0, 0.5);  // the block barely moves the 2 m fit
  EXPECT_NEAR(r.wheel_drop_max_m, 0.30 * fm::cos(20 * kDeg), 0.01);
}

TEST(Ace, UniformlyRaisedSideGivesTheRollComputedByHand) {
  // Left side 0.1 m higher than the right, measured from the level plane: in the narrowest range
  // (roll 3°) the pivots differ by at most 0.1 + (0.2625·cos 3° + 0.165·sin 3° − 0.2625) m across
  // the 2.2067 m track, a roll of atan(0.10828 / 2.2067) = 2.809 deg, which that range holds.
  AceParams p;
  p.perception_margin_m = 0.0;
  Heightmap map(MapParams{});
  test::fill(map, [](double, double y) { return y > 0 ? 0.1 : 0.0; });
  const AceResult r = Ace(p, kRover).evaluate(map, TerrainPlane{}, Pose2{});
  ASSERT_TRUE(r.feasible());
  ASSERT_EQ(kept_level(0.1), 0);
  // Heights are stored as floats: 0.1f differs from 0.1 by 1.5e-9 m.
  EXPECT_NEAR(r.roll_max_deg, roll_bound_deg(0.1, 0), 1e-6);
  EXPECT_NEAR(r.roll_max_deg, 2.809, 1e-3);
  // A 0.2 m side step needs a wider range than the narrowest.
  const int wide = kept_level(0.2);
  ASSERT_GT(wide, 0);
  test::fill(map, [](double, double y) { return y > 0 ? 0.2 : 0.0; });
  const AceResult step = Ace(p, kRover).evaluate(map, TerrainPlane{}, Pose2{});
  ASSERT_TRUE(step.feasible()) << to_string(step.verdict);
  EXPECT_NEAR(step.roll_max_deg, roll_bound_deg(0.2, wide), 1e-6);
  EXPECT_EQ(r.plane_tilt_deg, 0.0);
}

TEST(Ace, StepUnderOneWheelBoundsContainTheHandComputedState) {
  // A 0.20 m block under the left middle wheel only.
  AceParams p;
  p.perception_margin_m = 0.0;
  const double h = 0.20;
  const AceResult r = ace_on(
      [&](double x, double y) { return (std::fabs(x) < 0.6 && y > 0.5 && y < 1.8) ? h : 0.0; }, p);
  ASSERT_TRUE(r.feasible()) << to_string(r.verdict);
  const SideKinematics k(kRover);
  const double rr = kRover.wheel_radius_m;
  const SideState up = k.solve(rr, rr + h, rr);
  EXPECT_GE(r.bogie_max_deg + 1e-9, std::fabs(up.bogie_rad) / kDeg);
  EXPECT_GE(r.rocker_max_deg + 1e-9, 0.5 * std::fabs(up.rocker_rad) / kDeg);
  // The middle wheel's box reaches past the block (the bogie swings the axle along the heading),
  // so the drop is the block plus the fitted plane's tilt across the box (the block tilts the fit).
  EXPECT_GT(r.wheel_drop_max_m, h * 0.9);
  EXPECT_LT(r.wheel_drop_max_m, h + 0.03);
  EXPECT_GT(r.bogie_max_deg, 10.0);
}

TEST(Ace, RockTallerThanTheClearanceUnderTheBellyIsInfeasible) {
  // A 0.4 m rock between the wheels under the belly (clearance 0.60 - 0.40 < 0.25 m limit).
  const AceResult r = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.40 : 0.0;
  });
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.verdict, AceVerdict::kClearance);
  EXPECT_TRUE(std::isinf(r.cost));
  // A low one passes.
  const AceResult low = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.20 : 0.0;
  });
  EXPECT_TRUE(low.feasible());
  EXPECT_NEAR(low.clearance_min_m, 0.60 - 0.20 - 2 * 0.015, 0.05);
}

// The belly's patches are built three ways, whichever costs least (flight/ace/ace.cpp,
// patches_above): a few high cells spread one by one, many binned and spread by a running maximum,
// and, where the pan's reach holds more cells than ACE keeps, a second scan. Each must give the
// clearance worked out by hand: the pan 0.60 m up, the ground's height, two perception margins.
TEST(Ace, BellyClearanceComesOutTheSameWhateverBuildsThePatches) {
  const double expected = 0.60 - 0.20 - 2 * 0.015;
  // One 0.5 m wide, 0.20 m tall block under the middle: few cells above the cut.
  const AceResult block = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.20 : 0.0;
  });
  ASSERT_TRUE(block.feasible()) << to_string(block.verdict);
  EXPECT_NEAR(block.clearance_min_m, expected, 0.01);
  // A 0.20 m plateau under the whole pan, between the wheels: most cells above the cut. The pan's
  // ends, tilted within the narrowest articulation range (pitch 3°, 0.95 m from the middle), come
  // up to 5 cm closer to it.
  const AceResult plateau = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.75 && std::fabs(y) < 0.45) ? 0.20 : 0.0;
  });
  ASSERT_TRUE(plateau.feasible()) << to_string(plateau.verdict);
  EXPECT_LT(plateau.clearance_min_m, expected);
  EXPECT_GT(plateau.clearance_min_m, expected - 0.05);
  // The block on a 2.5 cm map: about 6000 cells within the pan's reach, more than ACE keeps.
  MapParams fine;
  fine.cell_m = 0.025;
  fine.size_cells = 480;
  Heightmap map(fine);
  test::fill(
      map,
      [](double x, double y) {
        return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.20 : 0.0;
      },
      5.9);
  const Costmap costmap = test::costmap_of(map);
  const AceResult on_fine = Ace(AceParams{}, kRover).evaluate(map, costmap.plane_at(0, 0), {});
  ASSERT_TRUE(on_fine.feasible()) << to_string(on_fine.verdict);
  EXPECT_NEAR(on_fine.clearance_min_m, expected, 0.01);
}

// box_heights against every cell of the map: on ground within max_relief_m of the plane, a scan
// must find exactly the cells whose span meets each box, whatever the heading and slope, and
// nested boxes scanned together (as ACE scans three articulation ranges) must come out as each
// scanned alone. The window once missed cells at a box's edge (centre outside the box, span over
// it): 221 of these checks failed on that code.
TEST(Ace, BoxScansFindEveryCellWhoseSpanMeetsTheBox) {
  Heightmap map(MapParams{});
  test::fill(map, [](double x, double y) {
    return 0.04 * x - 0.02 * y + 0.12 * fm::sin(3.1 * x) * fm::cos(2.3 * y);
  });
  map.at(75, 83) = Heightmap::unknown();  // unknown cells count at the plane point's height
  const double relief = AceParams{}.max_relief_m;
  const double h = map.cell_m();
  int checked = 0;
  for (int i = 0; i < 96; ++i) {
    const Pose2 pose{0.3 * fm::sin(1.7 * i), 0.2 * fm::cos(2.9 * i), 0.37 * i};
    // Level planes too: there the window has no relief margin to hide a short edge in.
    const double sx = i % 2 == 0 ? 0.0 : 0.04 * fm::cos(0.9 * i), sy = i % 3 == 0 ? 0.0 : -0.02;
    const TerrainPlane plane{sx * pose.x + sy * pose.y, sx, sy};
    const PlaneFrame f(plane, pose);
    // Box centres at many places against the grid.
    const double cu = 0.6 + 0.013 * i, cv = -0.5 + 0.029 * (i % 7);
    BoxShape shapes[3];
    for (int k = 0; k < 3; ++k)
      shapes[k] = {cu, cv, 0.30 + 0.06 * k, 0.20 + 0.05 * k, 0.18 - 0.03 * k, 0.10 - 0.03 * k};
    BoxHeights together[3];
    box_heights(map, f, shapes, 3, relief, together);
    // The reference: every cell, its place from the box's centre on the plane, the same sums.
    const double px = f.ox + cu * f.ex[0] + cv * f.ey[0];
    const double py = f.oy + cu * f.ex[1] + cv * f.ey[1];
    const double pz = f.oz + cu * f.ex[2] + cv * f.ey[2];
    const double gu = 0.5 * h * (std::fabs(f.ex[0]) + std::fabs(f.ex[1]));
    const double gv = 0.5 * h * (std::fabs(f.ey[0]) + std::fabs(f.ey[1]));
    for (int k = 0; k < 3; ++k) {
      BoxHeights alone;
      box_heights(map, f, &shapes[k], 1, relief, &alone);
      const float inf = std::numeric_limits<float>::infinity();
      BoxHeights want{inf, -inf, -inf, 0, 0};
      for (int iy = 0; iy < map.size(); ++iy)
        for (int ix = 0; ix < map.size(); ++ix) {
          const float z = map.height(ix, iy);
          const double dx = map.cell_x(ix) - px, dy = map.cell_y(iy) - py;
          const double dz = z == z ? double(z) - pz : 0.0;
          const double u = dx * f.ex[0] + dy * f.ex[1] + dz * f.ex[2];
          const double v = dx * f.ey[0] + dy * f.ey[1] + dz * f.ey[2];
          const float w = static_cast<float>(dx * f.n[0] + dy * f.n[1] + dz * f.n[2]);
          // Ground farther off the plane is outside what a scan promises (max_relief_m).
          if (std::fabs(w) > relief) {
            ASSERT_GT(dx * dx + dy * dy, 9.0);  // none of it within 3 m of the boxes
            continue;
          }
          if (std::fabs(u) > shapes[k].half_x + gu || std::fabs(v) > shapes[k].half_y + gv)
            continue;
          ++want.total;
          if (z != z) continue;
          ++want.known;
          want.lo = std::min(want.lo, w);
          want.hi = std::max(want.hi, w);
          if (std::fabs(u) <= shapes[k].inner_half_x - gu &&
              std::fabs(v) <= shapes[k].inner_half_y - gv)
            want.inner_hi = std::max(want.inner_hi, w);
        }
      for (const BoxHeights& got : {alone, together[k]}) {
        EXPECT_EQ(got.total, want.total) << "pose " << i << " box " << k;
        EXPECT_EQ(got.known, want.known) << "pose " << i << " box " << k;
        EXPECT_EQ(got.lo, want.lo) << "pose " << i << " box " << k;
        EXPECT_EQ(got.hi, want.hi) << "pose " << i << " box " << k;
        EXPECT_EQ(got.inner_hi, want.inner_hi) << "pose " << i << " box " << k;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 288);
}

TEST(Ace, GroundJustBeyondThePansEdgeCountsWhereThePanCanMoveOverIt) {
  // A 0.45 m bar across the middle, its cells wholly behind the pan's rear edge (x = -0.895 m)
  // by 5 mm: the pan, free to move back by the origin's slack and the position margin, can stand
  // over it (0.60 - 0.45 < 0.25 m). Farther back, beyond any movement of the pan, it cannot.
  auto bar_at = [](double centre_x) {
    return [centre_x](double x, double y) {
      return std::fabs(x - centre_x) < 0.04 && std::fabs(y) < 0.3 ? 0.45 : 0.0;
    };
  };
  const AceResult near = ace_on(bar_at(-0.95));
  EXPECT_EQ(near.verdict, AceVerdict::kClearance) << to_string(near.verdict);
  const AceResult far = ace_on(bar_at(-1.25));
  EXPECT_TRUE(far.feasible()) << to_string(far.verdict);
}

TEST(Ace, StepBeyondTheWheelDropLimitIsInfeasible) {
  const AceResult r = ace_on([](double x, double) { return x > kRover.front_x_m ? 0.40 : 0.0; });
  EXPECT_EQ(r.verdict, AceVerdict::kWheelDrop);
  const AceResult ok = ace_on([](double x, double) { return x > kRover.front_x_m ? 0.10 : 0.0; });
  EXPECT_TRUE(ok.feasible()) << to_string(ok.verdict);
}

TEST(Ace, UnmappedGroundUnderTheWheelsIsInfeasible) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  EXPECT_EQ(Ace(AceParams{}, kRover).evaluate(map, TerrainPlane{}, Pose2{}).verdict,
            AceVerdict::kUnknownTerrain);
}

TEST(Ace, WheelTravelCoversTheArticulationRange) {
  // With no articulation the axles do not move (the 5 mm slack alone); a rocker rotation of a
  // moves the front axle (1.083 m from the pivot, FACTS §3) along the heading by the chord's
  // projection, at least l·(1 − cos a) and at most l·sin a + l·(1 − cos a).
  const WheelTravel none = wheel_travel(kRover, 0, 0, 0);
  for (int w = 0; w < 3; ++w) EXPECT_NEAR(none.along_m[w], 0.005, 1e-12);
  const double a = 25 * kDeg, l = 1.083;
  const WheelTravel rocker = wheel_travel(kRover, a, 0, 0);
  EXPECT_GT(rocker.along_m[0], l * (1 - fm::cos(a)));
  EXPECT_LT(rocker.along_m[0], l * fm::sin(a) + l * (1 - fm::cos(a)) + 0.006);
  EXPECT_NEAR(rocker.across_m[0], 0.005, 1e-12);  // rotation about the wheel axis
  const WheelTravel roll = wheel_travel(kRover, 0, 0, 15 * kDeg);
  // The axle 0.2625 m above the origin, rolled 15 deg: it moves across by about r·sin 15°.
  EXPECT_GT(roll.across_m[1], kRover.wheel_radius_m * fm::sin(15 * kDeg));
}

TEST(Ace, CostGrowsTowardTheLimits) {
  const AceResult flat = ace_on([](double, double) { return 0.0; });
  const double g = fm::tan(15 * kDeg);
  const AceResult slope = ace_on([&](double x, double) { return g * x; });
  ASSERT_TRUE(flat.feasible() && slope.feasible());
  EXPECT_GT(slope.cost, flat.cost);
}

}  // namespace rp::flight
