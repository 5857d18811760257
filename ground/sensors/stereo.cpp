#include "ground/sensors/stereo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ground/dynamics/gaussian.hpp"
#include "ground/terrain/random.hpp"

namespace rp::ground {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(double k, V3 a) {
  return {k * a.x, k * a.y, k * a.z};
}
double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Body-to-world rotation R = Rz(heading) Ry(pitch) Rx(roll) (docs/rover-model.md).
struct Rotation {
  double m[3][3];
  explicit Rotation(const SettledState& s) {
    const double ch = std::cos(s.pose.heading_rad), sh = std::sin(s.pose.heading_rad);
    const double cp = std::cos(s.pitch_rad), sp = std::sin(s.pitch_rad);
    const double cr = std::cos(s.roll_rad), sr = std::sin(s.roll_rad);
    const double r[3][3] = {{ch * cp, ch * sp * sr - sh * cr, ch * sp * cr + sh * sr},
                            {sh * cp, sh * sp * sr + ch * cr, sh * sp * cr - ch * sr},
                            {-sp, cp * sr, cp * cr}};
    std::copy(&r[0][0], &r[0][0] + 9, &m[0][0]);
  }
  V3 operator()(V3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};

// Upper bounds on the terrain height for empty-space skipping: at level l the region is cut into
// square blocks of kBlock^(l+1) cells, and each block holds the maximum over itself and its eight
// neighbours (plus one cell, for the bilinear stencil). A ray at (x, y) that stays above its
// block's bound while it moves at most one block horizontally cannot meet the terrain there.
class HeightBounds {
 public:
  static constexpr int kBlock = 4, kLevels = 3;

  HeightBounds(const HeightGrid& g, double cx, double cy, double reach_m) : g_(g) {
    const double r = g.res_m();
    ix0_ = std::max(0, static_cast<int>(std::floor((cx - reach_m - g.x0_m()) / r)));
    iy0_ = std::max(0, static_cast<int>(std::floor((cy - reach_m - g.y0_m()) / r)));
    const int ix1 =
        std::min(g.nx() - 1, static_cast<int>(std::ceil((cx + reach_m - g.x0_m()) / r)));
    const int iy1 =
        std::min(g.ny() - 1, static_cast<int>(std::ceil((cy + reach_m - g.y0_m()) / r)));
    int cells = kBlock;
    for (int l = 0; l < kLevels; ++l, cells *= kBlock) build(l, cells, ix1, iy1);
    for (float z : level_[kLevels - 1].z) top_ = std::max(top_, static_cast<double>(z));
  }
  double top() const { return top_; }  // the highest terrain in the region
  int levels() const { return kLevels; }
  double block_m(int l) const { return level_[l].cells * g_.res_m(); }
  // The bound at grid coordinates (fx, fy) = ((x − x0) / res, (y − y0) / res), computed once by
  // the caller for every level; +inf outside the region: no skipping where nothing is known.
  // Blocks are powers of two cells wide, so multiplying by 1 / cells is the exact division.
  double bound(int l, double fx, double fy) const {
    const Level& L = level_[l];
    const int bx = floor_int((fx - ix0_) * L.inv_cells);
    const int by = floor_int((fy - iy0_) * L.inv_cells);
    if (bx < 0 || by < 0 || bx >= L.nx || by >= L.ny) return INFINITY;
    return L.z[static_cast<std::size_t>(by) * L.nx + bx];
  }

 private:
  struct Level {
    int cells = 0, nx = 0, ny = 0;
    double inv_cells = 0;
    std::vector<float> z;
  };
  // floor(x) for |x| < 2^31 without a libm call (the march's inner loop).
  static int floor_int(double x) {
    const int t = static_cast<int>(x);
    return t - (x < t ? 1 : 0);
  }
  float block_max(int cells, int bx, int by) const {
    float z = -INFINITY;
    const int x0 = std::max(0, ix0_ + bx * cells - 1), y0 = std::max(0, iy0_ + by * cells - 1);
    const int x1 = std::min(g_.nx() - 1, ix0_ + (bx + 1) * cells);
    const int y1 = std::min(g_.ny() - 1, iy0_ + (by + 1) * cells);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) z = std::max(z, g_.at(ix, iy));
    return z;
  }
  void build(int l, int cells, int ix1, int iy1) {
    Level& L = level_[l];
    L.cells = cells;
    L.inv_cells = 1.0 / cells;
    L.nx = (ix1 - ix0_) / cells + 1, L.ny = (iy1 - iy0_) / cells + 1;
    std::vector<float> raw(static_cast<std::size_t>(L.nx) * L.ny);
    for (int by = 0; by < L.ny; ++by)
      for (int bx = 0; bx < L.nx; ++bx)
        raw[static_cast<std::size_t>(by) * L.nx + bx] = block_max(cells, bx, by);
    L.z.assign(raw.size(), -INFINITY);
    for (int by = 0; by < L.ny; ++by)
      for (int bx = 0; bx < L.nx; ++bx) {
        float& z = L.z[static_cast<std::size_t>(by) * L.nx + bx];
        for (int j = std::max(0, by - 1); j <= std::min(L.ny - 1, by + 1); ++j)
          for (int i = std::max(0, bx - 1); i <= std::min(L.nx - 1, bx + 1); ++i)
            z = std::max(z, raw[static_cast<std::size_t>(j) * L.nx + i]);
      }
  }
  const HeightGrid& g_;
  int ix0_ = 0, iy0_ = 0;
  double top_ = -INFINITY;
  Level level_[kLevels];
};

// Finds where rays first pass below the terrain: fine steps of half a cell where the terrain may
// be near, whole blocks where the bounds say it cannot be.
class Marcher {
 public:
  Marcher(const HeightGrid& g, double step_m, const HeightBounds& bounds)
      : g_(g), step_(step_m), bounds_(bounds) {}

  // First t in (t0, t1] with the ray at or below the terrain; -1 if none (or it leaves the grid).
  double first_hit(V3 o, V3 d, double t0, double t1) const {
    const double dxy = std::max(std::sqrt(d.x * d.x + d.y * d.y), 1e-9);
    // Nothing to meet above the highest terrain: start where a downward ray reaches it.
    if (d.z < 0 && o.z + t0 * d.z > bounds_.top()) t0 = (o.z - bounds_.top()) / -d.z;
    if (t0 > t1) return -1;
    double t_prev = t0;
    double f = gap(o, d, t0);
    if (std::isnan(f)) return -1;
    if (f <= 0) return t0;
    for (;;) {
      if (t_prev >= t1) return -1;
      if (d.z >= 0 && o.z + t_prev * d.z > bounds_.top()) return -1;  // rising above everything
      const double t = std::min(t_prev + advance(o, d, t_prev, dxy), t1);
      f = gap(o, d, t);
      if (std::isnan(f)) return -1;
      if (f <= 0) return refine(o, d, t_prev, t);
      t_prev = t;
    }
  }

 private:
  // The longest safe step from t: one block of the coarsest level whose bound the ray clears
  // over the whole step, else the fine step.
  double advance(V3 o, V3 d, double t, double dxy) const {
    const double fx = (o.x + t * d.x - g_.x0_m()) / g_.res_m();
    const double fy = (o.y + t * d.y - g_.y0_m()) / g_.res_m();
    for (int l = bounds_.levels() - 1; l >= 0; --l) {
      const double dt = bounds_.block_m(l) / dxy;
      const double z_low = o.z + (t + (d.z < 0 ? dt : 0.0)) * d.z;
      if (z_low > bounds_.bound(l, fx, fy)) return dt;
    }
    return step_ / dxy;
  }
  // Height of the ray above the terrain at t; NaN off the grid.
  double gap(V3 o, V3 d, double t) const {
    const double x = o.x + t * d.x, y = o.y + t * d.y;
    if (!g_.contains(x, y)) return NAN;
    return o.z + t * d.z - g_.height_m(x, y);
  }
  // The crossing between an above (a) and a below (b) sample: 8 halvings, then one secant step,
  // which is exact where the terrain is planar between the two brackets (~0.1 mm otherwise).
  double refine(V3 o, V3 d, double a, double b) const {
    double fa = gap(o, d, a), fb = gap(o, d, b);
    for (int i = 0; i < 8; ++i) {
      const double m = 0.5 * (a + b), fm = gap(o, d, m);
      if (fm > 0) {
        a = m, fa = fm;
      } else {
        b = m, fb = fm;
      }
    }
    return fa - fb > 0 ? a + (b - a) * fa / (fa - fb) : b;
  }
  const HeightGrid& g_;
  double step_;
  const HeightBounds& bounds_;
};

}  // namespace

void StereoParams::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("stereo parameter ") + what);
  };
  need(width_px >= 1 && width_px <= 5120, "width_px must be in [1, 5120]");
  need(height_px >= 1 && height_px <= 3840, "height_px must be in [1, 3840]");
  need(hfov_deg > 0 && hfov_deg < 180, "hfov_deg must be in (0, 180)");
  need(baseline_m > 0 && std::isfinite(baseline_m), "baseline_m must be positive");
  need(camera_height_m > 0 && std::isfinite(camera_height_m), "camera_height_m must be positive");
  need(range_max_m > 0 && std::isfinite(range_max_m), "range_max_m must be positive");
  need(disparity_sigma_px >= 0 && std::isfinite(disparity_sigma_px),
       "disparity_sigma_px must be >= 0");
  need(march_step_m >= 0 && std::isfinite(march_step_m), "march_step_m must be >= 0");
  need(std::isfinite(tilt_deg + pan_deg + mast_x_m + mast_y_m), "angles/offsets must be finite");
}

double StereoParams::ifov_rad() const {
  return hfov_deg * kDeg / width_px;
}

double StereoParams::depth_sigma_m(double z) const {
  return z * z * disparity_sigma_px / (focal_px() * baseline_m);
}

StereoCamera::StereoCamera(const StereoParams& params, std::uint64_t seed)
    : p_(params), seed_(seed) {
  p_.validate();
}

StereoFrame StereoCamera::capture(const HeightGrid& terrain, const SettledState& rover,
                                  std::uint64_t frame) const {
  const Rotation R(rover);
  const V3 origin{rover.pose.x_m, rover.pose.y_m, rover.z_m};
  const V3 left = origin + R({p_.mast_x_m, p_.mast_y_m + 0.5 * p_.baseline_m, p_.camera_height_m});
  const V3 right = origin + R({p_.mast_x_m, p_.mast_y_m - 0.5 * p_.baseline_m, p_.camera_height_m});
  // Camera axes in the world: forward (optical axis), left, up.
  const double tilt = p_.tilt_deg * kDeg, pan = p_.pan_deg * kDeg;
  const V3 fwd =
      R({std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), -std::sin(tilt)});
  const V3 lft = R({-std::sin(pan), std::cos(pan), 0.0});
  const V3 up = cross(fwd, lft);
  const double step = p_.march_step_m > 0 ? p_.march_step_m : 0.5 * terrain.res_m();
  // Bounds over the cameras' reach plus a coarse block, so that no skip starts outside them.
  const HeightBounds bounds(terrain, left.x, left.y, p_.range_max_m + 4.0);
  const Marcher march(terrain, step, bounds);
  GaussianRng rng(hash_combine(seed_, frame));
  const double ifov = p_.ifov_rad(), cu = 0.5 * p_.width_px, cv = 0.5 * p_.height_px;
  const double ch = std::cos(rover.pose.heading_rad), sh = std::sin(rover.pose.heading_rad);
  StereoFrame out;
  out.points.reserve(static_cast<std::size_t>(p_.width_px) * p_.height_px);
  for (int v = 0; v < p_.height_px; ++v) {
    // Equal angles per pixel (an f-theta lens): elevation by row, azimuth by column.
    const double el = (cv - v - 0.5) * ifov, ce = std::cos(el), se = std::sin(el);
    for (int u = 0; u < p_.width_px; ++u) {
      const double az = (cu - u - 0.5) * ifov;
      const V3 d = ce * std::cos(az) * fwd + ce * std::sin(az) * lft + se * up;
      ++out.rays;
      const double t = march.first_hit(left, d, 0.0, p_.range_max_m);
      if (t < 0) {
        ++(d.z >= 0 ? out.sky : out.out_of_range);
        continue;
      }
      const V3 hit = left + t * d;
      if (p_.both_views) {
        const V3 to_right = right - hit;
        const double dist = std::sqrt(dot(to_right, to_right));
        if (march.first_hit(hit, (1.0 / dist) * to_right, 0.02, dist) >= 0) {
          ++out.occluded_right;
          continue;
        }
      }
      // Range error along the ray from the depth error of FACTS §4.
      const double depth = t * dot(d, fwd), sigma = p_.depth_sigma_m(depth);
      const double t_noisy = t * (depth + sigma * rng.normal()) / depth;
      const V3 q = left + t_noisy * d;
      const double dx = q.x - origin.x, dy = q.y - origin.y;
      out.points.push_back({static_cast<float>(ch * dx + sh * dy),
                            static_cast<float>(-sh * dx + ch * dy), static_cast<float>(q.z)});
      out.sigma_z_m.push_back(static_cast<float>(sigma * t / depth * std::fabs(d.z)));
      out.pixel.push_back(static_cast<std::uint32_t>(v * p_.width_px + u));
    }
  }
  return out;
}

}  // namespace rp::ground
