#pragma once
// A true-terrain height field on a regular grid: the ground simulator's world.
// World frame: x forward at the start pose, y to the left, z up; all lengths in metres.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rp::ground {

class HeightGrid {
 public:
  HeightGrid() = default;
  // Cell (0,0) has its centre at (x0_m, y0_m); cells are res_m square.
  HeightGrid(double x0_m, double y0_m, double res_m, int nx, int ny, float fill_m = 0.0f)
      : x0_(x0_m),
        y0_(y0_m),
        res_(res_m),
        nx_(nx),
        ny_(ny),
        z_(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), fill_m) {}

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double res_m() const { return res_; }
  double x0_m() const { return x0_; }
  double y0_m() const { return y0_; }
  double x_max_m() const { return x_max_; }
  double y_max_m() const { return y_max_; }
  double cell_x_m(int ix) const { return x0_ + ix * res_; }
  double cell_y_m(int iy) const { return y0_ + iy * res_; }

  float at(int ix, int iy) const { return z_[index(ix, iy)]; }
  float& at(int ix, int iy) { return z_[index(ix, iy)]; }
  const float* data() const { return z_.data(); }
  float* data() { return z_.data(); }

  bool contains(double x_m, double y_m) const {
    return x_m >= x0_ && y_m >= y0_ && x_m <= x_max_m() && y_m <= y_max_m();
  }

  // Bilinear interpolation between cell centres, clamped to the grid's edge.
  double height_m(double x_m, double y_m) const {
    double fx = (x_m - x0_) / res_, fy = (y_m - y0_) / res_;
    // Clamped as fmin(fmax(f, 0), n − 1) would (NaN → 0), without libm calls: this is the
    // stereo march's inner loop.
    fx = fx > 0.0 ? fx : 0.0;
    fy = fy > 0.0 ? fy : 0.0;
    fx = fx < nx_ - 1.0 ? fx : nx_ - 1.0;
    fy = fy < ny_ - 1.0 ? fy : ny_ - 1.0;
    int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    if (ix > nx_ - 2) ix = nx_ - 2;
    if (iy > ny_ - 2) iy = ny_ - 2;
    if (ix < 0) ix = 0;
    if (iy < 0) iy = 0;
    double tx = fx - ix, ty = fy - iy;
    auto z = [&](int a, int b) {
      return static_cast<double>(at(std::min(a, nx_ - 1), std::min(b, ny_ - 1)));
    };
    return (1 - ty) * ((1 - tx) * z(ix, iy) + tx * z(ix + 1, iy)) +
           ty * ((1 - tx) * z(ix, iy + 1) + tx * z(ix + 1, iy + 1));
  }

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }
  double x0_ = 0, y0_ = 0, res_ = 0.05;
  int nx_ = 0, ny_ = 0;
  // The far edges, computed once (the same expression, so the same value): `contains` is in the
  // stereo walk's inner loop, where recomputing them was ≈ 5 % of a frame's instructions.
  double x_max_ = x0_ + (nx_ - 1) * res_, y_max_ = y0_ + (ny_ - 1) * res_;
  std::vector<float> z_;
};

}  // namespace rp::ground
