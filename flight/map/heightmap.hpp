#pragma once
// Step 1 of the cycle: fold a stereo point cloud into the rover-centred 2.5D heightmap.
// World-aligned grid of mean heights (FACTS §1: 0.10 m cells, each cell with new points takes the
// mean height of those points), rolled in whole cells as the rover moves; cells never observed
// stay unknown (NaN).
#include <cstdint>
#include <vector>

#include "flight/core/rolling_grid.hpp"
#include "flight/core/types.hpp"

namespace rp::flight {

struct MapParams {
  double cell_m = 0.10;     // FACTS §1
  int size_cells = 160;     // 16 m square; FACTS §1 [A]: >= 2 x (6 m horizon + 2 m envelope)
  double recentre_m = 1.0;  // roll the grid once the rover is this far from its centre

  template <class V>
  void visit(V& v) {
    v("cell_m", cell_m, "m", 0.02, 1.0);
    v("size_cells", size_cells, "cells", 16, 1024);
    v("recentre_m", recentre_m, "m", 0.0, 100.0);
  }
  template <class V>
  void check(V& v) {
    v.require(recentre_m < 0.25 * size_cells * cell_m,
              "recentre_m must be under a quarter of the map");
  }
};

struct MapUpdateStats {
  int points_in = 0;      // points offered
  int points_used = 0;    // points that fell inside the map
  int cells_updated = 0;  // cells given a new mean this cycle
};

class Heightmap : public RollingGrid<float> {
 public:
  explicit Heightmap(const MapParams& params);

  void recentre(double x_m, double y_m) { RollingGrid::recentre(x_m, y_m, recentre_m_); }
  // Points are in the rover's level frame: x along the heading, y to the left, z up from the
  // world datum (the sender applies attitude and altitude). `pose` places them in the world.
  MapUpdateStats fold(const Point3f* points, int count, const Pose2& pose);

  float height(int ix, int iy) const { return get(ix, iy); }
  bool known(int ix, int iy) const { return !std::isnan(get(ix, iy)); }
  static float unknown();

 private:
  double recentre_m_;
  std::vector<double> sum_;  // per-cycle accumulators, reset after each fold
  std::vector<std::int32_t> count_;
  std::vector<std::int32_t> touched_;
};

}  // namespace rp::flight
