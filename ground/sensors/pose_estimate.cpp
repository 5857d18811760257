#include "ground/sensors/pose_estimate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rp::ground {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

}  // namespace

void PoseEstimateParams::validate() const {
  const double v[] = {scale_sigma, position_walk_m_per_sqrt_m, heading_walk_deg_per_sqrt_m,
                      turn_sigma, z_walk_m_per_sqrt_m};
  const char* n[] = {"scale_sigma", "position_walk_m_per_sqrt_m", "heading_walk_deg_per_sqrt_m",
                     "turn_sigma", "z_walk_m_per_sqrt_m"};
  for (int i = 0; i < 5; ++i)
    if (!(std::isfinite(v[i]) && v[i] >= 0))
      throw std::invalid_argument(std::string("pose estimate parameter ") + n[i] + " must be >= 0");
}

PoseEstimator::PoseEstimator(const PoseEstimateParams& params, std::uint64_t seed)
    : p_(params), rng_(seed) {
  p_.validate();
}

void PoseEstimator::reset(const Pose2& truth, double z_m) {
  // The scale error is drawn once per run: VO's bias makes the error grow with distance.
  scale_ = 1.0 + p_.scale_sigma * rng_.normal();
  last_truth_ = truth;
  last_z_ = z_m;
  est_ = {truth, z_m, 0.0};
}

const PoseEstimate& PoseEstimator::update(const Pose2& truth, double z_m) {
  // The true increment in the previous true body frame, as VO measures it.
  const double c = std::cos(last_truth_.heading_rad), s = std::sin(last_truth_.heading_rad);
  const double wx = truth.x_m - last_truth_.x_m, wy = truth.y_m - last_truth_.y_m;
  const double fx = c * wx + s * wy, fy = -s * wx + c * wy;
  const double turn = wrap(truth.heading_rad - last_truth_.heading_rad);
  const double d = std::hypot(wx, wy), root_d = std::sqrt(d);
  // Errors: scale, random walks growing with sqrt(distance), a turn-proportional heading error.
  const double ex = p_.position_walk_m_per_sqrt_m * root_d * rng_.normal();
  const double ey = p_.position_walk_m_per_sqrt_m * root_d * rng_.normal();
  const double eh =
      std::hypot(p_.heading_walk_deg_per_sqrt_m * kDeg * root_d, p_.turn_sigma * std::fabs(turn)) *
      rng_.normal();
  const double ez = p_.z_walk_m_per_sqrt_m * root_d * rng_.normal();
  const double mx = scale_ * fx + ex, my = scale_ * fy + ey;
  // Compose in the estimate's own frame: heading errors bend the estimated path.
  const double ce = std::cos(est_.pose.heading_rad), se = std::sin(est_.pose.heading_rad);
  est_.pose.x_m += ce * mx - se * my;
  est_.pose.y_m += se * mx + ce * my;
  est_.pose.heading_rad = wrap(est_.pose.heading_rad + turn + eh);
  est_.z_m += (z_m - last_z_) + ez;
  est_.distance_m += d;
  last_truth_ = truth;
  last_z_ = z_m;
  return est_;
}

}  // namespace rp::ground
