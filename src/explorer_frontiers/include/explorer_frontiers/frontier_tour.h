// Open tours through frontier viewpoints: the order in which to visit them all, shortest first
// (Kulich et al., ICRA 2011; FUEL, Zhou et al., RA-L 2021, order all viewpoints the same way).
// Pure combinatorics on a cost matrix; no grid, no ROS.
#pragma once

#include <vector>

namespace explorer_frontiers
{
/**
 * A short open path through all `n` nodes that begins at node `first`: nearest neighbour, then
 * 2-opt and or-opt until no move shortens it (explorer_core::improveOpenTour, the oracle tour's).
 * @param cost n x n, row-major, symmetric, finite, >= 0 [m]
 * @param length if not null, the path's length (sum of the costs of its legs)
 * @return the visiting order, first == `first`; empty when n == 0 or `first` is out of range
 */
std::vector<int> openTour(const std::vector<double>& cost, int n, int first, double* length = nullptr);

/**
 * The cost of visiting every node when node i is visited first, for each i: first_leg[i] (robot
 * to i) + the length of openTour(cost, n, i). The smallest is where a tour through all of them
 * begins; the differences say how much a detour to i now costs the rest of the exploration.
 */
std::vector<double> tourCosts(const std::vector<double>& first_leg, const std::vector<double>& cost, int n);

}  // namespace explorer_frontiers
