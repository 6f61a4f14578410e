// The whole frontier update (detect, reach, gain, select) behind one call. No ROS here.
#pragma once

#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"
#include "explorer_frontiers/frontier_detector.h"
#include "explorer_frontiers/frontier_selection.h"

namespace explorer_frontiers
{
/// The ranked frontiers of one map for one robot pose.
struct FrontierResult
{
  ReachStatus status{ReachStatus::kNoMap};
  std::string message;              ///< why status is not kOk
  std::vector<Frontier> frontiers;  ///< best first (see FrontierSelector::select)
  int selected{-1};                 ///< index of the goal in frontiers, -1 when none
  std::size_t frontier_cells{0};    ///< frontier cells before clustering
  /// Cells the robot's wavefront reached: what it can get to from where it stands. 0 when no
  /// reachability was computed (no frontier, or status not kOk).
  std::size_t reachable_cells{0};
};

/**
 * Bounding box (grid cells) of the cells whose value differs between two grids of the same
 * geometry; empty when they are equal. Reads both grids once (row-wise compares, so a band of
 * unchanged rows costs a memcmp).
 * @throws std::invalid_argument when the geometries differ
 */
cv::Rect changedRegion(const explorer_core::OccupancyGrid& before, const explorer_core::OccupancyGrid& after);

/**
 * Owns the latest map, its frontier clusters (detected once per map) and the selection state
 * (blacklist, hysteresis), so that a new robot pose or a request costs only the wavefront, the
 * gain of reachable viewpoints and the ranking.
 */
class FrontierPipeline
{
public:
  /// @throws std::invalid_argument when params.validate() fails
  explicit FrontierPipeline(const FrontierParams& params);

  /**
   * Replaces the map and detects its frontiers. A grid of the same geometry (size, resolution,
   * origin) as the current one is diffed against it and only the changed region is redone
   * (FrontierDetector::update, exactly the full result); a new size or origin (the map grew or
   * shifted) is detected from scratch. An invalid grid is refused (false, `error`) and leaves no
   * map, so that update() reports kNoMap rather than trusting stale data.
   */
  bool setMap(explorer_core::OccupancyGrid grid, std::string& error);
  /// True when the last successful setMap() was incremental.
  bool lastSetMapIncremental() const { return last_incremental_; }
  /// Frontier cells of the current map, before clustering.
  std::size_t frontierCellCount() const { return detector_.frontierCellCount(); }
  bool hasMap() const { return has_map_; }
  const explorer_core::OccupancyGrid& grid() const { return grid_; }
  /// Clusters of the current map before reachability (viewpoints at their median cells).
  const std::vector<Frontier>& clusters() const { return clusters_; }

  /// Reachability from `robot` (map frame), gain and ranking; `now` [s] is the caller's clock.
  /// Narrow frontiers that are unreachable or show less than min_narrow_gain are left out.
  FrontierResult update(const explorer_core::Pose2D& robot, double now);

  FrontierSelector& selector() { return selector_; }
  const FrontierParams& params() const { return params_; }

private:
  FrontierParams params_;
  FrontierDetector detector_;
  FrontierSelector selector_;
  explorer_core::OccupancyGrid grid_;
  bool has_map_{false};
  bool last_incremental_{false};
  std::vector<Frontier> clusters_;
};

}  // namespace explorer_frontiers
