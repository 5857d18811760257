#include "flight/terrain/gradient.hpp"

#include <cmath>
#include <limits>

namespace rp::flight {

Annulus rover_annulus(const RoverGeometry& g) {
  const double hx = g.wheel_radius_m, hy = 0.5 * g.wheel_width_m;
  const double xs[3] = {g.front_x_m, g.middle_x_m, g.rear_x_m};
  const double ys[3] = {g.front_rear_y_m, g.middle_y_m, g.front_rear_y_m};
  Annulus a{std::numeric_limits<double>::max(), 0.0};
  for (int w = 0; w < 3; ++w) {
    // Farthest footprint point: the outer corner. Closest: the point of the rectangle nearest
    // the origin (clamp the origin into the rectangle).
    const double far_x = std::fabs(xs[w]) + hx, far_y = ys[w] + hy;
    a.outer_m = std::fmax(a.outer_m, std::sqrt(far_x * far_x + far_y * far_y));
    const double near_x = std::fmax(0.0, std::fabs(xs[w]) - hx),
                 near_y = std::fmax(0.0, ys[w] - hy);
    a.inner_m = std::fmin(a.inner_m, std::sqrt(near_x * near_x + near_y * near_y));
  }
  return a;
}

GradientLayer::GradientLayer(const GradientParams& params, const RoverGeometry& rover,
                             const MapParams& map)
    : params_(params), n_(map.size_cells), cell_(map.cell_m) {
  annulus_ = rover_annulus(rover);
  if (params.inner_radius_m > 0.0) annulus_.inner_m = params.inner_radius_m;
  if (params.outer_radius_m > 0.0) annulus_.outer_m = params.outer_radius_m;
  radius_ = static_cast<int>(std::floor(annulus_.outer_m / cell_));
  for (int dy = -radius_; dy <= radius_; ++dy) {
    for (int dx = -radius_; dx <= radius_; ++dx) {
      const double d = std::sqrt(double(dx * dx + dy * dy)) * cell_;
      if (d < annulus_.inner_m || d > annulus_.outer_m) continue;
      offsets_dx_.push_back(dx);
      offsets_dy_.push_back(dy);
      offsets_.push_back(dx + dy * n_);
    }
  }
  const std::size_t cells = static_cast<std::size_t>(n_) * n_;
  gx_.assign(cells, 0.f);
  gy_.assign(cells, 0.f);
  gsq_.assign(cells, std::numeric_limits<float>::quiet_NaN());
}

std::vector<std::uint8_t> GradientLayer::dense_kernel() const {
  const int w = 2 * radius_ + 1;
  std::vector<std::uint8_t> k(static_cast<std::size_t>(w) * w, 0);
  for (std::size_t i = 0; i < offsets_.size(); ++i)
    k[(offsets_dx_[i] + radius_) + (offsets_dy_[i] + radius_) * w] = 1;
  return k;
}

void GradientLayer::compute_gsq(const Heightmap& map) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float* a = map.data();
  const double norm = 1.0 / (8.0 * cell_);  // (1/(2r)) · (1/4)
  for (int iy = 0; iy < n_; ++iy) {
    for (int ix = 0; ix < n_; ++ix) {
      const int k = ix + iy * n_;
      gsq_[k] = nan;
      gx_[k] = gy_[k] = nan;
      if (ix == 0 || iy == 0 || ix == n_ - 1 || iy == n_ - 1) continue;
      // Rows are +y; as a convolution the paper's kernels give (forward - backward) differences.
      const float* up = a + k + n_;
      const float* mid = a + k;
      const float* dn = a + k - n_;
      const double gx =
          ((double(up[1]) - up[-1]) + 2.0 * (double(mid[1]) - mid[-1]) + (double(dn[1]) - dn[-1])) *
          norm;
      const double gy =
          ((double(up[-1]) - dn[-1]) + 2.0 * (double(up[0]) - dn[0]) + (double(up[1]) - dn[1])) *
          norm;
      if (std::isnan(gx) || std::isnan(gy)) continue;
      gx_[k] = static_cast<float>(gx);
      gy_[k] = static_cast<float>(gy);
      gsq_[k] = static_cast<float>(gx * gx + gy * gy);
    }
  }
}

double GradientLayer::cost_at_cell(int ix, int iy) const {
  double sum = 0.0;
  int known = 0;
  const bool interior = ix >= radius_ && iy >= radius_ && ix < n_ - radius_ && iy < n_ - radius_;
  const int k0 = ix + iy * n_;
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    float v;
    if (interior) {
      v = gsq_[k0 + offsets_[i]];
    } else {
      const int x = ix + offsets_dx_[i], y = iy + offsets_dy_[i];
      if (x < 0 || y < 0 || x >= n_ || y >= n_) continue;
      v = gsq_[x + y * n_];
    }
    if (std::isnan(v)) continue;
    sum += v;
    ++known;
  }
  if (known == 0 || known < params_.min_known_fraction * double(offsets_.size()))
    return std::numeric_limits<double>::quiet_NaN();
  return params_.cost_factor * sum / known;
}

void GradientLayer::compute_cost_map(float* out) const {
  for (int iy = 0; iy < n_; ++iy)
    for (int ix = 0; ix < n_; ++ix) out[ix + iy * n_] = static_cast<float>(cost_at_cell(ix, iy));
}

}  // namespace rp::flight
