// Adaptive pure pursuit path follower for a differential-drive robot. No ROS here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "explorer_controller/collision_checker.h"
#include "explorer_controller/controller_params.h"
#include "explorer_controller/path_tracker.h"
#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_controller
{
/// Controller states; the values are those of explorer_msgs/ControllerStatus.
enum class ControllerState : uint8_t
{
  IDLE = 0,        ///< no path
  TRACKING = 1,    ///< driving along the path
  ROTATING = 2,    ///< turning in place towards the lookahead point
  FINAL_TURN = 3,  ///< at the goal position, turning to the goal heading (holds until done)
  REACHED = 4,     ///< goal reached; zero velocity until a new path
  BLOCKED = 5,     ///< an obstacle on the commanded arc; stopped until it clears or a new path
  FAILED = 6,      ///< bad input (non-finite pose); zero velocity
};

const char* toString(ControllerState s);

/// What set the linear speed of a TRACKING cycle (the binding one of the regulation's limits).
enum class SpeedLimit : uint8_t
{
  kNone,          ///< not tracking
  kCruise,        ///< nothing: the cruise speed (or the recovery speed)
  kCurvature,     ///< the arc is tighter than regulated_min_radius
  kProximity,     ///< the arc closes in on an obstacle (obstacle_slowdown_clearance)
  kHeading,       ///< heading error to the path (heading_slowdown_angle)
  kApproach,      ///< the last stretch before the goal (approach_distance)
  kBraking,       ///< an obstacle on the arc beyond the stop distance
  kTurnRate,      ///< max_angular_velocity or max_angular_acceleration on the arc
  kAcceleration,  ///< max_linear_acceleration from the last command
};

const char* toString(SpeedLimit s);

/// One control cycle's command and diagnostics. Positions in the path frame.
struct ControlOutput
{
  double linear{0.0};   ///< [m/s]
  double angular{0.0};  ///< [rad/s], positive counter-clockwise
  ControllerState state{ControllerState::IDLE};
  double progress{0.0};          ///< fraction of the path length covered, 0..1
  double cross_track_error{0.0}; ///< signed, positive left of the path [m]
  double distance_to_goal{0.0};  ///< along the path [m]
  double lookahead{0.0};         ///< lookahead distance used [m]
  double curvature{0.0};         ///< commanded arc curvature [1/m]
  double clearance{0.0};         ///< robot edge to nearest obstacle [m]
  Point2 carrot;                 ///< lookahead point
  std::vector<explorer_core::Pose2D> predicted_arc;  ///< the checked arc (empty when not driving)
  SpeedLimit speed_limit{SpeedLimit::kNone};  ///< what set `linear` while TRACKING
  std::string message;           ///< why, for BLOCKED / FAILED / REACHED
};

/**
 * Pure pursuit (Coulter 1992) with the adaptive regulation of Nav2's Regulated Pure Pursuit
 * (Macenski et al. 2023): lookahead scaled with speed, speed reduced with curvature, heading error
 * (the paper's adaptive variant) and obstacle proximity, rotation in place, a goal approach, a final
 * turn that holds once begun, and a swept-disc collision check against lidar points and the map.
 * Angular velocity = linear velocity x curvature of the arc to the lookahead point; the velocity,
 * acceleration and turn-rate limits are applied keeping the command on that arc where possible.
 */
class AdaptivePurePursuit
{
public:
  /// Throws std::invalid_argument when params.validate() refuses them.
  explicit AdaptivePurePursuit(const ControllerParams& params);

  const ControllerParams& params() const { return params_; }

  /**
   * Starts following a path (poses in the path frame). An empty or non-finite path is refused (false,
   * `why`) and leaves the controller IDLE. A one-pose path is driven to straight from `robot`.
   */
  bool setPath(const std::vector<explorer_core::Pose2D>& path, const explorer_core::Pose2D& robot, std::string* why,
               bool recovery = false);
  /// The current path is a recovery path (recovery_collision_margin, recovery_velocity).
  bool recovery() const { return recovery_; }
  /// Forgets the path: IDLE, zero command.
  void clearPath();
  bool hasPath() const { return !tracker_.empty(); }
  ControllerState state() const { return state_; }

  /// Map (path frame) for the collision check; the distance field is computed here.
  void setMap(const explorer_core::OccupancyGrid& map);
  void clearMap() { checker_.clearMap(); }

  /**
   * One control cycle.
   * @param robot        robot pose in the path frame
   * @param scan_points  latest lidar points in the robot frame [m] (may be empty)
   * @param dt           time since the previous cycle [s] (for the acceleration limits)
   */
  ControlOutput compute(const explorer_core::Pose2D& robot, const std::vector<Point2>& scan_points, double dt);

  /// Tells the controller the robot was stopped from outside (stale input): the next command ramps from zero.
  void halt() { last_v_ = last_w_ = 0.0; }

  const PathTracker& tracker() const { return tracker_; }
  const CollisionChecker& checker() const { return checker_; }

private:
  ControlOutput stopWith(ControlOutput out, ControllerState state, const std::string& message);
  void turnInPlace(ControlOutput& out, double angle_error, double dt);

  ControllerParams params_;
  PathTracker tracker_;
  CollisionChecker checker_;
  ControllerState state_{ControllerState::IDLE};
  double last_v_{0.0};
  double last_w_{0.0};
  bool recovery_{false};
  bool align_start_{false};  ///< turning in place to the path's first heading before tracking it
  double start_yaw_{0.0};    ///< [rad] that heading
};

}  // namespace explorer_controller
