// Parameters of the simulator: one flat struct whose field names are the parameter keys
// (config/sim.yaml plus the robot profile config/turtlebot2_kobuki.yaml). No ROS here.
#pragma once

#include <cmath>
#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer_sim
{
struct SimulatorParams
{
  // World
  std::string world;               ///< map_server YAML of the world (required; set by the launch file)
  bool unknown_is_obstacle{true};  ///< unknown cells are solid (closes a real building's SLAM map)
  /// Beyond the image is a wall to the robot and the lidar alike (true), or free space to both (false).
  bool outside_is_obstacle{true};
  double start_x{0.0};             ///< start pose, world frame [m]
  double start_y{0.0};             ///< [m]
  double start_yaw{0.0};           ///< [rad]
  /// A results folder of an earlier exploration to continue (set by the launch file): the robot
  /// starts at the last pose of its path.csv instead of start_x/y/yaw, with its odometry at zero
  /// there, as a real robot's restarted odometry (the mapper's map -> odom carries the pose).
  std::string resume_dir;

  // Robot (profile keys; defaults: explorer_core::RobotProfile)
  double robot_radius{explorer_core::defaultRobotProfile().robot_radius};  ///< collision disc [m]
  double max_linear_velocity{explorer_core::defaultRobotProfile().max_linear_velocity};  ///< [m/s], forward and backward
  double max_angular_velocity{explorer_core::defaultRobotProfile().max_angular_velocity};  ///< [rad/s]
  double max_linear_acceleration{explorer_core::defaultRobotProfile().max_linear_acceleration};  ///< [m/s^2]
  double max_angular_acceleration{explorer_core::defaultRobotProfile().max_angular_acceleration};  ///< [rad/s^2]
  double contact_release_distance{0.01}; ///< a contact episode ends when the gap to obstacles exceeds this [m]

  // Timing (sim time)
  double physics_rate{100.0};    ///< [Hz] integration step 1/physics_rate
  double scan_rate{10.0};        ///< [Hz]
  double odom_rate{50.0};        ///< [Hz] odom, ground truth and tf odom->base
  double clock_rate{100.0};      ///< [Hz] /clock; 0 = every physics step
  double speed_factor{1.0};      ///< sim seconds per wall second; 0 = as fast as possible
  double cmd_vel_timeout{0.5};   ///< [s] sim time without cmd_vel before the robot is stopped

  // Names
  std::string cmd_vel_topic{"cmd_vel"};
  std::string odom_topic{"odom"};
  std::string scan_topic{"scan"};
  std::string ground_truth_topic{"base_pose_ground_truth"};
  std::string world_frame{"map"};
  std::string odom_frame{explorer_core::defaultRobotProfile().odom_frame};
  std::string base_frame{explorer_core::defaultRobotProfile().base_frame};
  std::string base_link_frame{"base_link"};
  std::string laser_frame{"laser"};
  double base_link_z{0.0102};  ///< height of base_link above base_footprint [m] (Kobuki)
  bool publish_tf{true};       ///< tf odom->base_frame
  /// static tf base_frame->base_link_frame->laser_frame; off when robot_state_publisher sends the
  /// robot model's frames. (Seen here: in one nodelet manager this latched /tf_static reached the
  /// mapper but not the controller loaded after it; from its own process it reaches everyone.)
  bool publish_static_tf{true};
  std::string odom_origin{"world"};  ///< "world": odom starts at the start pose; "start": at zero

  // Laser (pose relative to base_link)
  int laser_beams{360};
  double laser_fov_deg{360.0};   ///< field of view [deg], centred on the laser's x axis
  double laser_range_min{0.15};  ///< [m]
  double laser_range_max{12.0};  ///< [m]
  double laser_noise_stddev{0.01};  ///< Gaussian range noise [m]
  bool laser_no_return_as_range_max{false};  ///< false: +inf (REP-117); true: range_max
  double laser_x{0.0};    ///< [m]
  double laser_y{0.0};    ///< [m]
  double laser_z{0.3};    ///< [m]
  double laser_yaw{0.0};  ///< [rad]

  // Odometry error model (all 0 = perfect odometry)
  double odom_linear_noise{0.0};   ///< translation noise [m/sqrt(m)]: variance grows with distance
  double odom_angular_noise{0.0};  ///< rotation noise [rad/sqrt(rad)]
  double odom_linear_scale_error{0.0};  ///< relative error of the travelled distance (wheel radius)
  double odom_yaw_drift{0.0};      ///< heading bias per metre travelled [rad/m]

  int seed{1};  ///< seed of the laser and odometry noise
  bool parallel_scan{true};  ///< cast a scan's rays in a second thread, pipelined with the physics

  // Fault injection, for robustness tests: windows of sim time [start, start + duration) during
  // which a sensor falls silent, as a driver that stalls or a loose cable would. start < 0: never.
  double lidar_outage_start{-1.0};     ///< [s] no scan is published from here ...
  double lidar_outage_duration{0.0};   ///< [s] ... for this long
  double odom_outage_start{-1.0};      ///< [s] no odometry, ground truth or odom tf from here ...
  double odom_outage_duration{0.0};    ///< [s] ... for this long (the robot itself keeps moving)
  /// [s] after the first command that moves the robot (not sim time: a fault that waits for the
  /// stack to load would hit a robot standing still), the odometry (message and odom tf) keeps
  /// reporting the pose it had, with fresh stamps and zero twist, while the robot moves, as a stuck
  /// encoder or a hung driver would ...
  double odom_freeze_start{-1.0};
  /// [s] ... for this long; then it integrates on from the frozen pose (the motion made meanwhile is lost)
  double odom_freeze_duration{0.0};

  /// Empty when valid, otherwise "name = value: why" for the first bad field. `world` is not
  /// checked here (the loader names a missing or bad file).
  std::string validate() const;

  double laserFov() const { return laser_fov_deg * M_PI / 180.0; }
};

/**
 * Reads every field through `get(name, field)`, which leaves the field unchanged when the source
 * lacks the key (pnh.param(name, field, field) in the nodelet; a YAML node in tests). One list of
 * keys, shared by every loader.
 */
template <class Get>
void readParams(Get&& get, SimulatorParams& p)
{
  get("world", p.world);
  get("unknown_is_obstacle", p.unknown_is_obstacle);
  get("outside_is_obstacle", p.outside_is_obstacle);
  get("start_x", p.start_x);
  get("start_y", p.start_y);
  get("start_yaw", p.start_yaw);
  get("resume_dir", p.resume_dir);
  get("robot_radius", p.robot_radius);
  get("max_linear_velocity", p.max_linear_velocity);
  get("max_angular_velocity", p.max_angular_velocity);
  get("max_linear_acceleration", p.max_linear_acceleration);
  get("max_angular_acceleration", p.max_angular_acceleration);
  get("contact_release_distance", p.contact_release_distance);
  get("physics_rate", p.physics_rate);
  get("scan_rate", p.scan_rate);
  get("odom_rate", p.odom_rate);
  get("clock_rate", p.clock_rate);
  get("speed_factor", p.speed_factor);
  get("cmd_vel_timeout", p.cmd_vel_timeout);
  get("cmd_vel_topic", p.cmd_vel_topic);
  get("odom_topic", p.odom_topic);
  get("scan_topic", p.scan_topic);
  get("ground_truth_topic", p.ground_truth_topic);
  get("world_frame", p.world_frame);
  get("odom_frame", p.odom_frame);
  get("base_frame", p.base_frame);
  get("base_link_frame", p.base_link_frame);
  get("laser_frame", p.laser_frame);
  get("base_link_z", p.base_link_z);
  get("publish_tf", p.publish_tf);
  get("publish_static_tf", p.publish_static_tf);
  get("odom_origin", p.odom_origin);
  get("laser_beams", p.laser_beams);
  get("laser_fov_deg", p.laser_fov_deg);
  get("laser_range_min", p.laser_range_min);
  get("laser_range_max", p.laser_range_max);
  get("laser_noise_stddev", p.laser_noise_stddev);
  get("laser_no_return_as_range_max", p.laser_no_return_as_range_max);
  get("laser_x", p.laser_x);
  get("laser_y", p.laser_y);
  get("laser_z", p.laser_z);
  get("laser_yaw", p.laser_yaw);
  get("odom_linear_noise", p.odom_linear_noise);
  get("odom_angular_noise", p.odom_angular_noise);
  get("odom_linear_scale_error", p.odom_linear_scale_error);
  get("odom_yaw_drift", p.odom_yaw_drift);
  get("seed", p.seed);
  get("parallel_scan", p.parallel_scan);
  get("lidar_outage_start", p.lidar_outage_start);
  get("lidar_outage_duration", p.lidar_outage_duration);
  get("odom_outage_start", p.odom_outage_start);
  get("odom_outage_duration", p.odom_outage_duration);
  get("odom_freeze_start", p.odom_freeze_start);
  get("odom_freeze_duration", p.odom_freeze_duration);
}

}  // namespace explorer_sim
