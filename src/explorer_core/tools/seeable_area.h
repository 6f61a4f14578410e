// The area of a world that a lidar can see from the poses a disc robot can reach: the yardstick an
// exploration's map is scored against (scripts/bench explore, tools/seeable_area_main.cpp). No ROS.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/ray_casting.h"
#include "explorer_core/robot_profile.h"

namespace explorer_core
{
namespace seeable
{
struct Params
{
  double robot_radius{defaultRobotProfile().robot_radius};  ///< [m] disc robot (TurtleBot 2)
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

/// CV_8U mask (255) of the cells that block the robot and the lidar, as the simulator sees them:
/// occupied, or unknown (unknown_is_obstacle).
cv::Mat blockedMask(const OccupancyGrid& world);

/**
 * The sampled poses: one reachable centre per k x k block of cells that holds one, the one nearest
 * the block's middle (so a narrow passage never goes unsampled); blocks in row-major order.
 */
std::vector<Cell> blockPoses(const Component& component, int k);

/// Beam angles [rad] dense enough that neighbouring rays are < 0.7 cell apart at full range
/// (at least 360), over the full circle: an ideal lidar that sees every cell on an open line of sight.
std::vector<double> denseAngles(double range, double resolution);

/// The simulator's beam angles relative to the heading [rad] (explorer_sim::LaserModel): a full
/// circle of `beams` from -pi in steps of 2 pi / beams, or `beams` spread over [-fov/2, fov/2].
std::vector<double> lidarAngles(int beams, double fov_deg);

/**
 * Calls mark(cx, cy) for every cell that a ray from (x, y) [m] along heading + angles[i] crosses
 * within `range` [m] before its first blocked cell (explorer_core::castRay; the blocked cell is a
 * wall, not free area, so it is not marked). The one line-of-sight test of the seeable area, the
 * oracle's viewpoints and the replay of a driven path. blocked: CV_8U, grid rows (blockedMask()).
 */
template <class Mark>
void scanFree(const GridGeometry& g, const cv::Mat& blocked, double x, double y, double heading,
              const std::vector<double>& angles, double range, Mark&& mark)
{
  for (const double a : angles)
    castRay(g, x, y, heading + a, range, [&](int cx, int cy) {
      if (blocked.at<uint8_t>(cy, cx))
        return true;
      mark(cx, cy);
      return false;
    });
}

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

/// A robot pose of a driven path with its time (path.csv of an exploration run: sim_time_s,x,y,yaw).
struct PathPose
{
  double t{0};    ///< [s] since the start of the exploration
  double x{0};    ///< [m] world frame
  double y{0};
  double yaw{0};  ///< [rad]
};

/// Reads path.csv (a header line, then sim_time_s,x,y,yaw per line); false with error otherwise.
bool readPathCsv(const std::string& file, std::vector<PathPose>& path, std::string& error);

/// What a lidar saw of the seeable area along a driven path, replayed against the world file.
struct PathCoverage
{
  long seeable{0};            ///< seeable cells
  long seen{0};               ///< of them, seen from some pose of the path
  double t_share{-1.0};       ///< [s] time of the first pose at which seen >= share x seeable; -1: never
  double distance_share{-1};  ///< [m] distance driven up to that pose; -1: never
  double distance{0};         ///< [m] distance of the whole path
  double ratio() const { return seeable > 0 ? static_cast<double>(seen) / static_cast<double>(seeable) : 0.0; }
};

/**
 * Replays a lidar (beam angles relative to the heading, lidarAngles(), and range [m]) from every
 * pose of `path` against the world and counts the seeable cells seen (scanFree()). The simulator's
 * odometry is perfect, so the path is where the scans were taken. Distance sums the steps between
 * poses, leaving out jumps above max_step [m] as the exploration report does.
 */
PathCoverage pathCoverage(const OccupancyGrid& world, const cv::Mat& seeable_mask, const std::vector<PathPose>& path,
                          const std::vector<double>& angles, double range, double share, double max_step = 1.0);

/// FNV-1a 64-bit hash, to name cache files by content.
uint64_t fnv1a(const void* data, std::size_t size, uint64_t h = 1469598103934665603ULL);

}  // namespace seeable
}  // namespace explorer_core
