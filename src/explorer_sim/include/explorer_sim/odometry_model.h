// Wheel odometry with optional noise and drift, integrated from the true motion. No ROS here.
#pragma once

#include <cstdint>
#include <random>

#include "explorer_core/types.h"

namespace explorer_sim
{
struct OdometryNoise
{
  double linear_noise{0.0};        ///< translation noise [m/sqrt(m)]: variance proportional to distance
  double angular_noise{0.0};       ///< rotation noise [rad/sqrt(rad)]
  double linear_scale_error{0.0};  ///< measured distance = true distance * (1 + this)
  double yaw_drift{0.0};           ///< heading bias per metre travelled [rad/m]

  bool perfect() const
  {
    return linear_noise == 0.0 && angular_noise == 0.0 && linear_scale_error == 0.0 && yaw_drift == 0.0;
  }
};

// Pose composition and inverse: explorer_core's.
using explorer_core::compose;
using explorer_core::inverse;

/**
 * Odometry as the robot would integrate it: each step's true motion, expressed in the robot frame,
 * is perturbed (scale error, heading drift, Gaussian noise growing with the square root of the
 * motion) and composed onto the odometry pose. Perfect odometry is an exact rigid transform of
 * the true pose (no round-off drift).
 */
class OdometryModel
{
public:
  OdometryModel(const OdometryNoise& noise, uint32_t seed);

  /// Restarts: the true pose `truth` (world frame) becomes `odom_pose` in the odom frame.
  void reset(const explorer_core::Pose2D& truth, const explorer_core::Pose2D& odom_pose);
  /// Integrates the true motion from `before` to `after` (world frame).
  void update(const explorer_core::Pose2D& before, const explorer_core::Pose2D& after);

  const explorer_core::Pose2D& pose() const { return pose_; }
  /// Measured twist for a true twist (v [m/s], w [rad/s]): the scale error applies.
  double measuredLinear(double v) const { return v * (1.0 + noise_.linear_scale_error); }
  void reseed(uint32_t seed) { rng_.seed(seed); }

private:
  OdometryNoise noise_;
  explorer_core::Pose2D pose_;
  explorer_core::Pose2D offset_;  ///< odom <- world, for perfect odometry
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace explorer_sim
