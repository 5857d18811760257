// Operator zones in the costmap and the flight's reading of them from a frame (portable: also runs
// on the PowerPC 750 under qemu-ppc).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "flight/app/flight_loop.hpp"
#include "flight/terrain/costmap.hpp"
#include "map_fixture.hpp"

namespace rp::flight {

namespace {

struct Rect {
  double x0, y0, x1, y1;
};

Polygon polygon(const Rect& r) {
  Polygon p;
  p.n = 4;
  const double xs[4] = {r.x0, r.x1, r.x1, r.x0}, ys[4] = {r.y0, r.y0, r.y1, r.y1};
  std::copy(xs, xs + 4, p.x);
  std::copy(ys, ys + 4, p.y);
  return p;
}

bool overlaps(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

bool contains(const Rect& outer, const Rect& inner) {
  return outer.x0 <= inner.x0 && inner.x1 <= outer.x1 && outer.y0 <= inner.y0 &&
         inner.y1 <= outer.y1;
}

// The costmap of flat ground around the origin with the given zones.
Costmap flat_costmap(const KeepOutZones& zones) {
  static Heightmap map{MapParams{}};
  test::fill(map, [](double, double) { return 0.0; });
  TerrainParams tp;
  tp.size_cells = 24;
  Costmap cm(tp);
  cm.recentre(0.0, 0.0);
  cm.update(map, nullptr, nullptr, zones);
  return cm;
}

Rect cell_square(const Costmap& cm, int ix, int iy) {
  const double cx = cm.cell_x(ix), cy = cm.cell_y(iy), h = 0.5 * cm.params().cell_m;
  return {cx - h, cy - h, cx + h, cy + h};
}

}  // namespace

// Zone edges off the cell boundaries (integers) and wider than a cell, so "the cell touches the
// zone" is decided exactly by the rectangle overlap.
TEST(Zones, EveryCellTouchingAKeepOutZoneIsLethal) {
  const Rect zone{2.3, -1.2, 4.7, 1.2};
  KeepOutZones z;
  z.n = 1;
  z.zone[0] = polygon(zone);
  const Costmap cm = flat_costmap(z);
  int kept = 0;
  for (int iy = 0; iy < cm.size(); ++iy)
    for (int ix = 0; ix < cm.size(); ++ix) {
      const bool expect = overlaps(zone, cell_square(cm, ix, iy));
      EXPECT_EQ(cm.get(ix, iy).state == CellState::kKeepOut, expect) << ix << "," << iy;
      kept += expect;
    }
  EXPECT_EQ(kept, 3 * 4);  // cells [2,3], [3,4], [4,5] in x by [-2,-1] .. [1,2] in y
  EXPECT_EQ(cm.cost_at(3.0, 0.0), std::numeric_limits<float>::infinity());
  EXPECT_EQ(cm.get(cm.index_x(6.0), cm.index_y(0.0)).state, CellState::kKnown);
}

TEST(Zones, EveryCellNotWhollyInsideTheKeepInZoneIsLethal) {
  const Rect inside{-3.3, -2.6, 3.3, 4.2};
  KeepOutZones z;
  z.keep_in = polygon(inside);
  const Costmap cm = flat_costmap(z);
  int allowed = 0;
  for (int iy = 0; iy < cm.size(); ++iy)
    for (int ix = 0; ix < cm.size(); ++ix) {
      const bool ok = contains(inside, cell_square(cm, ix, iy));
      EXPECT_EQ(cm.get(ix, iy).state != CellState::kKeepOut, ok) << ix << "," << iy;
      allowed += ok;
    }
  EXPECT_EQ(allowed, 6 * 6);  // x -3..3, y -2..4
}

TEST(Zones, TheReportedCostmapMarksZonesAndCosts) {
  KeepOutZones z;
  z.n = 1;
  z.zone[0] = polygon({2.3, -1.2, 4.7, 1.2});
  const Costmap cm = flat_costmap(z);
  msg::CostmapSnapshot snap;
  snapshot(cm, snap);
  ASSERT_EQ(snap.size, cm.size());
  ASSERT_EQ(snap.cells.size(), std::size_t(cm.size() * cm.size()));
  EXPECT_EQ(snap.cell_m, 1.0);
  EXPECT_EQ(snap.x0_m, cm.cell_x(0) - 0.5);
  auto code_at = [&](double x, double y) {
    const int ix = static_cast<int>(std::floor((x - snap.x0_m) / snap.cell_m));
    const int iy = static_cast<int>(std::floor((y - snap.y0_m) / snap.cell_m));
    return snap.cells[ix + iy * snap.size];
  };
  EXPECT_EQ(code_at(3.5, 0.5), msg::kCellKeepOut);
  EXPECT_EQ(code_at(-3.5, 0.5), 1);  // known flat ground: cost 0
  EXPECT_EQ(code_at(snap.x0_m + 0.5, snap.y0_m + 0.5), msg::kCellUnknown);  // beyond the map
}

TEST(Zones, AFrameCarriesZonesIntoThePlannerInput) {
  msg::SensorFrame f;
  f.goal.x_m = 10;
  f.goal.keep_out = {{{1, 1}, {2, 1}, {2, 2}}, {{5, 5}, {6, 5}, {6, 6}, {5, 6}}};
  f.goal.keep_in = {{-20, -20}, {20, -20}, {0, 30}};
  std::vector<Point3f> points;
  CycleInput in;
  std::string error;
  ASSERT_TRUE(input_from(f, points, in, error)) << error;
  EXPECT_EQ(in.goal.x, 10);
  ASSERT_EQ(in.keep_out.n, 2);
  EXPECT_EQ(in.keep_out.zone[1].n, 4);
  EXPECT_EQ(in.keep_out.zone[1].y[3], 6);
  EXPECT_EQ(in.keep_out.keep_in.n, 3);
  EXPECT_TRUE(in.keep_out.excludes(1.8, 1.2));
  EXPECT_TRUE(in.keep_out.excludes(15, 20));  // outside the keep-in triangle
  EXPECT_FALSE(in.keep_out.excludes(0, 0));
  f.goal.keep_out.assign(9, {{0, 0}, {1, 0}, {0, 1}});
  EXPECT_FALSE(input_from(f, points, in, error));
  EXPECT_NE(error.find("9 keep-out zones"), std::string::npos) << error;
  f.goal.keep_out.clear();
  f.goal.keep_in.assign(17, {0, 0});
  EXPECT_FALSE(input_from(f, points, in, error));
  EXPECT_NE(error.find("keep-in zone with 17 vertices"), std::string::npos) << error;
}

TEST(Zones, FrameSettingsReconfigureThePlanner) {
  Planner planner{PlannerParams{}};
  msg::Goal g;
  g.heuristic = 1;
  g.min_evaluations = 600;
  g.first_feasible = true;
  std::string error;
  ASSERT_TRUE(configure_from(planner, g, error)) << error;
  EXPECT_TRUE(planner.params().gradient.enabled);
  EXPECT_EQ(planner.params().search.min_evaluations, 600);
  EXPECT_TRUE(planner.params().search.first_feasible);
  g.min_evaluations = 50000;  // above max_evaluations (40000): refused, the old settings stay
  EXPECT_FALSE(configure_from(planner, g, error));
  EXPECT_NE(error.find("max_evaluations"), std::string::npos) << error;
  EXPECT_EQ(planner.params().search.min_evaluations, 600);
}

}  // namespace rp::flight
