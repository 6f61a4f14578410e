// Immutable view of one occupancy grid for collision checking: clearance field and unknown mask.
#pragma once

#include <opencv2/core.hpp>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"
#include "explorer_planner/planner_params.h"

namespace explorer_planner
{
/**
 * Built once per map message and never modified, so a planning query can hold it (shared_ptr)
 * while the nodelet receives the next map. Clearance is explorer_core::distanceField of the
 * obstacle mask: the distance [m] from a cell centre to the nearest obstacle cell centre; a disc
 * robot of radius R fits at a cell iff clearance > R (the complement of explorer_core::inflate).
 */
class MapSnapshot
{
public:
  MapSnapshot(const explorer_core::OccupancyGrid& grid, const explorer_core::OccupancyThresholds& thresholds);

  const explorer_core::GridGeometry& geometry() const { return geometry_; }
  /// Clearance [m] of an in-bounds cell.
  float clearance(int cx, int cy) const { return clearance_.at<float>(cy, cx); }
  bool unknown(int cx, int cy) const { return unknown_.at<uint8_t>(cy, cx) != 0; }
  bool obstacle(int cx, int cy) const { return clearance(cx, cy) <= 0.0f; }

private:
  explorer_core::GridGeometry geometry_;
  cv::Mat clearance_;  ///< CV_32F, row r = grid row r
  cv::Mat unknown_;    ///< CV_8U, 255 = unknown
};

/**
 * The validity rule of one query on one snapshot: a position is valid when it lies in the map, its
 * cell's clearance exceeds the required clearance (robot_radius + safety_margin), and the unknown
 * policy allows its cell. Near the start (start_escape_radius) the required clearance is lowered to
 * the start cell's own clearance, so that a robot that ended up inside the inflated zone can leave.
 */
class ValidityRule
{
public:
  ValidityRule(const MapSnapshot& map, const PlannerParams& params, const explorer_core::Pose2D& start);

  bool valid(double x, double y) const;
  /// Clearance [m] minus the required clearance at (x, y); -inf when invalid.
  double margin(double x, double y) const;
  /**
   * Radius [m] around the valid position (x, y) within which every position is valid too: the
   * clearance beyond the full requirement minus 1.5 cells (cell centres of two points d apart are at
   * most d + sqrt(2) cells apart, and clearance is 1-Lipschitz). 0 when it cannot be proven (unknown
   * cells forbidden, or no spare clearance). Lets the motion validator skip samples it need not test.
   */
  double safeRadius(double x, double y) const;
  const MapSnapshot& map() const { return map_; }

private:
  double requiredAt(double x, double y) const;

  const MapSnapshot& map_;
  double required_;
  double start_required_;
  UnknownPolicy policy_;
  double unknown_radius2_;
  double escape_radius2_;
  explorer_core::Pose2D start_;
};

}  // namespace explorer_planner
