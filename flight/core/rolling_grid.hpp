#pragma once
// A square, world-aligned grid that follows the rover by whole cells.
// Cell (ix, iy) covers world [ (origin_ix+ix)·cell, (origin_ix+ix+1)·cell ) in x, likewise y.
// Rolling copies through a preallocated scratch buffer: no allocation after construction.
#include <cmath>
#include <cstdint>
#include <vector>

#include "flight/core/types.hpp"

namespace rp::flight {

template <class T>
class RollingGrid {
 public:
  RollingGrid(double cell_m, int size_cells, T empty)
      : cell_(cell_m),
        n_(size_cells),
        empty_(empty),
        v_(static_cast<std::size_t>(n_) * n_, empty),
        scratch_(v_.size()) {}

  int size() const { return n_; }
  double cell_m() const { return cell_; }
  double cell_x(int ix) const { return (origin_ix_ + ix + 0.5) * cell_; }
  double cell_y(int iy) const { return (origin_iy_ + iy + 0.5) * cell_; }
  double min_x() const { return origin_ix_ * cell_; }
  double min_y() const { return origin_iy_ * cell_; }
  int index_x(double x_m) const { return floor_to_int(x_m / cell_) - origin_ix_; }
  int index_y(double y_m) const { return floor_to_int(y_m / cell_) - origin_iy_; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < n_ && iy < n_; }
  T& at(int ix, int iy) { return v_[ix + iy * n_]; }
  const T& at(int ix, int iy) const { return v_[ix + iy * n_]; }
  T get(int ix, int iy) const { return inside(ix, iy) ? v_[ix + iy * n_] : empty_; }
  const T* data() const { return v_.data(); }
  T* data() { return v_.data(); }
  void fill(T value) {
    for (T& x : v_) x = value;
  }

  // Rolls so that (x, y) lies within `slack_m` of the centre (first call: places the grid).
  // Returns true if the grid moved.
  bool recentre(double x_m, double y_m, double slack_m) {
    const auto want_ix = floor_to_int(x_m / cell_) - n_ / 2;
    const auto want_iy = floor_to_int(y_m / cell_) - n_ / 2;
    if (!placed_) {
      origin_ix_ = want_ix;
      origin_iy_ = want_iy;
      placed_ = true;
      return true;
    }
    const double cx = (origin_ix_ + n_ / 2 + 0.5) * cell_, cy = (origin_iy_ + n_ / 2 + 0.5) * cell_;
    if (std::fabs(x_m - cx) <= slack_m && std::fabs(y_m - cy) <= slack_m) return false;
    const int dx = want_ix - origin_ix_, dy = want_iy - origin_iy_;
    for (int iy = 0; iy < n_; ++iy)
      for (int ix = 0; ix < n_; ++ix) scratch_[ix + iy * n_] = get(ix + dx, iy + dy);
    v_.swap(scratch_);
    origin_ix_ = want_ix;
    origin_iy_ = want_iy;
    return true;
  }

 private:
  double cell_;
  int n_;
  T empty_;
  std::int32_t origin_ix_ = 0, origin_iy_ = 0;
  bool placed_ = false;
  std::vector<T> v_, scratch_;
};

}  // namespace rp::flight
