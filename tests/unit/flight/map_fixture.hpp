#pragma once
// Test terrains for the flight: heightmaps folded from analytic height functions, so every
// expectation can be computed by hand.
#include <functional>
#include <vector>

#include "flight/map/heightmap.hpp"
#include "flight/terrain/costmap.hpp"

namespace rp::flight::test {

using HeightFn = std::function<double(double x, double y)>;

// Samples `h` on a grid of 4 points per 0.10 m cell around (0, 0) within `range_m` and folds
// the points into `map` (rover at the origin, heading 0).
inline void fill(Heightmap& map, const HeightFn& h, double range_m = 7.9) {
  map.recentre(0.0, 0.0);
  std::vector<Point3f> pts;
  const double step = 0.5 * map.cell_m();
  for (double y = -range_m + 0.25 * step; y < range_m; y += step)
    for (double x = -range_m + 0.25 * step; x < range_m; x += step)
      pts.push_back({float(x), float(y), float(h(x, y))});
  map.fold(pts.data(), static_cast<int>(pts.size()), Pose2{});
}

inline std::vector<Point3f> cloud(const HeightFn& h, double range_m = 7.9, double step = 0.05) {
  std::vector<Point3f> pts;
  for (double y = -range_m + 0.25 * step; y < range_m; y += step)
    for (double x = -range_m + 0.25 * step; x < range_m; x += step)
      pts.push_back({float(x), float(y), float(h(x, y))});
  return pts;
}

// The costmap the planner would build from `map`, centred on (cx, cy): ACE's planes come from it.
inline Costmap costmap_of(const Heightmap& map, double cx = 0.0, double cy = 0.0) {
  Costmap costmap{TerrainParams{}};
  costmap.recentre(cx, cy);
  costmap.update(map, nullptr, nullptr, KeepOutZones{});
  return costmap;
}

}  // namespace rp::flight::test
