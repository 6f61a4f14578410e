// Pure maths of the adaptive pure pursuit controller: lookahead, curvature, speed regulation and
// rate limits as inline free functions (after Nav2 Regulated Pure Pursuit, regulation_functions.hpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace explorer_controller
{
inline double clampTo(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

/// Lookahead distance [m] = lookahead_time [s] * |speed| [m/s], clamped to [min_lookahead, max_lookahead].
inline double adaptiveLookahead(double speed, double lookahead_time, double min_lookahead, double max_lookahead)
{
  return clampTo(lookahead_time * std::fabs(speed), min_lookahead, max_lookahead);
}

/**
 * Curvature [1/m] of the arc that leaves the robot origin along its heading (+x) and passes through
 * the point (x, y) given in the robot frame: kappa = 2 y / (x^2 + y^2) (Coulter 1992). Positive to
 * the left. 0 for the origin itself.
 */
inline double curvatureToPoint(double x, double y)
{
  const double d2 = x * x + y * y;
  return d2 > 1e-12 ? 2.0 * y / d2 : 0.0;
}

/// Speed scale in [0, 1] for the arc curvature: 1 while the radius 1/|kappa| >= min_radius, else radius / min_radius.
inline double curvatureSpeedScale(double curvature, double min_radius)
{
  const double k = std::fabs(curvature);
  if (min_radius <= 0.0 || k * min_radius <= 1.0)
    return 1.0;
  return 1.0 / (k * min_radius);
}

/// Speed scale in [0, 1] for the heading error [rad] to the path tangent: 1 - |error| / slowdown_angle.
inline double headingSpeedScale(double heading_error, double slowdown_angle)
{
  return clampTo(1.0 - std::fabs(heading_error) / slowdown_angle, 0.0, 1.0);
}

/**
 * Speed scale in [0, 1] for the obstacles the arc ahead closes in on: clearance_ahead /
 * slowdown_clearance once the arc brings the robot's edge `approach` [m] or more closer to an
 * obstacle than it is now (clearance_now - clearance_ahead >= approach), 1 while it brings it no
 * closer (a wall the robot drives along, an obstacle it leaves behind), blended linearly in
 * between so the speed does not jump. Clearances [m] from the robot's edge (closingClearance).
 */
inline double proximitySpeedScale(double clearance_now, double clearance_ahead, double slowdown_clearance,
                                  double approach)
{
  const double closing = clearance_now - clearance_ahead;
  if (slowdown_clearance <= 0.0 || !(closing > 0.0))
    return 1.0;
  const double weight = approach > 0.0 ? clampTo(closing / approach, 0.0, 1.0) : 1.0;
  return 1.0 - weight * (1.0 - clampTo(clearance_ahead / slowdown_clearance, 0.0, 1.0));
}

/// Highest speed [m/s] from which the robot stops within `distance` [m] at deceleration `decel` [m/s^2].
inline double brakingSpeed(double distance, double decel)
{
  return distance > 0.0 ? std::sqrt(2.0 * decel * distance) : 0.0;
}

/**
 * Speed limit [m/s] over the last stretch of the path: linear from `cruise` at `approach_distance`
 * to zero at the goal, never above the braking speed for the remaining distance, floored at
 * `min_speed` so the robot arrives.
 * @param remaining distance to the goal along the path [m]
 */
inline double approachSpeedLimit(double remaining, double approach_distance, double cruise, double min_speed,
                                 double decel)
{
  double v = cruise;
  if (approach_distance > 0.0 && remaining < approach_distance)
    v = cruise * std::max(remaining, 0.0) / approach_distance;
  v = std::min(v, brakingSpeed(remaining, decel));
  return std::max(v, min_speed);
}

/// Moves `current` towards `target` by at most max_rate * dt.
inline double rateLimit(double target, double current, double max_rate, double dt)
{
  const double step = max_rate * dt;
  return clampTo(target, current - step, current + step);
}

/**
 * Turn rate [rad/s] for turning in place by `angle_error` [rad]: gain * error, its magnitude clamped
 * to [min_rate, max_rate] and to the rate from which the turn can stop within the remaining angle
 * at `max_accel` [rad/s^2] (no overshoot), so it is scaled to the remaining angle.
 */
inline double rotateCommand(double angle_error, double gain, double min_rate, double max_rate, double max_accel)
{
  const double e = std::fabs(angle_error);
  double w = clampTo(gain * e, min_rate, max_rate);
  w = std::min(w, std::max(brakingSpeed(e, max_accel), 0.5 * min_rate));
  return angle_error >= 0.0 ? w : -w;
}

}  // namespace explorer_controller
