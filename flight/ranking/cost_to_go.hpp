#pragma once
// Dijkstra cost-to-go over the costmap (paper, "Initial Path Ranking"; FACTS §1): the least time
// [s] from each cell to the goal, 8-connected, an edge costing its length × (the minimum traverse
// time per metre + the mean terrain cost of its two cells). Lethal cells are impassable.
// A goal outside the costmap is reached through the costmap's border: each border cell is seeded
// with its straight-line distance to the goal at the minimum traverse time (optimistic, as the
// unknown beyond may be flat).
#include <cstdint>
#include <vector>

#include "flight/core/types.hpp"
#include "flight/terrain/costmap.hpp"

namespace rp::flight {

class CostToGo {
 public:
  explicit CostToGo(int size_cells);

  // Returns the number of cells expanded.
  int compute(const Costmap& costmap, const Goal& goal, double base_s_per_m);
  // The core on a plain grid (row-major n×n terrain costs [s/m]; +inf impassable), from seeds.
  int compute_grid(const float* terrain_cost, int n, double cell_m, double base_s_per_m,
                   const std::int32_t* seed_cells, const double* seed_costs, int seed_count);

  double at(int ix, int iy) const { return value_[ix + iy * n_]; }
  // Cost-to-go from a world point: the best of the four surrounding cell centres plus the
  // straight-line time to reach that centre (+inf if all four are unreachable).
  double estimate(const Costmap& costmap, double x_m, double y_m, double base_s_per_m) const;
  const std::vector<double>& values() const { return value_; }

 private:
  void push_or_decrease(std::int32_t cell, double key);
  std::int32_t pop();
  void sift_up(int i);
  void sift_down(int i);
  bool less(std::int32_t a, std::int32_t b) const {
    return value_[a] < value_[b] || (value_[a] == value_[b] && a < b);
  }

  int n_;
  std::vector<double> value_;
  std::vector<std::int32_t> heap_, pos_;
  std::vector<std::int32_t> seed_cells_;
  std::vector<double> seed_costs_;
  int heap_size_ = 0;
};

}  // namespace rp::flight
