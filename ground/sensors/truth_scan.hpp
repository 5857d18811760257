#pragma once
// An ideal range sensor: every truth-grid sample within range around the rover, no occlusion and
// no noise. It stands in for NavCam stereo (issue 4 brings the real stereo model) in single-cycle
// tools and tests, where the planner's logic, not perception, is under test.
#include <vector>

#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

struct CloudPoint {
  float x, y, z;  // rover level frame: x along the heading, y left, z height above the datum [m]
};

struct TruthScanParams {
  double range_m = 8.0;     // radius around the rover
  double spacing_m = 0.05;  // sample spacing (<= half the flight's 0.10 m cell)
};

std::vector<CloudPoint> truth_scan(const HeightGrid& terrain, double x_m, double y_m,
                                   double heading_rad, const TruthScanParams& params = {});

}  // namespace rp::ground
