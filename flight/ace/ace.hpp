#pragma once
// Step 5: ACE, the approximate clearance evaluation (Otsu et al. 2020; FACTS §2), relative to the
// local terrain plane (the costmap's 2 m fit; docs/flight.md, "ACE in the terrain's plane").
// For one pose it bounds, from the heightmap alone, everything the suspension could do there:
//  0. the rover resting rigidly on the plane defines the plane frame (u along the heading, v to
//     the left, w along the plane normal); every map cell is measured in it;
//  1. a box per wheel, centred under that wheel's axle in the plane frame and sized (at
//     construction) from an articulation range — rocker, bogie and body roll off the plane — plus
//     the body origin's shift along a sloped plane and the position margin, so that it contains
//     the footprint of a settled wheel whose state lies in that range. The bounds found must stay
//     in the range (else the next wider range is tried);
//  2. the wheel rests on the highest ground under it: its axle lies between the lowest ground in
//     the box + r and the highest + r (narrowed from below by ground every footprint covers),
//     +/- the perception margin; the wheel drop is the box's height range (+ margins);
//  3. rocker-bogie triangle kinematics at the 2^3 corner combinations of each side, carried as
//     the 8 x 8 = 64 joint left/right combinations (hulling sides separately would pair
//     impossible corners and inflate roll and pitch);
//  4. relative roll from the rocker-pivot heights (over the wheel track), relative pitch from the
//     mean rocker rotation, the differential angle; world tilt <= plane tilt + relative tilt;
//  5. belly clearance per ground patch under the pan (patches grown by how far the pan can move),
//     the pan tilted with each combination;
//  6. limits: infinite cost (infeasible) on a violation, else a cost from proximity to them.
#include <cstdint>

#include "flight/core/rover_geometry.hpp"
#include "flight/core/types.hpp"
#include "flight/map/heightmap.hpp"

namespace rp::flight {

constexpr int kMaxBellyPatches = 32;  // per side of the belly pan

// ACE's code revision: raised by every change that can move a verdict (not by speed-ups that
// keep every verdict). The learned heuristic's labels are ACE verdicts, so a model records the
// revision it was trained on and the flight refuses one of another (flight/learned).
//   1: the plane-frame ACE with the scan windows grown by a cell's span (main b473f96).
constexpr std::uint16_t kAceRevision = 1;

struct AceParams {
  double step_m = 0.25;                // FACTS §1: evaluation spacing along arcs
  double turn_step_deg = 10.0;         // FACTS §1: spacing along turns in place
  double min_clearance_m = 0.25;       // FACTS §2
  double max_tilt_deg = 30.0;          // FACTS §2
  double max_wheel_drop_m = 0.35;      // FACTS §2: height range across a wheel box, along the
                                       // plane normal (+ margins); docs/flight.md
  double max_rocker_deg = 25.0;        // FACTS §2 [A]: differential angle limit
  double max_bogie_deg = 25.0;         // FACTS §2 [A]: bogie-to-rocker angle limit
  double perception_margin_m = 0.015;  // FACTS §2 [S]
  double position_margin_m = 0.05;     // [A] wheel box growth for the pose's execution error
  // [A] The widest articulation range the wheel boxes are sized for, as rotations off the local
  // plane: each rocker, each bogie, the body's roll. Boxes for 1/4, 2/4, 3/4 and all of it are
  // tried in turn; bounds beyond the widest make the pose infeasible (geometry).
  double box_rocker_deg = 12.0;
  double box_bogie_deg = 24.0;
  double box_roll_deg = 12.0;
  double max_origin_offset_m = 0.25;  // [A] body origin above/below the plane the boxes allow
                                      // for (it shifts the rover along a sloped plane); beyond
                                      // it, infeasible (geometry)
  double max_relief_m = 1.0;  // [A] ground up to this far off the plane is found by the box scans
  double max_unknown_fraction = 0.5;  // [A] of a wheel box or of the belly area, else infeasible
  double belly_patch_m = 0.10;        // [A] side of the ground patches under the belly pan
  double tilt_weight_s = 1.0;         // cost [s] at the tilt limit, scaled by (tilt/limit)^2
  double clearance_weight_s = 1.0;    // cost [s] at the clearance limit, by (limit/clearance)^2
  double suspension_weight_s = 1.0;   // cost [s] at the suspension limits, by (angle/limit)^2
  double drop_weight_s = 1.0;         // cost [s] at the wheel-drop limit, by (drop/limit)^2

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
    v("position_margin_m", position_margin_m, "m", 0.0, 1.0);
    v("box_rocker_deg", box_rocker_deg, "deg", 0.0, 45.0);
    v("box_bogie_deg", box_bogie_deg, "deg", 0.0, 60.0);
    v("box_roll_deg", box_roll_deg, "deg", 0.0, 45.0);
    v("max_origin_offset_m", max_origin_offset_m, "m", 0.0, 2.0);
    v("max_relief_m", max_relief_m, "m", 0.0, 5.0);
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
  double cost = 0;               // [s]; +inf when infeasible
  double roll_max_deg = 0;       // world roll bound: the plane's roll + the relative roll bound
  double pitch_max_deg = 0;      // world pitch bound: the plane's pitch + the relative pitch bound
  double tilt_max_deg = 0;       // world tilt bound: the plane's tilt + the relative tilt bound
  double plane_tilt_deg = 0;     // the local plane's tilt
  double relative_tilt_deg = 0;  // bound on the body's tilt off the plane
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

// The bogie alone, from the middle and rear axle heights: the first half of SideKinematics::solve.
struct BogieState {
  bool valid = false;
  double rad = 0;                       // rotation from nominal, off the plane
  double pivot_x_m = 0, pivot_z_m = 0;  // bogie pivot (rover frame x, height)
};

class SideKinematics {
 public:
  explicit SideKinematics(const RoverGeometry& g);
  SideState solve(double front_axle_z, double middle_axle_z, double rear_axle_z) const;
  // solve() in two steps, so that corners sharing the middle and rear heights share the bogie.
  BogieState bogie(double middle_axle_z, double rear_axle_z) const;
  SideState rocker(const BogieState& bogie, double front_axle_z) const;

 private:
  double rear_x_, bogie_len_, bogie_sin0_, bogie_cos0_, rb_dx_, rb_dz_;
  double rocker_len_, rocker_sin0_, rocker_cos0_, bp_dx_, bp_dz_;
};

// The rover resting rigidly on the local plane at a pose: u along the heading, v to the left, w
// along the plane normal, origin on the plane under the body origin.
struct PlaneFrame {
  double ox = 0, oy = 0, oz = 0;  // origin, world
  double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, n[3] = {0, 0, 1};
  PlaneFrame(const TerrainPlane& plane, const Pose2& pose);
  PlaneFrame() = default;
};

// Terrain heights (along the plane normal) inside a box of the plane frame and inside a
// concentric sub-box of it.
struct BoxHeights {
  float lo, hi;    // the whole box: everywhere the wheel may touch
  float inner_hi;  // the part every possible footprint covers (-inf when empty)
  int known, total;
};
struct BoxShape {
  double u, v;                        // centre, plane frame
  double half_x, half_y;              // whole box
  double inner_half_x, inner_half_y;  // inner box (negative: empty)
};

// How far each wheel's axle can move, in the plane frame, from where it sits for the rover
// resting rigidly on the plane, over an articulation range: each rocker rotated off the plane
// (body pitch + differential) up to max_rocker_rad, the body pitch within the same range, each
// bogie turned on its rocker up to max_bogie_rad, the body rolled off the plane up to
// max_roll_rad (index: front, middle, rear).
struct WheelTravel {
  double along_m[3], across_m[3];
  double max_rocker_rad, max_bogie_rad;  // the range it was computed for
  double lateral_tilt_rad;  // the widest roll of a wheel off the plane (widens its footprint)
  double lateral_sin, lateral_cos;  // of lateral_tilt_rad
};
WheelTravel wheel_travel(const RoverGeometry& g, double max_rocker_rad, double max_bogie_rad,
                         double max_roll_rad);

struct BellyGround;  // ace.cpp

class Ace {
 public:
  Ace(const AceParams& params, const RoverGeometry& rover);
  // `plane`: the local terrain plane at the pose (Costmap::plane_at).
  AceResult evaluate(const Heightmap& map, const TerrainPlane& plane, const Pose2& pose) const;
  const AceParams& params() const { return p_; }
  // Box travel for each articulation range tried, narrowest first.
  static constexpr int kTravelLevels = 4;
  const WheelTravel& travel(int level) const { return travel_[level]; }

 private:
  static constexpr int kMaxPatches = kMaxBellyPatches;
  bool evaluate_at(const Heightmap& map, const PlaneFrame& f, const WheelTravel& travel,
                   const BoxHeights* boxes, AceResult& r) const;
  BoxShape wheel_box(const PlaneFrame& f, const WheelTravel& travel, int side, int w) const;
  double shift_u(const PlaneFrame& f) const;
  double shift_v(const PlaneFrame& f) const;
  bool belly_ground(const Heightmap& map, const PlaneFrame& f, double grow_u, double grow_v,
                    BellyGround* ground) const;
  AceParams p_;
  RoverGeometry g_;
  SideKinematics side_;
  WheelTravel travel_[kTravelLevels];
  double wheel_x_[3], wheel_y_[3];  // front, middle, rear (left side; right mirrors y)
  int patch_nu_, patch_nv_;
  double patch_u_[kMaxPatches + 1], patch_v_[kMaxPatches + 1];  // patch edges, rover frame
  double pan_depth_m_;                                          // rocker-pivot axis to pan bottom
  double track_m_;  // lateral distance between the left and right wheel lines (mean)
};

// Heights in `count` (1 to Ace::kTravelLevels) concentric boxes in one scan: each of shapes[1..]
// must contain the one before (articulation ranges, narrowest first), out[k] for shapes[k].
void box_heights(const Heightmap& map, const PlaneFrame& f, const BoxShape* shapes, int count,
                 double relief_m, BoxHeights* out);

}  // namespace rp::flight
