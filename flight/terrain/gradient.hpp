#pragma once
// The gradient-convolution heuristic (paper, "Gradient Convolution Heuristic", eqs. 1-4):
//   G_x, G_y = (1/(2r)) (1/4) Sobel * A       (A the heightmap, r its cell size)
//   G_sq     = G_x∘G_x + G_y∘G_y
//   G_c      = k / ΣR · (R * G_sq)            (R the heading-agnostic annulus rover kernel)
// A plain layer: it reads the heightmap and answers G_c at costmap cell centres.
#include <cstdint>
#include <vector>

#include "flight/core/rover_geometry.hpp"
#include "flight/map/heightmap.hpp"

namespace rp::flight {

struct GradientParams {
  bool enabled = false;
  double cost_factor = 200.0;   // k [s/m per unit squared gradient] (assumption; tune per study)
  double inner_radius_m = 0.0;  // annulus; 0 = derive from the wheel geometry
  double outer_radius_m = 0.0;  // annulus; 0 = derive from the wheel geometry
  double min_known_fraction = 0.5;  // of the kernel, for G_c to be defined (else no contribution)

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("cost_factor", cost_factor, "s/m", 0.0, 1e6);
    v("inner_radius_m", inner_radius_m, "m", 0.0, 5.0);
    v("outer_radius_m", outer_radius_m, "m", 0.0, 5.0);
    v("min_known_fraction", min_known_fraction, "", 0.0, 1.0);
  }
  template <class V>
  void check(V& v) {
    v.require(outer_radius_m == 0.0 || outer_radius_m > inner_radius_m,
              "outer_radius_m must exceed inner_radius_m");
  }
};

struct Annulus {
  double inner_m, outer_m;
};
// Closest and farthest any wheel footprint (2r long, w wide) gets to the turn-in-place centre
// (the origin under the middle axle): the paper's "inner" and "outer" kernel radii.
Annulus rover_annulus(const RoverGeometry& rover);

class GradientLayer {
 public:
  GradientLayer(const GradientParams& params, const RoverGeometry& rover, const MapParams& map);

  // Squared gradient magnitude of every heightmap cell; NaN where any of the 3x3 is unknown
  // or on the border.
  void compute_gsq(const Heightmap& map);
  // G_c centred on heightmap cell (ix, iy); the mean over known G_sq cells of the kernel (equal to
  // the paper's normalisation when all are known), times k. NaN when too little is known.
  double cost_at_cell(int ix, int iy) const;
  // G_c over the whole map (figures and tests; not used inside the cycle).
  void compute_cost_map(float* out) const;

  const std::vector<float>& gsq() const { return gsq_; }
  const std::vector<float>& gx() const { return gx_; }
  const std::vector<float>& gy() const { return gy_; }
  int kernel_radius_cells() const { return radius_; }
  // Dense kernel (2R+1)^2, row-major, 1 inside the annulus.
  std::vector<std::uint8_t> dense_kernel() const;
  int kernel_count() const { return static_cast<int>(offsets_.size()); }
  const Annulus& annulus() const { return annulus_; }

 private:
  GradientParams params_;
  Annulus annulus_;
  int n_;
  double cell_;
  int radius_;
  std::vector<std::int32_t> offsets_dx_, offsets_dy_, offsets_;
  std::vector<float> gx_, gy_, gsq_;
};

}  // namespace rp::flight
