// The simulator's core: one robot in a static world, stepped in sim time. No ROS here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "explorer_core/types.h"
#include "explorer_sim/diff_drive.h"
#include "explorer_sim/laser_model.h"
#include "explorer_sim/odometry_model.h"
#include "explorer_sim/params.h"
#include "explorer_sim/world.h"

namespace explorer_sim
{
/// What became due during one physics step (the caller publishes it).
struct StepOutputs
{
  bool scan{false};   ///< a scan is due at time(): in scan(), or to take with takeScan() when deferred
  bool odom{false};   ///< odometry, ground truth and tf are due
  bool clock{false};  ///< /clock is due
  bool contact{false};  ///< a new contact episode began in this step
};

/**
 * Stage-style simulation of a Kobuki with a planar lidar: fixed physics steps of 1/physics_rate
 * of sim time; a cmd_vel watchdog; the disc robot stops (velocity zeroed, pose kept) when a step
 * would make it overlap an obstacle, and each touching episode counts one contact. Scans, odometry
 * and clock become due at their configured rates (scheduled on the step grid). Not thread-safe:
 * the caller serialises access.
 */
class Simulator
{
public:
  /// `params` must validate() (throws std::invalid_argument otherwise).
  Simulator(const SimulatorParams& params, World world);

  /// Sets the commanded twist (v [m/s], w [rad/s]) at the current sim time; non-finite values are
  /// refused (false) and the previous command stays.
  bool setCommand(double v, double w);
  /// One physics step.
  StepOutputs step();

  /// Teleports the robot (world frame); velocity is zeroed. With `reset`, odometry restarts at
  /// the new pose and the contact count at 0. Refuses (false, `why`) a non-finite pose, or one
  /// where the robot would overlap an obstacle.
  bool setPose(const explorer_core::Pose2D& pose, bool reset, std::string& why);
  /// Back to the start pose, with odometry, contacts and command reset.
  void reset();

  int64_t timeNs() const { return time_ns_; }
  double time() const { return time_ns_ * 1e-9; }
  int64_t stepNs() const { return step_ns_; }

  const explorer_core::Pose2D& pose() const { return robot_.pose(); }
  double linearVelocity() const { return robot_.linearVelocity(); }
  double angularVelocity() const { return robot_.angularVelocity(); }
  const explorer_core::Pose2D& odomPose() const { return odom_.pose(); }
  /// Injected fault: the odometry repeats its pose (params odom_freeze_start/duration, counted
  /// from the first command that moves the robot).
  bool odomFrozen() const
  {
    if (params_.odom_freeze_start < 0.0 || first_motion_ns_ < 0)
      return false;
    const double since = (time_ns_ - first_motion_ns_) * 1e-9;
    return since >= params_.odom_freeze_start && since < params_.odom_freeze_start + params_.odom_freeze_duration;
  }
  double odomLinearVelocity() const { return odomFrozen() ? 0.0 : odom_.measuredLinear(robot_.linearVelocity()); }
  double odomAngularVelocity() const { return odomFrozen() ? 0.0 : robot_.angularVelocity(); }
  /// Pose of the laser in the world frame.
  explorer_core::Pose2D laserPose() const;

  const std::vector<float>& scan() const { return ranges_; }
  /**
   * With deferred scans, step() only reports that a scan is due (and scanPose() where the laser
   * was); the caller takes it with takeScan(), which only touches the laser model and the
   * immutable world, so it may run in another thread concurrently with step() and the other
   * methods, one takeScan() at a time.
   */
  void setDeferredScans(bool deferred) { deferred_scans_ = deferred; }
  const explorer_core::Pose2D& scanPose() const { return scan_pose_; }
  void takeScan(const explorer_core::Pose2D& laser_pose, std::vector<float>& ranges)
  {
    laser_.scan(world_, laser_pose, ranges);
  }
  const LaserModel& laser() const { return laser_; }
  uint32_t contacts() const { return contacts_; }
  bool inContact() const { return in_contact_; }
  /// True once the watchdog has stopped the robot for lack of commands.
  bool commandTimedOut() const { return time_ns_ - command_time_ns_ > timeout_ns_; }

  const World& world() const { return world_; }
  const SimulatorParams& params() const { return params_; }
  /// Start pose in the odom frame for odom_origin (world: the start pose; start: zero).
  explorer_core::Pose2D odomOrigin(const explorer_core::Pose2D& truth) const;

private:
  struct Schedule
  {
    int64_t period_ns{0};  ///< 0: every step
    int64_t next_ns{0};
    bool due(int64_t now_ns);
  };

  SimulatorParams params_;
  World world_;
  DiffDriveRobot robot_;
  LaserModel laser_;
  OdometryModel odom_;
  std::vector<float> ranges_;
  bool deferred_scans_{false};
  explorer_core::Pose2D scan_pose_;
  int64_t step_ns_;
  int64_t time_ns_{0};
  int64_t first_motion_ns_{-1};  ///< [ns] of the first command that moves the robot; -1: none yet
  int64_t timeout_ns_;
  double v_cmd_{0.0};
  double w_cmd_{0.0};
  int64_t command_time_ns_;
  uint32_t contacts_{0};
  bool in_contact_{false};
  Schedule scan_schedule_, odom_schedule_, clock_schedule_;
};

}  // namespace explorer_sim
