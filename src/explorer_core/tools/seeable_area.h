// The area of a world that a lidar can see from the poses a disc robot can reach: the yardstick an
// exploration's map is scored against (scripts/bench explore, tools/seeable_area_main.cpp). No ROS.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

#include "explorer_core/grid.h"

namespace explorer_core
{
namespace seeable
{
struct Params
{
  double robot_radius{0.177};  ///< [m] disc robot (TurtleBot 2)
  double range{12.0};          ///< [m] lidar range
  double fov_deg{360.0};       ///< lidar field of view; see seeableMask() for why it does not matter
  double pose_step{0.25};      ///< [m] side of the blocks in which one reachable pose is sampled
};

/// The reachable robot centres: cells whose centre is farther than robot_radius from every blocked
/// cell (occupied or unknown: the simulator treats unknown as solid) and from the grid's border
/// (the robot cannot leave the image), 8-connected to the start's cell.
struct Component
{
  cv::Mat centres;   ///< CV_8U, 255 = reachable centre; grid rows (row 0 at the origin)
  long key{-1};      ///< smallest row-major index in the component: the same for every start in it
  long cells{0};
};

/**
 * @return false (with error naming the start and why) when the start is outside the grid or its
 * robot disc is not free.
 */
bool reachableComponent(const OccupancyGrid& world, double x, double y, double robot_radius, Component& out,
                        std::string& error);

/// The free cells under the robot's disc at some reachable centre (as the exploration rostests count).
long reachableFootprintCells(const OccupancyGrid& world, const Component& component, double robot_radius);

/**
 * CV_8U mask (255) of the free world cells a lidar of `range` sees from some reachable pose: one
 * pose per pose_step x pose_step block that holds a reachable centre (the one nearest the block's
 * middle, so a narrow passage never goes unsampled), rays cast with explorer_core::castRay on the
 * blocked cells, dense enough that neighbouring rays are less than a cell apart at full range.
 * A robot that turns on the spot reaches every heading at each position, so the union over
 * headings of any field of view > 0 is the full circle: fov_deg changes the cache key only.
 * @param poses number of poses sampled (out, may be null)
 */
cv::Mat seeableMask(const OccupancyGrid& world, const Component& component, const Params& params, int* poses);

/// Seeable cells, and those of them that `map` knows (free or occupied at the cell centre's world
/// coordinates; the map may have another origin and resolution; beyond the map is unknown).
struct Coverage
{
  long seeable{0};
  long known{0};
  double ratio() const { return seeable > 0 ? static_cast<double>(known) / static_cast<double>(seeable) : 0.0; }
};
Coverage coverage(const OccupancyGrid& world, const cv::Mat& seeable_mask, const OccupancyGrid& map);

/// FNV-1a 64-bit hash, to name cache files by content.
uint64_t fnv1a(const void* data, std::size_t size, uint64_t h = 1469598103934665603ULL);

}  // namespace seeable
}  // namespace explorer_core
