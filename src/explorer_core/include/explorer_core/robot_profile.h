// The robot profile: what every node needs to know about the robot itself (size, limits, frames).
// The keys of config/turtlebot2_kobuki.yaml; no ROS here.
#pragma once

#include <string>

namespace explorer_core
{
/**
 * The one owner of the robot's defaults. config/turtlebot2_kobuki.yaml is loaded into the private
 * namespace of every nodelet that needs the robot; the parameter structs that hold one of these keys
 * (FrontierParams, PlannerParams, ControllerParams, SimulatorParams, the exploration nodelet) take
 * their default from defaultRobotProfile(), so that a struct built without any file is this robot.
 * explorer_core's test_robot_profile fails when these defaults and the shipped profile differ.
 */
struct RobotProfile
{
  double robot_radius{0.177};             ///< [m] disc footprint (Kobuki base)
  double max_linear_velocity{0.5};        ///< [m/s]
  double max_angular_velocity{2.0};       ///< [rad/s]
  double max_linear_acceleration{1.0};    ///< [m/s^2]
  double max_angular_acceleration{3.0};   ///< [rad/s^2]
  std::string map_frame{"map"};           ///< REP-105 frames
  std::string odom_frame{"odom"};
  std::string base_frame{"base_footprint"};

  /// Calls `f(key, field)` for every key of the profile (the loaders' one key list).
  template <class F>
  void forEachKey(F&& f)
  {
    f("robot_radius", robot_radius);
    f("max_linear_velocity", max_linear_velocity);
    f("max_angular_velocity", max_angular_velocity);
    f("max_linear_acceleration", max_linear_acceleration);
    f("max_angular_acceleration", max_angular_acceleration);
    f("map_frame", map_frame);
    f("odom_frame", odom_frame);
    f("base_frame", base_frame);
  }
};

/// The default profile (a Kobuki TurtleBot 2, = config/turtlebot2_kobuki.yaml).
inline const RobotProfile& defaultRobotProfile()
{
  static const RobotProfile profile;
  return profile;
}

}  // namespace explorer_core
