#pragma once
// The Golombek rock size-frequency model and seeded rock placement (FACTS §5).
#include <vector>

#include "ground/terrain/terrain.hpp"

namespace rp::ground {

// F_k(D) = k exp(-q(k) D), q(k) = 1.79 + 0.152 / k: cumulative fractional area covered by rocks of
// diameter >= D [m] (FACTS §5, Golombek et al.).
struct CfaModel {
  double k = 0.07;

  double q() const { return 1.79 + 0.152 / k; }
  double cfa_at(double d_m) const;
  // Number density n(D) [rocks / m^2 / m] = (4 k q / pi) e^(-qD) / D^2 (FACTS §5, derived).
  double number_density(double d_m) const;
  // Expected rocks per m^2 with d_min <= D <= d_max.
  double rocks_per_m2(double d_min_m, double d_max_m) const;
  // Expected fractional area of rocks with D >= d_m when only [d_min, d_max] is drawn:
  // F_k(max(D, d_min)) - F_k(d_max), zero above d_max.
  double truncated_cfa_at(double d_m, double d_min_m, double d_max_m) const;
  // Variance of the measured fractional area of rocks >= d_m on an area of area_m2 (Poisson
  // counts, each rock contributing its own area): (1/A) * integral (pi D^2/4)^2 n(D) dD.
  double measured_cfa_variance(double d_m, double d_min_m, double d_max_m, double area_m2) const;
};

// Rocks whose centres lie in [x_min, x_max) x [y_min, y_max). Rocks are drawn per 10 m tile, each
// tile seeded from (seed, tile), so a rock exists independently of the region asked for: a larger
// extent contains the same rocks. Deterministic on every platform (own distributions).
std::vector<Rock> place_rocks(const RandomTerrainParams& p, double x_min_m, double x_max_m,
                              double y_min_m, double y_max_m);

// Measured fractional area of rocks with diameter >= d_m (sum of footprint areas / area).
double measured_cfa(const std::vector<Rock>& rocks, double d_m, double area_m2);

// Adds the multi-scale roughness of p (seeded value noise, a function of world x, y only) to grid.
void add_roughness(const RandomTerrainParams& p, HeightGrid& grid);

// Raises every cell under the rock by its profile above `base` (the ground without rocks), keeping
// the max over rocks: grid = max(grid, base + profile).
void stamp_rock(const Rock& rock, const HeightGrid& base, HeightGrid& grid);

}  // namespace rp::ground
