#pragma once
// Perseverance-class rocker-bogie geometry (FACTS §3, from JPL's released URDF). Body frame: x
// forward, y left, z up; origin on the ground under the middle axle in the nominal (flat) state.
#include <array>

namespace rp::ground {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// Wheel order used in every per-wheel array.
enum Wheel : int { kLeftFront, kLeftMiddle, kLeftRear, kRightFront, kRightMiddle, kRightRear };
constexpr int kWheels = 6;
const char* wheel_name(int wheel);  // "left front", ...

// Left-side points; the right side mirrors y. Lengths in metres, nominal (flat-ground) state.
struct RoverGeometry {
  double wheel_radius_m = 0.2625;  // FACTS §3
  double wheel_width_m = 0.33;     // FACTS §3
  // Axle x (front / middle / rear) and |y| (FACTS §3); axle height = wheel radius on flat ground.
  double front_x_m = 1.185, middle_x_m = 0.0, rear_x_m = -1.075;
  double front_y_m = 1.0625, middle_y_m = 1.1845, rear_y_m = 1.0625;
  Vec3 rocker_pivot_m{0.304, 0.800, 0.893};  // FACTS §3
  Vec3 bogie_pivot_m{-0.450, 0.920, 0.663};  // FACTS §3
  // Belly pan: FACTS §3 gives its size (~1.90 x 1.40 m) and the nominal clearance (~0.60 m); its x
  // position is not published: assumed centred between the front and rear axles [A].
  double belly_length_m = 1.90, belly_width_m = 1.40;
  double belly_height_m = 0.60;
  double belly_center_x_m = 0.055;  // (1.185 + -1.075) / 2 [A]

  Vec3 axle_nominal_m(int wheel) const;  // axle centre in the body frame, nominal state
  // Link lengths implied by the points above; FACTS §3 lists 1.083 / 0.788 / 0.602 / 0.742 m.
  double rocker_front_link_m() const;
  double rocker_bogie_link_m() const;
  double bogie_middle_link_m() const;
  double bogie_rear_link_m() const;
};

}  // namespace rp::ground
