#pragma once
// The local terrain plane: the reference the wheel-drop limit is measured from, in the referee as
// in ACE (FACTS §2.6 [A]; docs/rover-model.md, "Wheel drop"). The flight takes its plane from its
// costmap's 2 m least-squares fit of the heightmap; the ground fits the true terrain the same way.
#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

// z = z_m + slope_x·(x − x_at) + slope_y·(y − y_at) about the point it was fitted at.
struct LocalPlane {
  double z_m = 0, slope_x = 0, slope_y = 0;
};

constexpr double kLocalPlaneRadiusM = 2.0;  // FACTS §1: the costmap's plane-fit radius

// Least-squares plane through the terrain cells within radius_m of (x, y). A disc with fewer than
// three cells (off the grid) gives the level plane through the nearest height.
LocalPlane fit_local_plane(const HeightGrid& terrain, double x_m, double y_m,
                           double radius_m = kLocalPlaneRadiusM);

}  // namespace rp::ground
