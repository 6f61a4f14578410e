// Obstacle masks, distance fields and inflation on an occupancy grid, via OpenCV. No ROS here.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "explorer_core/grid.h"

namespace explorer_core
{
/**
 * CV_8U mask (255 = obstacle, 0 = not) with one pixel per cell; pixel row r is grid row r (row 0 at
 * the map origin), so masks and grids index alike.
 * @param unknown_is_obstacle also mark unknown cells as obstacles
 */
cv::Mat obstacleMask(const OccupancyGrid& grid, const OccupancyThresholds& thresholds,
                     bool unknown_is_obstacle = false);

/**
 * CV_32F field of the Euclidean distance [m] from each cell centre to the nearest obstacle cell
 * centre (0 on obstacles), exact (cv::DIST_MASK_PRECISE). With no obstacle at all every cell holds
 * a large finite value (beyond the grid's diagonal).
 */
cv::Mat distanceField(const cv::Mat& obstacle_mask, double resolution);

/**
 * CV_8U mask (255) of the cells whose centre lies within `radius` [m] of an obstacle cell centre,
 * obstacles included: the configuration-space obstacles of a disc robot of that radius.
 */
cv::Mat inflate(const cv::Mat& obstacle_mask, double radius, double resolution);

/// The same for a precomputed distance field.
cv::Mat inflateFromDistance(const cv::Mat& distance_field, double radius);

/**
 * The cells whose centre lies within `radius` [m] of a cell's centre: the same set inflate() uses,
 * stored as one horizontal span per row offset so that callers can test or dilate locally (a few
 * cells or a region) instead of transforming the whole grid.
 */
struct CellDisc
{
  int radius_cells{0};          ///< largest |dy| (and |dx|) in the disc [cells]
  std::vector<int> half_width;  ///< half_width[dy + radius_cells]: largest |dx| at row offset dy [cells]

  /// @param radius [m] (>= 0)  @param resolution cell size [m] (> 0)
  static CellDisc make(double radius, double resolution);
  /// CV_8U structuring element (1 inside the disc), (2R+1) x (2R+1), anchored at its centre.
  cv::Mat kernel() const;
};

/**
 * True when an occupied cell (thresholds.isOccupied) lies in the disc centred on cell (cx, cy),
 * i.e. when inflate() would mark the cell; cells beyond the grid count as not occupied.
 * Costs at most 2R+1 short row scans, with an early exit on the first obstacle.
 */
bool nearObstacle(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, const CellDisc& disc, int cx,
                  int cy);

/**
 * Writes the inflated mask (255 / 0, as inflate()) of the cells of `roi` into `inflated(roi)`;
 * obstacles outside roi but within the disc radius are taken into account. `inflated` must be a
 * CV_8U mat of the grid's size (height rows, width columns); cells outside roi are not touched.
 */
void inflateRegion(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, const CellDisc& disc,
                   const cv::Rect& roi, cv::Mat& inflated);

}  // namespace explorer_core
