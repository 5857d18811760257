#pragma once
// Step 2 of the cycle: terrain analysis into the 1 m costmap (paper, "Analyze Terrain"; FACTS §1).
// Per cell: a least-squares plane over the heightmap within 2 m gives tilt and roughness (mean
// squared residual); cost [s/m] = weighted tilt + weighted roughness (+ the gradient-convolution
// layer and the learned layer's mean probability when enabled). Lethal (infinite) for extreme tilt,
// a failed fit, or a keep-out zone; cells not yet imaged carry a finite unknown cost above that of
// known flat terrain. The minimum traverse time is added where the cost is used (ranking,
// cost-to-go).
#include <cstdint>
#include <vector>

#include "flight/core/rolling_grid.hpp"
#include "flight/core/types.hpp"
#include "flight/learned/learned.hpp"
#include "flight/map/heightmap.hpp"
#include "flight/terrain/gradient.hpp"

namespace rp::flight {

struct TerrainParams {
  double cell_m = 1.0;              // FACTS §1
  int size_cells = 64;              // 64 m square, rolls with the rover (assumption)
  double fit_radius_m = 2.0;        // FACTS §1
  double min_known_fraction = 0.3;  // of the fit disc, else the cell stays unknown (assumption)
  double max_tilt_deg = 30.0;       // lethal above; FACTS §2 tilt limit
  double tilt_cost = 0.5;           // [s/m per deg] (assumption)
  double roughness_cost = 20000.0;  // [s/m per m^2] of mean squared residual (assumption)
  double unknown_cost = 12.0;       // [s/m]; known flat terrain costs 0 here (assumption)
  double recentre_m = 4.0;          // roll once the rover is this far from the centre

  template <class V>
  void visit(V& v) {
    v("cell_m", cell_m, "m", 0.1, 10.0);
    v("size_cells", size_cells, "cells", 8, 512);
    v("fit_radius_m", fit_radius_m, "m", 0.2, 10.0);
    v("min_known_fraction", min_known_fraction, "", 0.0, 1.0);
    v("max_tilt_deg", max_tilt_deg, "deg", 1.0, 89.0);
    v("tilt_cost", tilt_cost, "s/m/deg", 0.0, 1e6);
    v("roughness_cost", roughness_cost, "s/m/m^2", 0.0, 1e9);
    v("unknown_cost", unknown_cost, "s/m", 0.0, 1e6);
    v("recentre_m", recentre_m, "m", 0.0, 1000.0);
  }
  template <class V>
  void check(V& v) {
    v.require(recentre_m < 0.25 * size_cells * cell_m,
              "recentre_m must be under a quarter of the map");
  }
};

enum class CellState : std::uint8_t { kUnknown = 0, kKnown = 1, kLethalTilt, kLethalFit, kKeepOut };

struct CostCell {
  float cost = 0;  // [s/m] terrain cost; +inf when lethal
  float tilt_deg = 0;
  float roughness_m2 = 0;
  float gradient = 0;  // G_c contribution [s/m] (0 when off or undefined)
  float learned = 0;   // learned-heuristic contribution [s/m] (0 when off or undefined)
  // The 2 m fit z = plane_z + slope_x·(x − cx) + slope_y·(y − cy) about the cell centre: ACE's
  // reference plane (level, through z = 0, when the fit failed or the cell is unknown).
  float plane_z_m = 0, slope_x = 0, slope_y = 0;
  CellState state = CellState::kUnknown;
};

struct CostmapStats {
  int cells_analysed = 0;
  int cells_known = 0;
  int cells_lethal = 0;
};

class Costmap : public RollingGrid<CostCell> {
 public:
  explicit Costmap(const TerrainParams& params);

  void recentre(double x_m, double y_m) { RollingGrid::recentre(x_m, y_m, params_.recentre_m); }
  // Re-analyses every cell whose centre lies on the heightmap; others keep what they had.
  // `gradient` and `learned` (either may be null) add their layers to known cells.
  CostmapStats update(const Heightmap& map, const GradientLayer* gradient,
                      const LearnedLayer* learned, const KeepOutZones& keep_out);
  // Terrain cost at a world point: unknown cost outside the map.
  float cost_at(double x_m, double y_m) const;
  // The local terrain plane at a world point: the fit of the cell holding it (level outside).
  TerrainPlane plane_at(double x_m, double y_m) const;
  const TerrainParams& params() const { return params_; }
  // The cells' costs as a plain row-major array (refreshed by update), for the cost-to-go.
  const float* cost_plane() const { return cost_plane_.data(); }

 private:
  CostCell analyse(const Heightmap& map, double cx, double cy) const;
  TerrainParams params_;
  CostCell unknown_cell_;
  std::vector<float> cost_plane_;
};

}  // namespace rp::flight
