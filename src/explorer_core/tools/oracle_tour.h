// The oracle of an exploration: a short tour of viewpoints, from the start, that sees a share (95 %)
// of a world's seeable area (seeable_area.h), computed with the world file known in advance. Its
// length over the cruise speed is the time the robot's exploration is compared with
// (scripts/bench explore, tools/oracle_tour_main.cpp). No ROS.
//
// Method: candidate viewpoints on a lattice of reachable centres (seeable::blockPoses), the cells
// each one sees with the seeable area's line-of-sight test (seeable::scanFree, dense rays), greedy
// set cover (lazy greedy, Minoux 1978) from the start's own view until the share is seen, an open
// tour from the start through the chosen viewpoints on geodesic distances (nearest neighbour, then
// 2-opt and Or-opt), and pruning of viewpoints whose removal keeps the share and shortens the tour.
#pragma once

#include <opencv2/core.hpp>

#include <limits>
#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/open_tour.h"
#include "seeable_area.h"

namespace explorer_core
{
namespace oracle
{
struct Params
{
  double robot_radius{defaultRobotProfile().robot_radius};  ///< [m] disc robot (TurtleBot 2)
  double range{12.0};          ///< [m] lidar range
  double fov_deg{360.0};       ///< lidar field of view; as for the seeable area the robot turns on the
                               ///< spot at a viewpoint, so the view there is the full circle
  double step{0.5};            ///< [m] side of the blocks of the candidate lattice (one candidate each)
  double share{0.95};          ///< share of the seeable cells the tour must see
  double speed{0.3};           ///< [m/s] cruise speed: time = length / speed (turning and stops are free)
  bool validate(std::string* why = nullptr) const;
};

/// The tour: viewpoints in driving order, the start first.
struct Tour
{
  std::vector<Cell> viewpoints;
  std::vector<double> legs;   ///< [m] geodesic length of leg i (viewpoint i to i + 1)
  double length{0.0};         ///< [m] sum of the legs
  double time{0.0};           ///< [s] length / speed
  long seeable{0};            ///< seeable cells (the mask's)
  long seen{0};               ///< of them, seen from the viewpoints
  int candidates{0};          ///< lattice candidates considered
  bool reached{false};        ///< seen >= share x seeable (false: the lattice cannot see that much)
  int scans{0};              ///< views scanned (candidates, start and the legs' samples)
  double views_seconds{0};    ///< [s] scanning the candidates' views
  double search_seconds{0};   ///< [s] cover, tour and local search
  double share() const { return seeable > 0 ? static_cast<double>(seen) / static_cast<double>(seeable) : 0.0; }
};

/**
 * Geodesic distances [cells] from `source` over the cells with passable != 0 (CV_8U, grid rows), by
 * Dijkstra on the 16-neighbourhood (straight, diagonal and knight moves; a move is allowed when every
 * cell its segment passes through is passable), so a straight line in any direction is at most
 * 2.7 % longer than its Euclidean length, against 8.2 % on 8 neighbours. Unreachable, or farther
 * than max_cells: +inf.
 */
std::vector<float> geodesicDistances(const cv::Mat& passable, const Cell& source,
                                     double max_cells = std::numeric_limits<double>::infinity());

// The open-tour improvement is the core library's (explorer_core/open_tour.h), shared with the
// frontier selection's tour strategy.
using explorer_core::improveOpenTour;
using explorer_core::nearestNeighbourTour;
using explorer_core::openTourLength;

/**
 * The oracle tour from (x, y) [m] (its cell must be in `component`, seeable::reachableComponent)
 * that sees params.share of the cells of seeable_mask (seeable::seeableMask of the same world and
 * component). The start's own view counts. @return false with error for invalid parameters.
 */
bool planTour(const OccupancyGrid& world, const seeable::Component& component, const cv::Mat& seeable_mask,
              double x, double y, const Params& params, Tour& tour, std::string& error);

}  // namespace oracle
}  // namespace explorer_core
