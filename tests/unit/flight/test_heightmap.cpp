#include <gtest/gtest.h>

#include <cmath>

#include "flight/map/heightmap.hpp"
#include "flight/math/fmath.hpp"

namespace rp::flight {

TEST(Heightmap, CellHeightIsTheMeanOfItsPoints) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  const Point3f pts[] = {
      {0.01f, 0.01f, 1.0f}, {0.02f, 0.08f, 2.0f}, {0.09f, 0.05f, 4.5f}, {0.15f, 0.05f, 7.0f}};
  const MapUpdateStats s = map.fold(pts, 4, Pose2{});
  EXPECT_EQ(s.points_used, 4);
  EXPECT_EQ(s.cells_updated, 2);
  const int ix = map.index_x(0.05), iy = map.index_y(0.05);
  EXPECT_FLOAT_EQ(map.height(ix, iy), 2.5f);
  EXPECT_FLOAT_EQ(map.height(ix + 1, iy), 7.0f);
  EXPECT_FALSE(map.known(ix + 2, iy));  // never observed: unknown
}

TEST(Heightmap, NewPointsReplaceACellsHeightOldCellsKeepTheirs) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  const Point3f a[] = {{0.05f, 0.05f, 1.0f}, {1.05f, 0.05f, 3.0f}};
  map.fold(a, 2, Pose2{});
  const Point3f b[] = {{0.05f, 0.05f, 2.0f}};
  map.fold(b, 1, Pose2{});
  EXPECT_FLOAT_EQ(map.height(map.index_x(0.05), map.index_y(0.05)), 2.0f);
  EXPECT_FLOAT_EQ(map.height(map.index_x(1.05), map.index_y(0.05)), 3.0f);
}

TEST(Heightmap, PointsAreRotatedByThePose) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  const Point3f p[] = {{1.05f, 0.0f, 0.7f}};
  Pose2 pose;
  pose.x = 0.5;
  pose.heading = fm::kPi / 2;  // facing +y: rover-frame +x lands on world +y
  map.fold(p, 1, pose);
  EXPECT_FLOAT_EQ(map.height(map.index_x(0.55), map.index_y(1.0)), 0.7f);
}

TEST(Heightmap, RollingKeepsWorldPositionsAndForgetsWhatLeaves) {
  MapParams mp;
  mp.recentre_m = 1.0;
  Heightmap map(mp);
  map.recentre(0, 0);
  const Point3f p[] = {{2.05f, 3.05f, 1.5f}, {-7.95f, 0.05f, 9.0f}};
  map.fold(p, 2, Pose2{});
  map.recentre(0.5, 0.0);  // within slack: no roll
  map.recentre(3.0, 0.0);  // rolls by 30 cells
  EXPECT_FLOAT_EQ(map.height(map.index_x(2.05), map.index_y(3.05)), 1.5f);
  EXPECT_FALSE(map.known(map.index_x(-7.95), map.index_y(0.05)));  // rolled out of the map
  int known = 0;
  for (int iy = 0; iy < map.size(); ++iy)
    for (int ix = 0; ix < map.size(); ++ix) known += map.known(ix, iy);
  EXPECT_EQ(known, 1);
}

TEST(Heightmap, PointsOutsideTheMapAreIgnored) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  const Point3f p[] = {{50.0f, 0.0f, 1.0f}};
  EXPECT_EQ(map.fold(p, 1, Pose2{}).points_used, 0);
}

}  // namespace rp::flight
