#pragma once
// The rover as the flight software models it (FACTS.md §3: Perseverance, from JPL's URDF).
// Frame: x forward, y left, z up; origin on the ground under the middle axle.
// The ground simulator keeps its own copy of the true rover: the flight's model is a parameter
// of the flight, and the two may differ on purpose.
namespace rp::flight {

struct RoverGeometry {
  double wheel_radius_m = 0.2625;   // FACTS §3
  double wheel_width_m = 0.33;      // FACTS §3
  double front_x_m = 1.185;         // FACTS §3
  double middle_x_m = 0.0;          // FACTS §3
  double rear_x_m = -1.075;         // FACTS §3
  double front_rear_y_m = 1.0625;   // FACTS §3, |y| of front and rear wheels
  double middle_y_m = 1.1845;       // FACTS §3
  double rocker_pivot_x_m = 0.304;  // FACTS §3
  double rocker_pivot_y_m = 0.800;  // FACTS §3, |y|
  double rocker_pivot_z_m = 0.893;  // FACTS §3, height above flat ground
  double bogie_pivot_x_m = -0.450;  // FACTS §3
  double bogie_pivot_z_m = 0.663;   // FACTS §3
  double belly_length_m = 1.90;     // FACTS §3
  double belly_width_m = 1.40;      // FACTS §3
  double belly_clearance_m = 0.60;  // FACTS §3, nominal on flat ground
  double belly_center_x_m = 0.055;  // assumption: midway between front and rear axles

  template <class V>
  void visit(V& v) {
    v("wheel_radius_m", wheel_radius_m, "m", 0.05, 1.0);
    v("wheel_width_m", wheel_width_m, "m", 0.05, 1.0);
    v("front_x_m", front_x_m, "m", 0.1, 3.0);
    v("middle_x_m", middle_x_m, "m", -1.0, 1.0);
    v("rear_x_m", rear_x_m, "m", -3.0, -0.1);
    v("front_rear_y_m", front_rear_y_m, "m", 0.1, 3.0);
    v("middle_y_m", middle_y_m, "m", 0.1, 3.0);
    v("rocker_pivot_x_m", rocker_pivot_x_m, "m", -2.0, 2.0);
    v("rocker_pivot_y_m", rocker_pivot_y_m, "m", 0.1, 3.0);
    v("rocker_pivot_z_m", rocker_pivot_z_m, "m", 0.1, 3.0);
    v("bogie_pivot_x_m", bogie_pivot_x_m, "m", -3.0, 1.0);
    v("bogie_pivot_z_m", bogie_pivot_z_m, "m", 0.1, 3.0);
    v("belly_length_m", belly_length_m, "m", 0.1, 4.0);
    v("belly_width_m", belly_width_m, "m", 0.1, 4.0);
    v("belly_clearance_m", belly_clearance_m, "m", 0.05, 2.0);
    v("belly_center_x_m", belly_center_x_m, "m", -2.0, 2.0);
  }
  template <class V>
  void check(V& v) {
    v.require(front_x_m > middle_x_m && middle_x_m > rear_x_m,
              "wheels must be ordered front > middle > rear in x");
    v.require(bogie_pivot_x_m > rear_x_m && bogie_pivot_x_m < middle_x_m,
              "bogie pivot must lie between middle and rear axles");
    v.require(rocker_pivot_z_m > belly_clearance_m, "rocker pivot must be above the belly pan");
  }
};

}  // namespace rp::flight
