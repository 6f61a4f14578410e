// Arc-length parametrised path with monotone progress and lookahead-point interpolation. No ROS here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "explorer_core/types.h"

namespace explorer_controller
{
/// A point [m] in some planar frame.
struct Point2
{
  double x{0.0};
  double y{0.0};
};

/// The robot's position projected onto the path.
struct PathProjection
{
  double s{0.0};            ///< arc length of the projection [m], monotone over updates
  double cross_track{0.0};  ///< signed distance robot - path, positive left of the path [m]
  double tangent_yaw{0.0};  ///< path direction at the projection [rad]
  Point2 point;             ///< the projected point [m]
};

/**
 * A polyline path (poses in the path frame) with cumulative arc length. The robot's progress along
 * it only moves forward: each update projects the robot onto the part of the path between the last
 * progress and progress_search_distance beyond it, so a robot never chases a point behind it and a
 * path that loops back near itself is not short-cut.
 */
class PathTracker
{
public:
  /// [m] Poses farther than this from the frame's origin are refused (their squared distances
  /// overflow, and projections become NaN). The controller refuses robot poses beyond it too.
  static constexpr double kMaxCoordinate = 1e6;

  /**
   * Replaces the path and resets progress. Consecutive poses closer than 1 mm are merged; a path
   * whose poses all coincide becomes a single pose. A single pose is tracked as the straight
   * segment from `start` to it. Refuses (false, with `why`) an empty path, a non-finite pose or
   * one more than 1000 km (1e6 m) from the origin.
   */
  bool setPath(const std::vector<explorer_core::Pose2D>& poses, const explorer_core::Pose2D& start, std::string* why);
  void clear();

  bool empty() const { return points_.size() < 2; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  double progress() const { return progress_; }
  const explorer_core::Pose2D& goal() const { return goal_; }
  /// Unit direction of the last segment (the path's final heading).
  Point2 finalDirection() const { return final_dir_; }

  /// Projects (x, y) onto the path ahead of the current progress and advances the progress.
  PathProjection update(double x, double y, double search_distance);

  /// Point at arc length s [m]; s beyond the ends is extrapolated along the first/last segment; NaN
  /// gives the first point.
  Point2 pointAt(double s) const;

  /**
   * Lookahead ("carrot") point: the first point of the path beyond the current progress at
   * distance `lookahead` [m] from (x, y), interpolated on the segment the circle crosses (not the
   * nearest waypoint). When the whole rest of the path lies inside the circle, the point on the
   * extension of the last segment beyond the goal (Nav2's interpolation past the end), so the
   * steering stays calm during the approach. If the path at the progress is already farther than
   * `lookahead`, the projected point itself.
   */
  Point2 carrot(double x, double y, double lookahead) const;

private:
  std::vector<Point2> points_;
  std::vector<double> s_;  // cumulative arc length at each point
  explorer_core::Pose2D goal_;
  Point2 final_dir_{1.0, 0.0};
  double progress_{0.0};
  std::size_t segment_{0};  // segment holding the progress
};

}  // namespace explorer_controller
