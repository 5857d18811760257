#include "flight/map/heightmap.hpp"

#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

float Heightmap::unknown() {
  return std::numeric_limits<float>::quiet_NaN();
}

Heightmap::Heightmap(const MapParams& params)
    : RollingGrid(params.cell_m, params.size_cells, unknown()),
      recentre_m_(params.recentre_m),
      sum_(static_cast<std::size_t>(size()) * size(), 0.0),
      count_(sum_.size(), 0),
      touched_(sum_.size()) {}

MapUpdateStats Heightmap::fold(const Point3f* points, int count, const Pose2& pose) {
  MapUpdateStats stats;
  stats.points_in = count;
  double s, c;
  fm::sincos(pose.heading, &s, &c);
  const int n = size();
  int touched = 0;
  for (int i = 0; i < count; ++i) {
    const Point3f& p = points[i];
    const int ix = index_x(pose.x + c * p.x - s * p.y);
    const int iy = index_y(pose.y + s * p.x + c * p.y);
    if (!inside(ix, iy)) continue;
    const int k = ix + iy * n;
    if (count_[k] == 0) touched_[touched++] = k;
    sum_[k] += p.z;
    ++count_[k];
    ++stats.points_used;
  }
  float* z = data();
  for (int t = 0; t < touched; ++t) {
    const int k = touched_[t];
    z[k] = static_cast<float>(sum_[k] / count_[k]);
    sum_[k] = 0.0;
    count_[k] = 0;
  }
  stats.cells_updated = touched;
  return stats;
}

}  // namespace rp::flight
