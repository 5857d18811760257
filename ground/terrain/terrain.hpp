#pragma once
// Terrain generators and the terrain SPEC language used by every CLI command.
#include "ground/terrain/height_grid.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace rp::ground {

// Region and resolution of a generated truth grid.
struct TerrainExtent {
  double x_min_m = -20.0, x_max_m = 100.0;
  double y_min_m = -25.0, y_max_m = 25.0;
  double res_m = 0.05; // truth resolution [m], <= 0.05 (issue 4)
};

// A SPEC that cannot be parsed or is out of range; what() names the spec and the offending part.
class TerrainSpecError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// SPEC: flat | plane:SLOPE_DEG[,aspect=DEG] | step:HEIGHT_M@X_M | rock:DIAMETER_M@X,Y |
//       random:cfa=K,slope=DEG,seed=N[,...]     (see docs/terrain.md)
HeightGrid make_terrain(std::string_view spec, const TerrainExtent& extent);

} // namespace rp::ground
