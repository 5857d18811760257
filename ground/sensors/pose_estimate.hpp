#pragma once
// The rover's own pose estimate: visual odometry that integrates each true motion increment with
// errors, so it drifts from the truth as the rover drives (docs/ground-sim.md, "Pose estimate").
// None of the error magnitudes is published for Perseverance's VO: all are assumptions [A] of the
// order reported for MER/MSL visual odometry (about 1-2 % of distance travelled).
#include <cstdint>

#include "ground/dynamics/gaussian.hpp"
#include "ground/rover/settle.hpp"

namespace rp::ground {

struct PoseEstimateParams {
  double scale_sigma = 0.01;                 // per-run odometry scale error, 1 sigma [A]
  double position_walk_m_per_sqrt_m = 0.01;  // random walk of x/y per sqrt(metre) [A]
  double heading_walk_deg_per_sqrt_m = 0.1;  // heading random walk per sqrt(metre) [A]
  double turn_sigma = 0.005;                 // heading error as a fraction of the angle turned [A]
  double z_walk_m_per_sqrt_m = 0.005;        // height random walk per sqrt(metre) [A]
  static PoseEstimateParams perfect() { return {0, 0, 0, 0, 0}; }
  void validate() const;  // throws std::invalid_argument naming the member
};

struct PoseEstimate {
  Pose2 pose;
  double z_m = 0;
  double distance_m = 0;  // true distance integrated so far
};

// reset(true start) -> update(true pose) after each motion. Deterministic for a seed: the error
// drawn at each update depends only on the seed and the sequence of true increments.
class PoseEstimator {
 public:
  explicit PoseEstimator(const PoseEstimateParams& params = {}, std::uint64_t seed = 1);
  void reset(const Pose2& truth, double z_m = 0);
  const PoseEstimate& update(const Pose2& truth, double z_m);
  const PoseEstimate& estimate() const { return est_; }

 private:
  PoseEstimateParams p_;
  GaussianRng rng_;
  double scale_ = 1;  // 1 + this run's scale error
  Pose2 last_truth_;
  double last_z_ = 0;
  PoseEstimate est_;
};

}  // namespace rp::ground
