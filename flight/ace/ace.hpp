#pragma once
// Step 5: ACE, the approximate clearance evaluation (Otsu et al. 2020; FACTS §2).
// For one pose it bounds, from the heightmap alone, everything the suspension could do there:
//  1. a box per wheel covering its footprint for any attitude/suspension state (grown by margins);
//  2. the wheel rests on the highest ground under it, so its resting height lies between the
//     highest ground that every possible footprint covers and the highest ground in the box
//     (+/- the perception margin); axle = resting height + wheel radius;
//  3. rocker-bogie triangle kinematics at the 2^3 corner combinations of each side, carried as
//     the 8 x 8 = 64 joint left/right combinations (hulling sides separately would pair
//     impossible corners and inflate roll and pitch);
//  4. roll from the rocker-pivot heights (over the wheel track), pitch from the mean rocker
//     rotation, the differential
//     angle, tilt = acos(cos|roll|max · cos|pitch|max);
//  5. belly clearance per ground patch under the pan, the pan tilted with each combination;
//  6. limits: infinite cost (infeasible) on a violation, else a cost from proximity to them.
#include <cstdint>

#include "flight/core/rover_geometry.hpp"
#include "flight/core/types.hpp"
#include "flight/map/heightmap.hpp"

namespace rp::flight {

struct AceParams {
  double step_m = 0.25;                // FACTS §1: evaluation spacing along arcs
  double turn_step_deg = 10.0;         // FACTS §1: spacing along turns in place
  double min_clearance_m = 0.25;       // FACTS §2
  double max_tilt_deg = 30.0;          // FACTS §2
  double max_wheel_drop_m = 0.35;      // FACTS §2: height range in a wheel box (+ margins)
  double max_rocker_deg = 25.0;        // FACTS §2 [A]: differential angle limit
  double max_bogie_deg = 25.0;         // FACTS §2 [A]: bogie-to-rocker angle limit
  double perception_margin_m = 0.015;  // FACTS §2 [S]
  double box_margin_x_m = 0.15;        // [A] wheel box growth along x: suspension travel + slip
  double box_margin_y_m = 0.10;        // [A] wheel box growth along y: position uncertainty
  double max_unknown_fraction = 0.5;   // [A] of a wheel box or of the belly area, else infeasible
  double belly_patch_m = 0.25;         // [A] side of the ground patches under the belly pan
  double tilt_weight_s = 1.0;          // cost [s] at the tilt limit, scaled by (tilt/limit)^2
  double clearance_weight_s = 1.0;     // cost [s] at the clearance limit, by (limit/clearance)^2
  double suspension_weight_s = 1.0;    // cost [s] at the suspension limits, by (angle/limit)^2
  double drop_weight_s = 1.0;          // cost [s] at the wheel-drop limit, by (drop/limit)^2

  template <class V>
  void visit(V& v) {
    v("step_m", step_m, "m", 0.01, 3.0);
    v("turn_step_deg", turn_step_deg, "deg", 1.0, 90.0);
    v("min_clearance_m", min_clearance_m, "m", 0.0, 2.0);
    v("max_tilt_deg", max_tilt_deg, "deg", 1.0, 89.0);
    v("max_wheel_drop_m", max_wheel_drop_m, "m", 0.0, 2.0);
    v("max_rocker_deg", max_rocker_deg, "deg", 1.0, 89.0);
    v("max_bogie_deg", max_bogie_deg, "deg", 1.0, 89.0);
    v("perception_margin_m", perception_margin_m, "m", 0.0, 1.0);
    v("box_margin_x_m", box_margin_x_m, "m", 0.0, 1.0);
    v("box_margin_y_m", box_margin_y_m, "m", 0.0, 1.0);
    v("max_unknown_fraction", max_unknown_fraction, "", 0.0, 1.0);
    v("belly_patch_m", belly_patch_m, "m", 0.05, 2.0);
    v("tilt_weight_s", tilt_weight_s, "s", 0.0, 1e6);
    v("clearance_weight_s", clearance_weight_s, "s", 0.0, 1e6);
    v("suspension_weight_s", suspension_weight_s, "s", 0.0, 1e6);
    v("drop_weight_s", drop_weight_s, "s", 0.0, 1e6);
  }
  template <class V>
  void check(V& v) {
    v.require(step_m <= 3.0, "step_m must not exceed an arc");
  }
};

enum class AceVerdict : std::uint8_t {
  kSafe = 0,
  kUnknownTerrain,  // too little of a wheel box or of the belly area is mapped
  kGeometry,        // no suspension state spans the heights (a link cannot reach)
  kWheelDrop,
  kBogie,
  kRocker,
  kTilt,
  kClearance,
};
const char* to_string(AceVerdict v);

struct AceResult {
  AceVerdict verdict = AceVerdict::kSafe;
  double cost = 0;  // [s]; +inf when infeasible
  double roll_max_deg = 0;
  double pitch_max_deg = 0;
  double tilt_max_deg = 0;
  double clearance_min_m = 0;
  double wheel_drop_max_m = 0;
  double rocker_max_deg = 0;  // |differential angle| bound
  double bogie_max_deg = 0;   // |bogie relative to rocker| bound
  bool feasible() const { return verdict == AceVerdict::kSafe; }
};

// Axle heights of one side → its suspension state (planar triangle kinematics, FACTS §2.3).
struct SideState {
  bool valid = false;
  double rocker_rad = 0;  // rotation of the rocker from nominal, nose up positive
  double bogie_rad = 0;   // rotation of the bogie relative to the rocker, from nominal
  double sin_rocker = 0, cos_rocker = 1;
  double pivot_x_m = 0, pivot_z_m = 0;  // rocker pivot (rover frame x, height)
};

class SideKinematics {
 public:
  explicit SideKinematics(const RoverGeometry& g);
  SideState solve(double front_axle_z, double middle_axle_z, double rear_axle_z) const;

 private:
  double rear_x_, bogie_len_, bogie_sin0_, bogie_cos0_, rb_dx_, rb_dz_;
  double rocker_len_, rocker_sin0_, rocker_cos0_, bp_dx_, bp_dz_;
};

// Terrain heights inside an oriented box and two concentric sub-boxes of it.
struct BoxHeights {
  float lo, hi;            // the whole box: everywhere the wheel may be
  float foot_lo, foot_hi;  // the wheel's nominal footprint (for the wheel drop)
  float inner_hi;          // the part every possible footprint covers (-inf when empty)
  int known, total;
};
struct BoxShape {
  double half_x, half_y;              // whole box
  double foot_half_x, foot_half_y;    // nominal footprint
  double inner_half_x, inner_half_y;  // intersection of all footprints (negative: empty)
};

class Ace {
 public:
  Ace(const AceParams& params, const RoverGeometry& rover);
  AceResult evaluate(const Heightmap& map, const Pose2& pose) const;
  const AceParams& params() const { return p_; }

 private:
  static constexpr int kMaxPatches = 32;
  bool belly_patches(const Heightmap& map, const Pose2& pose, double c, double s,
                     float* patch_h) const;
  AceParams p_;
  RoverGeometry g_;
  SideKinematics side_;
  double wheel_x_[3], wheel_y_[3];  // front, middle, rear (left side; right mirrors y)
  int patch_nu_, patch_nv_;
  double patch_u_[kMaxPatches + 1], patch_v_[kMaxPatches + 1];  // patch edges, rover frame
  double pan_depth_m_;                                          // rocker-pivot axis to pan bottom
  double track_m_;  // lateral distance between the left and right wheel lines (mean)
};

BoxHeights box_heights(const Heightmap& map, double cx, double cy, double cos_h, double sin_h,
                       const BoxShape& shape);

}  // namespace rp::flight
