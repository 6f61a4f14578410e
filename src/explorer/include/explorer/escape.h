// Getting out of a tight spot: a short straight move that increases the clearance from obstacles,
// for a robot stopped too close to them (the planner and controller both refuse to move it), or
// the way it came, driven back.
// ROS-free.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "explorer_core/grid.h"
#include "explorer_core/results_io.h"
#include "explorer_core/types.h"

namespace explorer
{
/// A straight move along `direction`: forward when it is the robot's heading side, else backwards.
struct EscapeMove
{
  double direction{0.0};  ///< [rad] map frame: where the robot centre moves
  double distance{0.0};   ///< [m]
  bool reverse{false};    ///< drive backwards (the direction is behind the robot)
  double heading{0.0};    ///< [rad] the heading to turn to first (direction, or direction + pi when reversing)
  double clearance_gain{0.0};  ///< [m] clearance at the end minus clearance now
};

/**
 * Tries 16 directions and picks the straight move of at most `distance` [m] that ends with the
 * largest clearance, among the moves whose clearance never drops below the robot's current
 * clearance (or below robot_radius, whichever is smaller) on the way. Backing up needs no turn;
 * a forward move is taken only when it gains clearly more (turning in place near an obstacle is
 * safe for a round robot, but costs time).
 *
 * @param distance_field CV_32F clearance [m] per cell (explorer_core::distanceField), rows as grid rows
 * @return nullopt when no move gains at least min_gain [m] of clearance
 */
std::optional<EscapeMove> planEscape(const cv::Mat& distance_field, const explorer_core::GridGeometry& g,
                                     const explorer_core::Pose2D& robot, double robot_radius, double distance = 0.3,
                                     double min_gain = 0.03);

/**
 * The move as a path for the path-following controller (the robot's one source of cmd_vel): poses
 * every `spacing` [m] from the robot's position along `move.direction`, each heading along it. A
 * round robot first turns in place to face it (turning sweeps nothing), then drives forward; a
 * move behind the robot is driven facing it rather than backwards.
 */
std::vector<explorer_core::Pose2D> escapePath(const explorer_core::Pose2D& robot, const EscapeMove& move,
                                              double spacing = 0.05);

/**
 * The trajectory for retracePath: the way the robot came while it explored, not its own escape
 * moves since. From `samples` (oldest first, times in the same clock as `excluded`), the newest
 * `max_samples` poses whose time lies in none of the `excluded` intervals [first, second] (the
 * escape moves), cut at the pose nearest the robot of the newest stretch of them within `join` [m]
 * of it. A robot that backed off along its trail and is asked to back off again goes on along the
 * trail, out; with its last move in the trail it would drive that move back, into the nook it came
 * out of (willow_2010).
 * Empty when no kept pose is within `join` of the robot.
 */
std::vector<explorer_core::Pose2D> wayItCame(const std::vector<explorer_core::TimedPose>& samples,
                                             const std::vector<std::pair<double, double>>& excluded,
                                             const explorer_core::Pose2D& robot, std::size_t max_samples,
                                             double join);

/**
 * The way the robot came, driven back: for a robot in a funnel that no straight move gets out of
 * (planEscape finds none), but which it drove into. From its recorded trajectory (oldest first, as
 * ExplorationReport keeps it), the poses from the newest backwards, up to the first with at least
 * `clearance` [m] in the field or `max_distance` [m] along the way; when none has that much, up
 * to the one with the most clearance, if that gains at least `min_gain` [m] over the robot's.
 * The first pose is the robot's; each heading faces the next pose (a round robot turns in place
 * first, then drives forward).
 *
 * @param join [m] the newest trajectory pose must be this close to the robot, or the trajectory
 *             does not say how it got here
 * @param min_distance [m] > 0: only poses at least this far back along the way count (for a robot
 *             in a roomy pocket whose neck the map has since closed to the dilation: where it came
 *             from, not where it stands, is connected to the frontiers); when none has
 *             `clearance`, the one with the most of them, gain or not; when the trajectory is
 *             shorter, all of it
 * @return empty when there is no such way back
 */
std::vector<explorer_core::Pose2D> retracePath(const std::vector<explorer_core::Pose2D>& trajectory,
                                               const cv::Mat& distance_field, const explorer_core::GridGeometry& g,
                                               const explorer_core::Pose2D& robot, double clearance,
                                               double max_distance = 1.2, double join = 0.3,
                                               double min_gain = 0.03, double min_distance = 0.0);

}  // namespace explorer
