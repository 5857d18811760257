// Nominal rocker-bogie points and the link lengths they imply (FACTS §3).
#include "ground/rover/geometry.hpp"

#include <cmath>

namespace rp::ground {
namespace {

double distance_xz(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x - b.x, a.z - b.z);
}

}  // namespace

const char* wheel_name(int wheel) {
  static const char* const names[kWheels] = {"left front",  "left middle",  "left rear",
                                             "right front", "right middle", "right rear"};
  return (wheel >= 0 && wheel < kWheels) ? names[wheel] : "?";
}

Vec3 RoverGeometry::axle_nominal_m(int wheel) const {
  const double side = wheel < kRightFront ? 1.0 : -1.0;
  switch (wheel % 3) {
    case 0:
      return {front_x_m, side * front_y_m, wheel_radius_m};
    case 1:
      return {middle_x_m, side * middle_y_m, wheel_radius_m};
    default:
      return {rear_x_m, side * rear_y_m, wheel_radius_m};
  }
}

double RoverGeometry::rocker_front_link_m() const {
  return distance_xz(rocker_pivot_m, axle_nominal_m(kLeftFront));
}
double RoverGeometry::rocker_bogie_link_m() const {
  return distance_xz(rocker_pivot_m, bogie_pivot_m);
}
double RoverGeometry::bogie_middle_link_m() const {
  return distance_xz(bogie_pivot_m, axle_nominal_m(kLeftMiddle));
}
double RoverGeometry::bogie_rear_link_m() const {
  return distance_xz(bogie_pivot_m, axle_nominal_m(kLeftRear));
}

}  // namespace rp::ground
