// Swept-disc collision check of a circular robot along a constant-curvature arc. No ROS here.
#pragma once

#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "explorer_controller/path_tracker.h"
#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_controller
{
/// Outcome of one arc check.
struct ArcCheck
{
  bool collision{false};
  /// Arc length [m] to the first pose at which the disc touches an obstacle (infinity when none).
  double contact_distance{std::numeric_limits<double>::infinity()};
  /// The obstacle touched there: a lidar point (robot frame) or, for the map, the disc's centre
  /// (map frame); from_map tells which.
  Point2 contact_point{0.0, 0.0};
  bool from_map{false};
  /// Distance [m] from the robot's edge to the nearest obstacle at the current pose (infinity when none).
  double clearance{std::numeric_limits<double>::infinity()};
  /// The sampled arc in the map frame (the poses checked), for display.
  std::vector<explorer_core::Pose2D> arc;
};

/**
 * Checks the disc of radius robot_radius + margin swept along the arc of curvature kappa that
 * leaves the robot's pose along its heading, against lidar points (robot frame) and, if given, the
 * occupied cells of a map (map frame, via explorer_core's distance field).
 *
 * What counts as a collision: a sampled pose where the disc overlaps an obstacle *and* is closer to
 * it than the robot is now. Clearance alone never stops the robot (it only slows it down, see
 * proximitySpeedScale), so a doorway that the robot disc fits through with any margin is passed;
 * and a robot that already overlaps an obstacle (noise, a pushed robot) may still move away from it.
 * A disc turning in place sweeps nothing new, so rotation is always allowed.
 */
class CollisionChecker
{
public:
  /// Keeps the distance field [m] of the map's cells with value >= occupied_threshold.
  void setMap(const explorer_core::OccupancyGrid& map, int occupied_threshold);
  void clearMap();
  bool hasMap() const { return !distance_.empty(); }

  /// Distance [m] from the world point to the nearest occupied cell's border; infinity off the map or without one.
  double mapDistance(double x, double y) const;

  /**
   * @param pose     robot pose in the map frame
   * @param kappa    arc curvature [1/m], positive to the left
   * @param length   arc length to check [m]
   * @param step     sampling step along the arc [m]
   * @param radius   swept disc radius [m] (robot radius + margin)
   * @param robot_radius radius [m] for the clearance
   * @param points   lidar points in the robot frame [m]
   * @param use_map  also check the map, if one was set
   * @param approach_tolerance [m] an obstacle inside the disc counts only once the arc brings it
   *                 this much closer than it is now. Small (1 mm) for normal driving; about the
   *                 lidar's range noise for a slow recovery move out of a tight spot, where the
   *                 points beside the robot jitter from scan to scan.
   */
  ArcCheck check(const explorer_core::Pose2D& pose, double kappa, double length, double step, double radius,
                 double robot_radius, const std::vector<Point2>& points, bool use_map,
                 double approach_tolerance = 1e-3) const;

private:
  explorer_core::GridGeometry geometry_;
  cv::Mat distance_;  // CV_32F [m], row r = grid row r
};

/// Clearances [m] of the robot's edge to scan points, for the proximity slowdown (see closingClearance).
struct ClosingClearance
{
  /// Now, to the nearest point ahead of the axle (x >= 0 in the robot frame): a wall beside the
  /// robot counts, one behind it does not (infinity when none).
  double now{std::numeric_limits<double>::infinity()};
  /// The least over the arc's sampled poses after the start, each counting the points ahead of the
  /// axle now and within `reach` of the robot's edge that it has passed (they are no longer ahead
  /// of it): infinity when none.
  double ahead{std::numeric_limits<double>::infinity()};
};

/**
 * How close the robot (disc of robot_radius) comes to the scan points (robot frame) that it passes
 * while it drives the arc of curvature kappa for `length`, sampled every `step`, against how close
 * it is now. A wall the robot drives along keeps ahead == now; a jamb the arc passes near makes
 * ahead < now. An obstacle straight ahead on the arc is never passed before the contact, so the
 * braking speed, not this, slows the robot for it (check up to the contact only).
 */
ClosingClearance closingClearance(double kappa, double length, double step, double robot_radius, double reach,
                                  const std::vector<Point2>& points);

/// Pose [robot frame] after driving arc length s along curvature kappa from the origin heading +x.
inline explorer_core::Pose2D arcPose(double kappa, double s)
{
  explorer_core::Pose2D p;
  const double th = kappa * s;
  if (std::fabs(th) < 1e-6)
  {
    p.x = s;
    p.y = 0.5 * kappa * s * s;
  }
  else
  {
    p.x = std::sin(th) / kappa;
    p.y = (1.0 - std::cos(th)) / kappa;
  }
  p.yaw = th;
  return p;
}

}  // namespace explorer_controller
