#include "ground/sensors/stereo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ground/dynamics/gaussian.hpp"
#include "ground/terrain/random.hpp"

namespace rp::ground {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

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
    for (int iy = y0; iy <= y1; ++iy) {
      const float* row = g_.data() + static_cast<std::size_t>(iy) * g_.nx();
      for (int ix = x0; ix <= x1; ++ix) z = std::max(z, row[ix]);
    }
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

// The crossing between a point above the terrain (a, gap fa > 0) and one at or below it (b,
// fb <= 0) along a ray whose gap is gap(t): `halvings` bisections, then one secant step, which is
// exact where the terrain is planar between the two brackets. Inlined: in the plane walk's loop a
// call costs ~1 % of a frame.
template <class Gap>
[[gnu::always_inline]] inline double crossing(const Gap& gap, double a, double b, double fa,
                                              double fb, int halvings) {
  for (int i = 0; i < halvings; ++i) {
    const double mid = 0.5 * (a + b), fm = gap(mid);
    if (fm > 0) {
      a = mid, fa = fm;
    } else {
      b = mid, fb = fm;
    }
  }
  return fa - fb > 0 ? a + (b - a) * fa / (fa - fb) : b;
}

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
  // The crossing between an above (a) and a below (b) sample: 8 halvings, then the secant step
  // (~0.1 mm).
  double refine(V3 o, V3 d, double a, double b) const {
    return crossing([&](double t) { return gap(o, d, t); }, a, b, gap(o, d, a), gap(o, d, b), 8);
  }
  const HeightGrid& g_;
  double step_;
  const HeightBounds& bounds_;
};

// Rays that leave one origin in one vertical plane meet the terrain in the order of their slopes:
// at every horizontal distance a steeper ray is below a shallower one, so the shallower cannot
// reach the terrain before the sample where the steeper one did. A walk along the plane, its
// samples half a grid cell apart horizontally, therefore serves every ray of the plane in one
// pass if the rays come steepest first: each ray resumes where the previous one stopped.
// The bounds skip blocks as in Marcher, for the ray at hand and so for every shallower one.
class PlaneWalk {
 public:
  // `unit`: the plane's horizontal direction.
  PlaneWalk(const HeightGrid& g, double step_m, const HeightBounds& bounds, V3 origin, V3 unit)
      : g_(g), step_(step_m), bounds_(bounds), o_(origin), cx_(unit.x), cy_(unit.y) {}

  // The first horizontal distance s in (0, s_max] where the ray of slope m (dz per horizontal
  // metre) is at or below the terrain, bracketed as Marcher::refine does; -1 if none (or the plane
  // leaves the grid first). Slopes must come in non-decreasing order.
  double first_hit(double m, double s_max) {
    const double top = bounds_.top();
    if (m < 0 && o_.z + s(k_) * m > top) {  // nothing to meet above the highest terrain
      k_ = std::max(k_, static_cast<long>((o_.z - top) / -m / step_));
    }
    for (;;) {
      if (s(k_) > s_max || k_ >= k_end_) {  // the ray ends between two samples
        if (s(k_ - 1) >= s_max) return -1;
        const double f = gap(m, s_max);
        return f <= 0 ? refine(m, s(k_ - 1), s_max, above(m), f) : -1;
      }
      if (m >= 0 && o_.z + s(k_) * m > top) return -1;  // rising above everything
      const double h = height(k_);
      if (std::isnan(h)) {  // off the grid: no ray of this plane meets anything beyond
        k_end_ = k_;
        continue;
      }
      const double f = o_.z + s(k_) * m - h;
      if (f <= 0) return k_ == 0 ? 0.0 : refine(m, s(k_ - 1), s(k_), above(m), f);
      k_prev_ = k_, h_prev_ = h;
      k_ += advance(m);
    }
  }

 private:
  double s(long k) const { return static_cast<double>(k) * step_; }
  double x(double s) const { return o_.x + s * cx_; }
  double y(double s) const { return o_.y + s * cy_; }
  // HeightGrid::height_m at grid coordinates (fx, fy) in [0, n - 1], the same value without its
  // clamps and libm-free bounds (the walk's inner loop).
  double bilinear(double fx, double fy) const {
    const int nx = g_.nx(), ny = g_.ny();
    if (nx < 2 || ny < 2)
      return g_.height_m(g_.x0_m() + fx * g_.res_m(), g_.y0_m() + fy * g_.res_m());
    const int ix = std::min(static_cast<int>(fx), nx - 2),
              iy = std::min(static_cast<int>(fy), ny - 2);
    const double tx = fx - ix, ty = fy - iy;
    const float* z = g_.data() + static_cast<std::size_t>(iy) * nx + ix;
    const double z00 = z[0], z10 = z[1], z01 = z[nx], z11 = z[nx + 1];
    return (1 - ty) * ((1 - tx) * z00 + tx * z10) + ty * ((1 - tx) * z01 + tx * z11);
  }
  // The terrain at horizontal distance s along the plane, NaN off the grid; (fx, fy) its grid
  // coordinates.
  [[gnu::always_inline]] double terrain_at(double s, double* fx, double* fy) const {
    const double xs = x(s), ys = y(s);
    if (!g_.contains(xs, ys)) return NAN;
    *fx = (xs - g_.x0_m()) / g_.res_m(), *fy = (ys - g_.y0_m()) / g_.res_m();
    return bilinear(*fx, *fy);
  }
  // The gap at sample k - 1, where the ray is above the terrain: from the last sample taken if
  // that was the one.
  double above(double m) const {
    return k_prev_ == k_ - 1 ? o_.z + s(k_prev_) * m - h_prev_ : gap(m, s(k_ - 1));
  }
  // The terrain at sample k, kept for the next ray, which often stops at the same sample.
  double height(long k) {
    if (k != k_height_) k_height_ = k, h_ = terrain_at(s(k), &fx_, &fy_);
    return h_;
  }
  // Samples to move on: the coarsest block the ray clears over its whole length, else one.
  // A coarser level's bound is at least the finer one's and its block is longer, so a ray that
  // fails the finest level fails them all: it is tried first (most samples are near the ground).
  // Called right after height(k_), whose grid coordinates it reuses.
  long advance(double m) const {
    const double sk = s(k_);
    auto clears = [&](int l) {
      const double z_low = o_.z + (sk + (m < 0 ? bounds_.block_m(l) : 0.0)) * m;
      return z_low > bounds_.bound(l, fx_, fy_);
    };
    if (!clears(0)) return 1;
    int l = bounds_.levels() - 1;
    while (l > 0 && !clears(l)) --l;
    return std::max(1L, static_cast<long>(bounds_.block_m(l) / step_));
  }
  [[gnu::always_inline]] double gap(double m, double s) const {
    double fx, fy;
    return o_.z + s * m - terrain_at(s, &fx, &fy);
  }
  // The crossing between an above (a, gap fa > 0) and a below (b, fb <= 0) point, as
  // Marcher::refine but with 4 halvings: the secant step on 1/16 of the 2.5 cm sample spacing.
  double refine(double m, double a, double b, double fa, double fb) const {
    return crossing([&](double t) { return gap(m, t); }, a, b, fa, fb, 4);
  }
  const HeightGrid& g_;
  double step_;
  const HeightBounds& bounds_;
  V3 o_;
  double cx_, cy_;
  long k_ = 0, k_end_ = std::numeric_limits<long>::max(), k_height_ = -1, k_prev_ = -1;
  double h_ = NAN, h_prev_ = NAN, fx_ = 0, fy_ = 0;
};

// atan2 within 2e-6 rad (a minimax polynomial on [0, 1] and the octant's symmetries): it only
// picks a ray's azimuth bin, and costs a fraction of libm's on the frame's 220k rays.
double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (hi == 0) return 0;
  const double t = lo / hi, t2 = t * t;
  double a =
      t * (0.99997726 +
           t2 * (-0.33262347 +
                 t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
  if (ay > ax) a = 0.5 * kPi - a;
  if (x < 0) a = kPi - a;
  return y < 0 ? -a : a;
}

// A ray for walk_planes: its azimuth bin, slope (dz per horizontal metre) and horizontal reach.
struct PlaneRay {
  long bin;
  double slope, s_max_m;
};

// Azimuth bins of bin_rad, centred on multiples of bin_rad from the azimuth of (ax, ay): a ray
// of the bin is taken along the bin's centre azimuth (at most half a bin off its own).
class AzimuthBins {
 public:
  AzimuthBins(double ax, double ay, double bin_rad)
      : az0_(std::atan2(ay, ax)), c0_(std::cos(az0_)), s0_(std::sin(az0_)), bin_(bin_rad) {
    half_ = static_cast<long>(std::ceil(kPi / bin_rad)) + 1;
    unit_.resize(static_cast<std::size_t>(2 * half_ + 1));
    for (long b = -half_; b <= half_; ++b) {
      const double az = az0_ + static_cast<double>(b) * bin_;
      unit_[static_cast<std::size_t>(b + half_)] = {std::cos(az), std::sin(az), 0.0};
    }
  }
  // The bin of the horizontal direction (x, y).
  long index(double x, double y) const {
    const double b = fast_atan2(c0_ * y - s0_ * x, c0_ * x + s0_ * y) / bin_ + 0.5;
    const long t = static_cast<long>(b);
    return t - (b < t ? 1 : 0);  // floor(b), without a libm call
  }
  // The bin's centre direction, a horizontal unit vector.
  V3 unit(long b) const { return unit_[static_cast<std::size_t>(b + half_)]; }

 private:
  double az0_, c0_, s0_, bin_;
  long half_ = 0;
  std::vector<V3> unit_;
};

// Buffers reused from frame to frame by each thread: a frame's ~10 MB of temporaries would
// otherwise be fresh pages every frame (their page faults cost as much as the walks).
struct Scratch {
  std::vector<V3> dir;
  std::vector<double> t_hit, s;
  std::vector<PlaneRay> rays;
  std::vector<std::size_t> which, start, fill;
  std::vector<std::uint32_t> order;
  std::vector<char> hidden;
};

// The first crossing of each ray from o into s (horizontal distance along its bin's plane, -1 if
// none within its reach): one PlaneWalk per bin, its rays steepest first.
void walk_planes(const HeightGrid& g, double step_m, const HeightBounds& bounds, V3 o,
                 const AzimuthBins& bins, const std::vector<PlaneRay>& rays, Scratch& w,
                 std::vector<double>& s) {
  s.assign(rays.size(), -1.0);
  if (rays.empty()) return;
  long lo = std::numeric_limits<long>::max(), hi = std::numeric_limits<long>::min();
  for (const PlaneRay& r : rays) lo = std::min(lo, r.bin), hi = std::max(hi, r.bin);
  // Counting sort by bin, then each bin by slope.
  std::vector<std::size_t>& start = w.start;
  start.assign(static_cast<std::size_t>(hi - lo + 2), 0);
  for (const PlaneRay& r : rays) ++start[static_cast<std::size_t>(r.bin - lo + 1)];
  for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  std::vector<std::uint32_t>& order = w.order;
  order.resize(rays.size());
  w.fill.assign(start.begin(), start.end() - 1);
  // Filled from the last pixel (the lowest row, the steepest rays), so that each bin comes nearly
  // in slope order and an insertion sort finishes it.
  for (std::size_t i = rays.size(); i-- > 0;)
    order[w.fill[static_cast<std::size_t>(rays[i].bin - lo)]++] = static_cast<std::uint32_t>(i);
  for (long b = lo; b <= hi; ++b) {
    const auto first = order.begin() + static_cast<long>(start[static_cast<std::size_t>(b - lo)]);
    const auto last =
        order.begin() + static_cast<long>(start[static_cast<std::size_t>(b - lo + 1)]);
    if (first == last) continue;
    for (auto it = first + 1; it < last; ++it) {
      const std::uint32_t r = *it;
      auto j = it;
      for (; j > first && rays[*(j - 1)].slope > rays[r].slope; --j) *j = *(j - 1);
      *j = r;
    }
    PlaneWalk walk(g, step_m, bounds, o, bins.unit(b));
    for (auto it = first; it != last; ++it)
      s[*it] = walk.first_hit(rays[*it].slope, rays[*it].s_max_m);
  }
}

// Each pixel's ray from the left camera (the stereo reference), in pixel order, given the
// camera's axes in the world. Equal angles per pixel (an f-theta lens): elevation by row,
// azimuth by column.
void pixel_rays(const StereoParams& p, V3 fwd, V3 lft, V3 up, std::vector<V3>& dir) {
  const double ifov = p.ifov_rad(), cu = 0.5 * p.width_px, cv = 0.5 * p.height_px;
  dir.resize(static_cast<std::size_t>(p.width_px) * p.height_px);
  std::vector<double> cos_az(p.width_px), sin_az(p.width_px);
  for (int u = 0; u < p.width_px; ++u) {
    const double az = (cu - u - 0.5) * ifov;
    cos_az[u] = std::cos(az), sin_az[u] = std::sin(az);
  }
  for (int v = 0; v < p.height_px; ++v) {
    const double el = (cv - v - 0.5) * ifov, ce = std::cos(el), se = std::sin(el);
    for (int u = 0; u < p.width_px; ++u)
      dir[static_cast<std::size_t>(v) * p.width_px + u] =
          ce * cos_az[u] * fwd + ce * sin_az[u] * lft + se * up;
  }
}

// What one frame's marching needs: the terrain, its bounds, the sample step, the cameras.
struct FrameGeometry {
  const HeightGrid& terrain;
  const HeightBounds& bounds;
  double step_m, range_m;
  V3 left, right;
};

// Each ray's first crossing from the left camera into w.t_hit (t along w.dir, -1 if none within
// range). Binned, each ray is walked along its bin's azimuth, and w.dir becomes that direction.
void left_hits(const FrameGeometry& f, const AzimuthBins* bins, Scratch& w) {
  const std::size_t n = w.dir.size();
  w.t_hit.resize(n);
  if (!bins) {
    const Marcher march(f.terrain, f.step_m, f.bounds);
    for (std::size_t i = 0; i < n; ++i)
      w.t_hit[i] = march.first_hit(f.left, w.dir[i], 0.0, f.range_m);
    return;
  }
  w.rays.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const V3 d = w.dir[i];
    const double dxy = std::max(std::sqrt(d.x * d.x + d.y * d.y), 1e-9);
    w.rays[i] = {bins->index(d.x, d.y), d.z / dxy, f.range_m * dxy};
  }
  walk_planes(f.terrain, f.step_m, f.bounds, f.left, *bins, w.rays, w, w.s);
  for (std::size_t i = 0; i < n; ++i) {
    // The ray as walked: its elevation, its bin's azimuth.
    const double dxy = w.rays[i].s_max_m / f.range_m;
    const V3 c = bins->unit(w.rays[i].bin);
    w.dir[i] = {dxy * c.x, dxy * c.y, w.dir[i].z};
    w.t_hit[i] = w.s[i] < 0 ? -1.0 : w.s[i] / dxy;
  }
}

// Marks in w.hidden the hits the right camera cannot see: the terrain cuts the sight line before
// its last 2 cm (the hit's own surface).
void right_hidden(const FrameGeometry& f, const AzimuthBins* bins, Scratch& w) {
  const std::size_t n = w.dir.size();
  if (!bins) {
    const Marcher march(f.terrain, f.step_m, f.bounds);
    for (std::size_t i = 0; i < n; ++i) {
      if (w.t_hit[i] < 0) continue;
      const V3 hit = f.left + w.t_hit[i] * w.dir[i], to_right = f.right - hit;
      const double dist = std::sqrt(dot(to_right, to_right));
      w.hidden[i] = march.first_hit(hit, (1.0 / dist) * to_right, 0.02, dist) >= 0;
    }
    return;
  }
  w.rays.clear(), w.which.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (w.t_hit[i] < 0) continue;
    const V3 hit = f.left + w.t_hit[i] * w.dir[i], rel = hit - f.right;
    const double s_hit = std::sqrt(rel.x * rel.x + rel.y * rel.y);
    if (s_hit < 1e-9) continue;
    // The surface point at the hit's distance on its bin's plane from the right camera, so that
    // the walk's sight line ends on the terrain as the true one does.
    const long b = bins->index(rel.x, rel.y);
    const V3 c = bins->unit(b);
    const double x = f.right.x + s_hit * c.x, y = f.right.y + s_hit * c.y;
    const double dz = (f.terrain.contains(x, y) ? f.terrain.height_m(x, y) : hit.z) - f.right.z;
    const double dist = std::sqrt(s_hit * s_hit + dz * dz);
    w.rays.push_back({b, dz / s_hit, s_hit * std::max(0.0, 1.0 - 0.02 / dist)});
    w.which.push_back(i);
  }
  walk_planes(f.terrain, f.step_m, f.bounds, f.right, *bins, w.rays, w, w.s);
  for (std::size_t j = 0; j < w.which.size(); ++j) w.hidden[w.which[j]] = w.s[j] >= 0;
}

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
  need(azimuth_bin_px >= 0 && azimuth_bin_px <= 4, "azimuth_bin_px must be in [0, 4]");
  need(std::isfinite(tilt_deg + pan_deg + mast_x_m + mast_y_m), "angles/offsets must be finite");
}

double StereoParams::ifov_rad() const {
  return hfov_deg * kDeg / width_px;
}

namespace {
// FACTS §4: sigma_Z = Z² sigma_d / (f b), with f b given: a frame takes it once, not with each of
// its ~100k points (two divisions each).
double depth_sigma(double z, double sigma_d_px, double f_times_b) {
  return z * z * sigma_d_px / f_times_b;
}
}  // namespace

double StereoParams::depth_sigma_m(double z) const {
  return depth_sigma(z, disparity_sigma_px, focal_px() * baseline_m);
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
  const std::size_t n = static_cast<std::size_t>(p_.width_px) * p_.height_px;
  thread_local Scratch w;
  pixel_rays(p_, fwd, lft, up, w.dir);
  const std::vector<V3>& dir = w.dir;
  const FrameGeometry geometry{terrain, bounds, step, p_.range_max_m, left, right};
  const bool binned = p_.azimuth_bin_px > 0;
  const AzimuthBins bins(fwd.x, fwd.y, binned ? p_.azimuth_bin_px * p_.ifov_rad() : 1.0);
  left_hits(geometry, binned ? &bins : nullptr, w);
  w.hidden.assign(n, 0);
  if (p_.both_views) right_hidden(geometry, binned ? &bins : nullptr, w);
  const std::vector<double>& t_hit = w.t_hit;
  const std::vector<char>& hidden = w.hidden;
  GaussianRng rng(hash_combine(seed_, frame));
  const double f_times_b = p_.focal_px() * p_.baseline_m;
  const double ch = std::cos(rover.pose.heading_rad), sh = std::sin(rover.pose.heading_rad);
  StereoFrame out;
  out.rays = static_cast<int>(n);
  out.points.reserve(n);
  out.sigma_z_m.reserve(n);
  out.pixel.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const V3 d = dir[i];
    const double t = t_hit[i];
    if (t < 0) {
      ++(d.z >= 0 ? out.sky : out.out_of_range);
      continue;
    }
    if (hidden[i]) {
      ++out.occluded_right;
      continue;
    }
    // Range error along the ray from the depth error of FACTS §4.
    const double depth = t * dot(d, fwd),
                 sigma = depth_sigma(depth, p_.disparity_sigma_px, f_times_b);
    const double t_noisy = t * (depth + sigma * rng.normal()) / depth;
    const V3 q = left + t_noisy * d;
    const double dx = q.x - origin.x, dy = q.y - origin.y;
    out.points.push_back({static_cast<float>(ch * dx + sh * dy),
                          static_cast<float>(-sh * dx + ch * dy), static_cast<float>(q.z)});
    out.sigma_z_m.push_back(static_cast<float>(sigma * t / depth * std::fabs(d.z)));
    out.pixel.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

}  // namespace rp::ground
