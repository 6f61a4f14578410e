// Differential-drive kinematics with speed, turn-rate and acceleration limits. No ROS here.
#pragma once

#include <algorithm>
#include <cmath>

#include "explorer_core/types.h"

namespace explorer_sim
{
struct DiffDriveLimits
{
  double max_linear_velocity{0.5};       ///< |v| limit [m/s]
  double max_angular_velocity{2.0};      ///< |w| limit [rad/s]
  double max_linear_acceleration{1.0};   ///< [m/s^2]
  double max_angular_acceleration{3.0};  ///< [rad/s^2]
};

/// Moves `current` towards `target` by at most `max_delta` (>= 0).
inline double approach(double current, double target, double max_delta)
{
  return current + std::clamp(target - current, -max_delta, max_delta);
}

/**
 * Pose after driving with constant linear velocity v [m/s] and angular velocity w [rad/s] for dt
 * [s]: the exact circular arc of radius v/w (a straight line when w is ~0), in the pose's frame.
 */
inline explorer_core::Pose2D integrateArc(const explorer_core::Pose2D& p, double v, double w, double dt)
{
  explorer_core::Pose2D q;
  const double dth = w * dt;
  if (std::abs(dth) < 1e-9)
  {
    // Second-order expansion of the arc, exact to rounding for such small turns.
    const double mid = p.yaw + 0.5 * dth;
    q.x = p.x + v * dt * std::cos(mid);
    q.y = p.y + v * dt * std::sin(mid);
  }
  else
  {
    const double r = v / w;
    q.x = p.x + r * (std::sin(p.yaw + dth) - std::sin(p.yaw));
    q.y = p.y - r * (std::cos(p.yaw + dth) - std::cos(p.yaw));
  }
  q.yaw = explorer_core::normalizeAngle(p.yaw + dth);
  return q;
}

/**
 * A Kobuki-like base: the commanded twist is clamped to the speed limits and reached with bounded
 * acceleration; within one step the twist is constant and the pose follows integrateArc().
 */
class DiffDriveRobot
{
public:
  explicit DiffDriveRobot(const DiffDriveLimits& limits = DiffDriveLimits()) : limits_(limits) {}

  /// New (v, w) after dt [s] of accelerating towards the command (v_cmd [m/s], w_cmd [rad/s]).
  void accelerate(double v_cmd, double w_cmd, double dt)
  {
    v_cmd = std::clamp(v_cmd, -limits_.max_linear_velocity, limits_.max_linear_velocity);
    w_cmd = std::clamp(w_cmd, -limits_.max_angular_velocity, limits_.max_angular_velocity);
    v_ = approach(v_, v_cmd, limits_.max_linear_acceleration * dt);
    w_ = approach(w_, w_cmd, limits_.max_angular_acceleration * dt);
  }
  /// Pose reached after dt [s] at the current twist (not applied; see setPose()).
  explorer_core::Pose2D predict(double dt) const { return integrateArc(pose_, v_, w_, dt); }

  void setPose(const explorer_core::Pose2D& p) { pose_ = p; }
  void stop() { v_ = w_ = 0.0; }
  const explorer_core::Pose2D& pose() const { return pose_; }
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return w_; }
  const DiffDriveLimits& limits() const { return limits_; }

private:
  DiffDriveLimits limits_;
  explorer_core::Pose2D pose_;
  double v_{0.0};
  double w_{0.0};
};

}  // namespace explorer_sim
