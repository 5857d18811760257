#pragma once
// Quasi-static rocker-bogie settling on the true terrain, solved with KINSOL (docs/rover-model.md).
#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "ground/rover/geometry.hpp"
#include "ground/terrain/height_grid.hpp"
#include "ground/terrain/local_plane.hpp"

namespace rp::ground {

// No settled state at a pose (a wheel into a wall, a linkage beyond its stops, no convergence),
// or a SUNDIALS failure; what() names the pose and the cause.
class SettleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pose2 {
  double x_m = 0, y_m = 0;  // world position of the body origin (ground under the middle axle)
  double heading_rad = 0;   // counter-clockwise from world +x
};

struct SettleParams {
  int width_samples = 7;  // slices across each wheel's width (0.33 m / 7 ~ one 0.05 m cell), <= 15
  double arc_step_deg = 5.0;       // coarse sampling of each slice's lower half circle, >= 0.5
  int refine_iterations = 30;      // golden-section steps around each candidate sample
  double jacobian_blend_m = 5e-4;  // contacts within ~this of a wheel's min share its Jacobian row
  double residual_tol_m = 1e-7;    // max |wheel gap| accepted as "resting on the terrain"
  double contact_tol_m = 1e-4;     // gap below which a wheel is reported in contact
  // Where Newton stalls from every start (a contact on a kink of the terrain, where a wheel's
  // lowest point jumps between rim slices), the stalled iterate is accepted if no wheel is
  // farther than this from the terrain: far below what the referee measures (0.25 m clearance,
  // 0.35 m wheel drop, FACTS §2) [A].
  double stall_tol_m = 1e-3;
  int max_iterations = 60;  // Newton iterations
  // Mechanical stops: not published; generous assumptions [A] so that only a truly impossible
  // state (a wheel up a wall) is refused. The safety limits (±25 deg, FACTS §2) are the referee's.
  double max_rocker_deg = 45.0;  // |rocker differential|
  double max_bogie_deg = 60.0;   // |bogie joint angle|
  double max_tilt_deg = 75.0;    // beyond this the quasi-static rover has rolled over
};

// Angles follow REP 103 (x forward, y left, z up; R = Rz(heading) Ry(pitch) Rx(roll)):
// roll > 0 = left side up; pitch > 0 = nose DOWN (climbing a slope gives negative pitch).
// Suspension angles are zero in the nominal state, positive = front end of the link down:
// left rocker = +rocker_diff, right rocker = -rocker_diff (differential bar); bogie angles are
// joint angles relative to their rocker.
struct SettledState {
  Pose2 pose;
  double z_m = 0;  // world height of the body origin
  double roll_rad = 0, pitch_rad = 0;
  double tilt_rad = 0;  // angle between body z and world z
  double rocker_diff_rad = 0;
  double bogie_left_rad = 0, bogie_right_rad = 0;
  double belly_clearance_m = 0;  // min distance (along body z) from the pan to terrain under it
  std::array<Vec3, kWheels> axle_m{};     // axle centres, world frame
  std::array<Vec3, kWheels> contact_m{};  // lowest-gap point of each wheel, world frame
  std::array<double, kWheels> gap_m{};    // wheel-terrain vertical gap (0 when resting)
  std::array<bool, kWheels> in_contact{};
  // Each wheel's drop: the terrain's height range along the local plane's normal under its
  // footprint (footprint_drop_m), the plane fitted within 2 m of the pose: the settled
  // counterpart of ACE's wheel-drop bound (FACTS §2.6; docs/rover-model.md, "Wheel drop").
  std::array<double, kWheels> wheel_drop_m{};
  int iterations = 0;
};

// Holds KINSOL's memory between calls (one settle is a few hundred residual evaluations).
// Not thread-safe: one settler per thread.
class RoverSettler {
 public:
  explicit RoverSettler(const RoverGeometry& geometry = {}, const SettleParams& params = {});
  ~RoverSettler();
  RoverSettler(const RoverSettler&) = delete;
  RoverSettler& operator=(const RoverSettler&) = delete;

  SettledState settle(const HeightGrid& terrain, const Pose2& pose);
  const RoverGeometry& geometry() const { return geometry_; }
  const SettleParams& params() const { return params_; }

  struct Kinsol;  // implementation detail (settle.cpp): SUNDIALS objects and per-call inputs

 private:
  SettledState solve_from(const HeightGrid& terrain, const Pose2& pose, int attempt, double tol_m);
  RoverGeometry geometry_;
  SettleParams params_;
  std::unique_ptr<Kinsol> kin_;
};

// The body-frame kinematics behind the solver, exposed for tests and the referee.
// q = {z, roll, pitch, rocker_diff, bogie_left, bogie_right}.
struct SuspensionState {
  double z_m = 0, roll_rad = 0, pitch_rad = 0, rocker_diff_rad = 0, bogie_left_rad = 0,
         bogie_right_rad = 0;
};
std::array<Vec3, kWheels> axle_positions(const RoverGeometry& g, const Pose2& pose,
                                         const SuspensionState& s);
// Belly clearance: min over terrain cells whose centre projects (along body z) onto the pan of the
// pan's height above that point, measured along body z.
double belly_clearance(const RoverGeometry& g, const HeightGrid& terrain, const Pose2& pose,
                       const SuspensionState& s);
// Height range of the terrain cells under a wheel's footprint, along the plane's normal: cells
// within r along the heading (projected onto the plane) and w/2 across it from the axle, both
// measured on the plane's axes.
double footprint_drop_m(const RoverGeometry& g, const HeightGrid& terrain, const LocalPlane& plane,
                        const Vec3& axle, double heading_rad);

}  // namespace rp::ground
