#include "ground/terrain/local_plane.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rp::ground {

LocalPlane fit_local_plane(const HeightGrid& t, double x_m, double y_m, double radius_m) {
  const double res = t.res_m(), r2 = radius_m * radius_m;
  const int ix0 = std::max(0, static_cast<int>(std::floor((x_m - radius_m - t.x0_m()) / res)));
  const int ix1 =
      std::min(t.nx() - 1, static_cast<int>(std::ceil((x_m + radius_m - t.x0_m()) / res)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((y_m - radius_m - t.y0_m()) / res)));
  const int iy1 =
      std::min(t.ny() - 1, static_cast<int>(std::ceil((y_m + radius_m - t.y0_m()) / res)));
  // Normal equations of z = a + b·dx + c·dy, in coordinates local to (x, y): the sums of
  // row · rowᵀ and row · z for row = (1, dx, dy), their distinct entries summed alone (in the
  // order the full products would be; the sum of the ones is the count, exactly).
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sz = 0, sxz = 0, syz = 0;
  int n = 0;
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double dy = t.cell_y_m(iy) - y_m;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double dx = t.cell_x_m(ix) - x_m;
      if (dx * dx + dy * dy > r2) continue;
      const double z = t.at(ix, iy);
      sx += dx, sy += dy, sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
      sz += z, sxz += dx * z, syz += dy * z;
      ++n;
    }
  }
  if (n < 3) return {t.height_m(x_m, y_m), 0.0, 0.0};
  Eigen::Matrix3d ata;
  ata << static_cast<double>(n), sx, sy, sx, sxx, sxy, sy, sxy, syy;
  const Eigen::Vector3d atz(sz, sxz, syz);
  const Eigen::Vector3d abc = ata.ldlt().solve(atz);
  return {abc[0], abc[1], abc[2]};
}

}  // namespace rp::ground
