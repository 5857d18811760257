// Golombek CFA model, seeded rock placement, roughness and rock rasterisation (FACTS §5).
#include "ground/terrain/cfa.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ground/terrain/random.hpp"

namespace rp::ground {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Rocks are drawn per square tile so that a rock's existence does not depend on the extent asked
// for; 10 m keeps a tile's expected count in the hundreds at high CFA.
constexpr double kTileM = 10.0;
constexpr std::uint64_t kRockStream = 0x524f434b53ull;   // "ROCKS"
constexpr std::uint64_t kNoiseStream = 0x4e4f495345ull;  // "NOISE"

// Composite Simpson rule with n (even) intervals; fixed n keeps the result deterministic.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

// Poisson count with mean lambda: unit-rate arrivals in [0, lambda). O(lambda) draws, which is
// the number of rocks drawn anyway; exact for any lambda (no underflow of exp(-lambda)).
int poisson(Rng& rng, double lambda) {
  int n = 0;
  double t = -std::log(rng.uniform_open0());
  while (t < lambda) {
    ++n;
    t -= std::log(rng.uniform_open0());
  }
  return n;
}

// Diameter from n(D) ~ e^(-qD) / D^2 on [d_min, d_max]: propose from 1/D^2 (inverse CDF in 1/D),
// accept with e^(-q (D - d_min)) <= 1. Exact; acceptance is high because small rocks dominate.
double sample_diameter(Rng& rng, double q, double d_min, double d_max) {
  const double u_hi = 1.0 / d_min, u_lo = 1.0 / d_max;
  for (;;) {
    const double d = 1.0 / (u_hi - rng.uniform() * (u_hi - u_lo));
    if (rng.uniform() < std::exp(-q * (d - d_min))) return d;
  }
}

std::uint64_t tile_seed(std::uint64_t seed, long long ix, long long iy) {
  std::uint64_t h = hash_combine(seed, kRockStream);
  h = hash_combine(h, static_cast<std::uint64_t>(ix));
  return hash_combine(h, static_cast<std::uint64_t>(iy));
}

void draw_tile(const RandomTerrainParams& p, long long ix, long long iy, std::vector<Rock>& out) {
  const CfaModel model{p.cfa};
  const double lambda = model.rocks_per_m2(p.d_min_m, p.d_max_m) * kTileM * kTileM;
  Rng rng(tile_seed(p.seed, ix, iy));
  const int n = poisson(rng, lambda);
  for (int i = 0; i < n; ++i) {
    Rock r;
    r.x_m = (static_cast<double>(ix) + rng.uniform()) * kTileM;
    r.y_m = (static_cast<double>(iy) + rng.uniform()) * kTileM;
    r.diameter_m = sample_diameter(rng, model.q(), p.d_min_m, p.d_max_m);
    const double u_height = rng.uniform(), u_bury = rng.uniform();
    r.height_m =
        (p.height_ratio_min + u_height * (p.height_ratio_max - p.height_ratio_min)) * r.diameter_m;
    r.bury = p.bury_min + u_bury * (p.bury_max - p.bury_min);
    out.push_back(r);
  }
}

// Quintic smoothstep: C2-continuous value noise, no visible lattice creases.
double smooth(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Mean over a cell of the sum of squared interpolation weights in one axis: the factor by which
// interpolation lowers the lattice variance (once per axis).
double weight_square_mean() {
  return simpson(
      [](double t) {
        const double s = smooth(t);
        return (1 - s) * (1 - s) + s * s;
      },
      0.0, 1.0, 1000);
}

struct Octave {
  double wavelength_m;
  double amplitude;  // multiplies lattice values in [-1, 1)
  std::uint64_t seed;
  double offset_x_m, offset_y_m;  // decorrelates the lattices of different octaves
};

std::vector<Octave> octaves(const RandomTerrainParams& p) {
  std::vector<Octave> out;
  double variance = 0;
  const double w2 = weight_square_mean();
  int o = 0;
  for (double lam = p.rough_max_wavelength_m; lam >= p.rough_min_wavelength_m * (1 - 1e-9);
       lam *= 0.5, ++o) {
    const std::uint64_t s = hash_combine(hash_combine(p.seed, kNoiseStream), o);
    const double a = std::pow(lam, p.rough_hurst);
    out.push_back(
        {lam, a, s, unit_from_bits(mix64(s + 1)) * lam, unit_from_bits(mix64(s + 2)) * lam});
    variance += a * a * (1.0 / 3.0) * w2 * w2;  // lattice values uniform in [-1, 1): variance 1/3
  }
  const double scale = variance > 0 ? p.rough_rms_m / std::sqrt(variance) : 0.0;
  for (auto& oc : out) oc.amplitude *= scale;
  return out;
}

// Per-axis lattice index and interpolation weight for each cell coordinate.
struct AxisSamples {
  std::vector<long long> i0;
  std::vector<double> s;
};

AxisSamples axis_samples(double origin_m, double res_m, int n, double wavelength_m,
                         double offset_m) {
  AxisSamples a;
  a.i0.resize(n);
  a.s.resize(n);
  for (int i = 0; i < n; ++i) {
    const double f = (origin_m + i * res_m - offset_m) / wavelength_m;
    const double fl = std::floor(f);
    a.i0[i] = static_cast<long long>(fl);
    a.s[i] = smooth(f - fl);
  }
  return a;
}

void add_octave(const Octave& oc, HeightGrid& g) {
  const AxisSamples ax = axis_samples(g.x0_m(), g.res_m(), g.nx(), oc.wavelength_m, oc.offset_x_m);
  const AxisSamples ay = axis_samples(g.y0_m(), g.res_m(), g.ny(), oc.wavelength_m, oc.offset_y_m);
  // Lattice values for the span touched, hashed from (octave seed, lattice index).
  const long long lx0 = ax.i0.front(), ly0 = ay.i0.front();
  const long long lnx = ax.i0.back() - lx0 + 2, lny = ay.i0.back() - ly0 + 2;
  std::vector<double> lat(static_cast<std::size_t>(lnx * lny));
  for (long long j = 0; j < lny; ++j) {
    for (long long i = 0; i < lnx; ++i) {
      const std::uint64_t h =
          hash_combine(hash_combine(oc.seed, static_cast<std::uint64_t>(lx0 + i)),
                       static_cast<std::uint64_t>(ly0 + j));
      lat[j * lnx + i] = oc.amplitude * (2.0 * unit_from_bits(h) - 1.0);
    }
  }
  for (int iy = 0; iy < g.ny(); ++iy) {
    const double* r0 = &lat[(ay.i0[iy] - ly0) * lnx];
    const double* r1 = r0 + lnx;
    const double sy = ay.s[iy];
    for (int ix = 0; ix < g.nx(); ++ix) {
      const long long c = ax.i0[ix] - lx0;
      const double sx = ax.s[ix];
      const double a = r0[c] + sx * (r0[c + 1] - r0[c]);
      const double b = r1[c] + sx * (r1[c + 1] - r1[c]);
      g.at(ix, iy) = static_cast<float>(g.at(ix, iy) + (a + sy * (b - a)));
    }
  }
}

}  // namespace

double CfaModel::cfa_at(double d_m) const {
  return k * std::exp(-q() * d_m);
}

double CfaModel::number_density(double d_m) const {
  return 4.0 * k * q() / kPi * std::exp(-q() * d_m) / (d_m * d_m);
}

double CfaModel::rocks_per_m2(double d_min_m, double d_max_m) const {
  // Substituting u = 1/D turns e^(-qD)/D^2 dD into the smooth e^(-q/u) du.
  const double qq = q();
  const double integral =
      simpson([qq](double u) { return std::exp(-qq / u); }, 1.0 / d_max_m, 1.0 / d_min_m, 4096);
  return 4.0 * k * qq / kPi * integral;
}

double CfaModel::truncated_cfa_at(double d_m, double d_min_m, double d_max_m) const {
  if (d_m > d_max_m) return 0.0;
  return cfa_at(std::max(d_m, d_min_m)) - cfa_at(d_max_m);
}

double CfaModel::measured_cfa_variance(double d_m, double d_min_m, double d_max_m,
                                       double area_m2) const {
  const double lo = std::max(d_m, d_min_m);
  if (lo >= d_max_m) return 0.0;
  // (pi D^2 / 4)^2 n(D) = (pi k q / 4) D^2 e^(-qD); its antiderivative is closed-form.
  const double qq = q();
  auto prim = [qq](double d) {
    return -std::exp(-qq * d) * (d * d / qq + 2 * d / (qq * qq) + 2 / (qq * qq * qq));
  };
  return kPi * k * qq / 4.0 * (prim(d_max_m) - prim(lo)) / area_m2;
}

double Rock::profile_m(double r_m) const {
  const double radius = 0.5 * diameter_m;
  if (r_m >= radius || diameter_m <= 0) return 0.0;
  // Ellipsoid (semi-axes a horizontal, c vertical) centred bury*c below ground, sized so that
  // the exposed cap has footprint radius `radius` and height `height_m`.
  const double c = height_m / (1.0 - bury);
  const double a2 = radius * radius / (1.0 - bury * bury);
  return c * (std::sqrt(std::max(0.0, 1.0 - r_m * r_m / a2)) - bury);
}

std::vector<Rock> place_rocks(const RandomTerrainParams& p, double x_min_m, double x_max_m,
                              double y_min_m, double y_max_m) {
  std::vector<Rock> all;
  const auto tx0 = static_cast<long long>(std::floor(x_min_m / kTileM));
  const auto tx1 = static_cast<long long>(std::floor(x_max_m / kTileM));
  const auto ty0 = static_cast<long long>(std::floor(y_min_m / kTileM));
  const auto ty1 = static_cast<long long>(std::floor(y_max_m / kTileM));
  for (long long iy = ty0; iy <= ty1; ++iy) {
    for (long long ix = tx0; ix <= tx1; ++ix) draw_tile(p, ix, iy, all);
  }
  std::vector<Rock> out;
  for (const Rock& r : all) {
    if (r.x_m < x_min_m || r.x_m >= x_max_m || r.y_m < y_min_m || r.y_m >= y_max_m) continue;
    if (std::hypot(r.x_m, r.y_m) - 0.5 * r.diameter_m < p.clear_radius_m) continue;
    out.push_back(r);
  }
  return out;
}

double measured_cfa(const std::vector<Rock>& rocks, double d_m, double area_m2) {
  double sum = 0;
  for (const Rock& r : rocks) {
    if (r.diameter_m >= d_m) sum += 0.25 * kPi * r.diameter_m * r.diameter_m;
  }
  return sum / area_m2;
}

void add_roughness(const RandomTerrainParams& p, HeightGrid& grid) {
  if (p.rough_rms_m <= 0 || grid.nx() == 0 || grid.ny() == 0) return;
  for (const Octave& oc : octaves(p)) add_octave(oc, grid);
}

void stamp_rock(const Rock& rock, const HeightGrid& base, HeightGrid& grid) {
  const double radius = 0.5 * rock.diameter_m, res = grid.res_m();
  const int ix0 = std::max(0, static_cast<int>(std::ceil((rock.x_m - radius - grid.x0_m()) / res)));
  const int ix1 = std::min(grid.nx() - 1,
                           static_cast<int>(std::floor((rock.x_m + radius - grid.x0_m()) / res)));
  const int iy0 = std::max(0, static_cast<int>(std::ceil((rock.y_m - radius - grid.y0_m()) / res)));
  const int iy1 = std::min(grid.ny() - 1,
                           static_cast<int>(std::floor((rock.y_m + radius - grid.y0_m()) / res)));
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double dy = grid.cell_y_m(iy) - rock.y_m;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double h = rock.profile_m(std::hypot(grid.cell_x_m(ix) - rock.x_m, dy));
      if (h <= 0) continue;
      const float z = static_cast<float>(base.at(ix, iy) + h);
      if (z > grid.at(ix, iy)) grid.at(ix, iy) = z;
    }
  }
}

}  // namespace rp::ground
