// Obstacle masks, distance fields and inflation on an occupancy grid, via OpenCV. No ROS here.
#pragma once

#include <opencv2/core.hpp>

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

}  // namespace explorer_core
