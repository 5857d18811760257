#include "ground/sensors/truth_scan.hpp"

#include <cmath>

namespace rp::ground {

std::vector<CloudPoint> truth_scan(const HeightGrid& terrain, double x, double y, double heading,
                                   const TruthScanParams& p) {
  std::vector<CloudPoint> cloud;
  const double c = std::cos(heading), s = std::sin(heading);
  const int n = static_cast<int>(std::floor(p.range_m / p.spacing_m));
  cloud.reserve(static_cast<std::size_t>(3.2 * n * n));
  for (int j = -n; j <= n; ++j) {
    for (int i = -n; i <= n; ++i) {
      // Sample at offsets that fall between the flight's cell boundaries (half a spacing in).
      const double lx = (i + 0.5) * p.spacing_m, ly = (j + 0.5) * p.spacing_m;
      if (lx * lx + ly * ly > p.range_m * p.range_m) continue;
      const double wx = x + c * lx - s * ly, wy = y + s * lx + c * ly;
      if (!terrain.contains(wx, wy)) continue;
      cloud.push_back({float(lx), float(ly), float(terrain.height_m(wx, wy))});
    }
  }
  return cloud;
}

}  // namespace rp::ground
