// Parameters of the adaptive pure pursuit controller, with validation. No ROS here.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer_controller
{
/**
 * Every tunable of AdaptivePurePursuit. Lengths [m], times [s], speeds [m/s], [rad/s], angles [rad].
 * The robot keys (robot_radius, max_*) come from the robot profile (config/turtlebot2_kobuki.yaml),
 * the rest from config/controller.yaml; the defaults are Kobuki values.
 */
struct ControllerParams
{
  // Robot profile (defaults: explorer_core::RobotProfile).
  double robot_radius{explorer_core::defaultRobotProfile().robot_radius};
  double max_linear_velocity{explorer_core::defaultRobotProfile().max_linear_velocity};
  double max_angular_velocity{explorer_core::defaultRobotProfile().max_angular_velocity};
  double max_linear_acceleration{explorer_core::defaultRobotProfile().max_linear_acceleration};
  double max_angular_acceleration{explorer_core::defaultRobotProfile().max_angular_acceleration};

  // Pure pursuit (Coulter 1992) with a speed-scaled lookahead (Nav2 Regulated Pure Pursuit).
  double desired_linear_velocity{0.3};  ///< cruise speed, <= max_linear_velocity
  double lookahead_time{1.2};           ///< lookahead = lookahead_time * |v|, clamped to [min, max]
  double min_lookahead{0.25};
  double max_lookahead{0.9};
  /// When the arc to the lookahead point is blocked (pure pursuit cutting a corner at a door jamb),
  /// nearer points on the path are tried, halving the lookahead down to this [m].
  double blocked_min_lookahead{0.1};
  double progress_search_distance{1.0};  ///< how far ahead of the last progress the projection looks

  // Speed regulation.
  double regulated_min_radius{0.9};    ///< below this arc radius speed scales with radius / this
  double heading_slowdown_angle{1.2};  ///< speed scale 1 - |heading error| / this (the paper's adaptive PP)
  /// [m] where the arc ahead brings the robot's edge closer to a scan point than it is now, and
  /// closer than this, speed scales with that clearance / this (a wall beside does not slow it).
  /// The planner's safety_margin: a path followed as planned is not slowed down by it.
  double obstacle_slowdown_clearance{0.10};
  double obstacle_slowdown_approach{0.02};  ///< [m] ... fully once the arc closes in by this much (lidar noise)
  double min_regulated_velocity{0.05};       ///< floor of the regulated cruise speed
  double approach_distance{0.4};             ///< slow down over this last stretch of the path
  double min_approach_velocity{0.05};

  // Rotation in place.
  double rotate_to_heading_threshold{0.785};  ///< |angle to the lookahead point| above: rotate in place
  double rotate_exit_threshold{0.3};          ///< ... and back to driving below this (hysteresis)
  double rotate_gain{2.0};                    ///< turn rate = gain * angle error, clamped
  double min_rotate_velocity{0.25};
  double max_rotate_velocity{1.5};

  // Goal.
  double xy_goal_tolerance{0.05};
  bool use_goal_yaw{true};  ///< turn to the last pose's heading at the goal
  double yaw_goal_tolerance{0.1};

  // Safety: the robot disc swept along the commanded arc (scan points and, optionally, the map).
  double collision_horizon{1.5};        ///< [s] arc length checked = horizon * desired speed ...
  double min_collision_distance{0.35};  ///< ... but at least this [m]
  double collision_margin{0.03};        ///< added to robot_radius for the swept disc
  double collision_step{0.025};         ///< arc sampling step [m]
  double stop_distance{0.05};           ///< blocked when the first contact on the arc is this close [m]
  double resume_distance{0.05};         ///< blocked until the contact is stop + this away (hysteresis)
  bool use_map_collision{true};         ///< also check the occupied cells of the map, when one is given
  int map_occupied_threshold{65};       ///< map values >= this are obstacles

  // Recovery paths (an escape move out of a tight spot, on the controller's escape_path input):
  // the robot is already inside the usual margin, so the swept disc is the robot plus this much,
  // and it drives slowly.
  double recovery_collision_margin{0.01};  ///< [m] added to robot_radius on recovery paths
  double recovery_velocity{0.1};           ///< [m/s] cruise on recovery paths
  /// [m] on recovery paths, an obstacle inside the disc blocks once the arc brings it this much
  /// closer (3 sigma of the lidar's range noise; 1 mm otherwise): leaving a slot parallel to its sides
  /// is not stopped by the jitter of the points beside the robot.
  double recovery_approach_tolerance{0.03};

  /// Empty when valid, otherwise the first offending parameter with its value.
  std::string validate() const
  {
    std::ostringstream why;
    auto positive = [&](const char* name, double v) {
      if (why.tellp() == 0 && !(std::isfinite(v) && v > 0.0))
        why << name << " must be a positive number, got " << v;
    };
    auto non_negative = [&](const char* name, double v) {
      if (why.tellp() == 0 && !(std::isfinite(v) && v >= 0.0))
        why << name << " must be >= 0, got " << v;
    };
    auto check = [&](bool ok, const std::string& text) {
      if (why.tellp() == 0 && !ok)
        why << text;
    };
    positive("robot_radius", robot_radius);
    positive("max_linear_velocity", max_linear_velocity);
    positive("max_angular_velocity", max_angular_velocity);
    positive("max_linear_acceleration", max_linear_acceleration);
    positive("max_angular_acceleration", max_angular_acceleration);
    positive("desired_linear_velocity", desired_linear_velocity);
    check(desired_linear_velocity <= max_linear_velocity,
          "desired_linear_velocity " + std::to_string(desired_linear_velocity) + " exceeds max_linear_velocity " +
              std::to_string(max_linear_velocity));
    non_negative("lookahead_time", lookahead_time);
    positive("min_lookahead", min_lookahead);
    positive("max_lookahead", max_lookahead);
    positive("blocked_min_lookahead", blocked_min_lookahead);
    check(min_lookahead <= max_lookahead, "min_lookahead " + std::to_string(min_lookahead) +
                                              " exceeds max_lookahead " + std::to_string(max_lookahead));
    positive("progress_search_distance", progress_search_distance);
    non_negative("regulated_min_radius", regulated_min_radius);
    positive("heading_slowdown_angle", heading_slowdown_angle);
    non_negative("obstacle_slowdown_clearance", obstacle_slowdown_clearance);
    non_negative("obstacle_slowdown_approach", obstacle_slowdown_approach);
    positive("min_regulated_velocity", min_regulated_velocity);
    check(min_regulated_velocity <= desired_linear_velocity,
          "min_regulated_velocity " + std::to_string(min_regulated_velocity) + " exceeds desired_linear_velocity " +
              std::to_string(desired_linear_velocity));
    non_negative("approach_distance", approach_distance);
    positive("min_approach_velocity", min_approach_velocity);
    check(min_approach_velocity <= desired_linear_velocity,
          "min_approach_velocity " + std::to_string(min_approach_velocity) + " exceeds desired_linear_velocity " +
              std::to_string(desired_linear_velocity));
    positive("rotate_to_heading_threshold", rotate_to_heading_threshold);
    check(rotate_to_heading_threshold <= M_PI,
          "rotate_to_heading_threshold must be <= pi, got " + std::to_string(rotate_to_heading_threshold));
    positive("rotate_exit_threshold", rotate_exit_threshold);
    check(rotate_exit_threshold < rotate_to_heading_threshold,
          "rotate_exit_threshold " + std::to_string(rotate_exit_threshold) +
              " must be below rotate_to_heading_threshold " + std::to_string(rotate_to_heading_threshold));
    positive("rotate_gain", rotate_gain);
    positive("min_rotate_velocity", min_rotate_velocity);
    positive("max_rotate_velocity", max_rotate_velocity);
    check(min_rotate_velocity <= max_rotate_velocity, "min_rotate_velocity " + std::to_string(min_rotate_velocity) +
                                                          " exceeds max_rotate_velocity " +
                                                          std::to_string(max_rotate_velocity));
    check(max_rotate_velocity <= max_angular_velocity, "max_rotate_velocity " + std::to_string(max_rotate_velocity) +
                                                           " exceeds max_angular_velocity " +
                                                           std::to_string(max_angular_velocity));
    positive("xy_goal_tolerance", xy_goal_tolerance);
    positive("yaw_goal_tolerance", yaw_goal_tolerance);
    non_negative("collision_horizon", collision_horizon);
    non_negative("min_collision_distance", min_collision_distance);
    non_negative("collision_margin", collision_margin);
    non_negative("recovery_collision_margin", recovery_collision_margin);
    positive("recovery_velocity", recovery_velocity);
    non_negative("recovery_approach_tolerance", recovery_approach_tolerance);
    check(recovery_velocity <= max_linear_velocity, "recovery_velocity " + std::to_string(recovery_velocity) +
                                                        " exceeds max_linear_velocity " +
                                                        std::to_string(max_linear_velocity));
    positive("collision_step", collision_step);
    non_negative("stop_distance", stop_distance);
    non_negative("resume_distance", resume_distance);
    check(map_occupied_threshold >= 1 && map_occupied_threshold <= 100,
          "map_occupied_threshold must be in 1..100, got " + std::to_string(map_occupied_threshold));
    return why.str();
  }
};

/**
 * Calls `f(name, field)` for every parameter, so that one key list serves every loader (the
 * nodelet's rosparam reader, the yaml-cpp reader of the config test). Key = field name.
 */
template <class F>
void forEachParam(ControllerParams& p, F&& f)
{
  f("robot_radius", p.robot_radius);
  f("max_linear_velocity", p.max_linear_velocity);
  f("max_angular_velocity", p.max_angular_velocity);
  f("max_linear_acceleration", p.max_linear_acceleration);
  f("max_angular_acceleration", p.max_angular_acceleration);
  f("desired_linear_velocity", p.desired_linear_velocity);
  f("lookahead_time", p.lookahead_time);
  f("min_lookahead", p.min_lookahead);
  f("max_lookahead", p.max_lookahead);
  f("blocked_min_lookahead", p.blocked_min_lookahead);
  f("progress_search_distance", p.progress_search_distance);
  f("regulated_min_radius", p.regulated_min_radius);
  f("heading_slowdown_angle", p.heading_slowdown_angle);
  f("obstacle_slowdown_clearance", p.obstacle_slowdown_clearance);
  f("obstacle_slowdown_approach", p.obstacle_slowdown_approach);
  f("min_regulated_velocity", p.min_regulated_velocity);
  f("approach_distance", p.approach_distance);
  f("min_approach_velocity", p.min_approach_velocity);
  f("rotate_to_heading_threshold", p.rotate_to_heading_threshold);
  f("rotate_exit_threshold", p.rotate_exit_threshold);
  f("rotate_gain", p.rotate_gain);
  f("min_rotate_velocity", p.min_rotate_velocity);
  f("max_rotate_velocity", p.max_rotate_velocity);
  f("xy_goal_tolerance", p.xy_goal_tolerance);
  f("use_goal_yaw", p.use_goal_yaw);
  f("yaw_goal_tolerance", p.yaw_goal_tolerance);
  f("collision_horizon", p.collision_horizon);
  f("min_collision_distance", p.min_collision_distance);
  f("collision_margin", p.collision_margin);
  f("collision_step", p.collision_step);
  f("stop_distance", p.stop_distance);
  f("resume_distance", p.resume_distance);
  f("use_map_collision", p.use_map_collision);
  f("map_occupied_threshold", p.map_occupied_threshold);
  f("recovery_collision_margin", p.recovery_collision_margin);
  f("recovery_velocity", p.recovery_velocity);
  f("recovery_approach_tolerance", p.recovery_approach_tolerance);
}

/**
 * The controller nodelet's own keys (config/controller.yaml's last block; frames from the robot
 * profile). `global_frame`, when set, overrides map_frame (the nodelet reads it after this).
 */
struct ControllerNodeParams
{
  std::string map_frame{explorer_core::defaultRobotProfile().map_frame};
  std::string base_frame{explorer_core::defaultRobotProfile().base_frame};
  double control_rate{20.0};  ///< [Hz] cmd_vel and status
  double odom_timeout{0.5};   ///< [s] older odometry: stop
  double scan_timeout{0.5};   ///< [s] older scan: stop (when require_scan)
  bool require_scan{true};    ///< refuse to drive without a recent scan
  bool use_map{false};        ///< subscribe `map` for the collision check
  /// [s] another node's cmd_vel (teleop) holds the controller silent until it has been quiet this
  /// long (CommandOverride); 0: never yield
  double override_timeout{2.0};
  /// [m] frozen odometry (OdometryWatchdog): commanded travel over which odometry that stays put
  /// while the scan changes is called frozen; 0: no check
  double odom_check_distance{0.3};
  double odom_freeze_hold{5.0};  ///< [s] such a verdict stops the robot this long before it tries again

  /// Empty when valid, otherwise the first offending parameter with its value (as ControllerParams).
  std::string validate() const
  {
    std::ostringstream why;
    auto check = [&](bool ok, const char* name, double v, const char* rule) {
      if (why.tellp() == 0 && !ok)
        why << name << " must be " << rule << ", got " << v;
    };
    check(std::isfinite(control_rate) && control_rate > 0.0, "control_rate", control_rate, "a positive number");
    check(std::isfinite(odom_timeout) && odom_timeout > 0.0, "odom_timeout", odom_timeout, "a positive number");
    check(std::isfinite(scan_timeout) && scan_timeout > 0.0, "scan_timeout", scan_timeout, "a positive number");
    check(std::isfinite(override_timeout) && override_timeout >= 0.0, "override_timeout", override_timeout,
          ">= 0 (0: never yield)");
    check(std::isfinite(odom_check_distance) && odom_check_distance >= 0.0, "odom_check_distance",
          odom_check_distance, ">= 0 (0: no check)");
    check(std::isfinite(odom_freeze_hold) && odom_freeze_hold > 0.0, "odom_freeze_hold", odom_freeze_hold,
          "a positive number");
    if (why.tellp() == 0 && (map_frame.empty() || base_frame.empty()))
      why << "map_frame and base_frame must not be empty";
    return why.str();
  }
};

/// Calls `f(name, field)` for every ControllerNodeParams key.
template <class F>
void forEachParam(ControllerNodeParams& p, F&& f)
{
  f("map_frame", p.map_frame);
  f("base_frame", p.base_frame);
  f("control_rate", p.control_rate);
  f("odom_timeout", p.odom_timeout);
  f("scan_timeout", p.scan_timeout);
  f("require_scan", p.require_scan);
  f("use_map", p.use_map);
  f("override_timeout", p.override_timeout);
  f("odom_check_distance", p.odom_check_distance);
  f("odom_freeze_hold", p.odom_freeze_hold);
}

}  // namespace explorer_controller
