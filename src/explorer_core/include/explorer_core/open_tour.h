// Open tours on a distance matrix: a path through every stop that starts at a given one and may
// end anywhere. Shared by the oracle tour of the benchmarks and the frontier selection's tour.
#pragma once

#include <vector>

namespace explorer_core
{
/// An open tour from `first` that always goes on to the nearest stop not yet visited (ties to the
/// lower index) on the distance matrix d (d[i][j]); empty when `first` is not a stop.
std::vector<int> nearestNeighbourTour(const std::vector<std::vector<double>>& d, int first);

/// Length of the open tour order[0] -> order[1] -> ... on the distance matrix d (d[i][j]).
double openTourLength(const std::vector<int>& order, const std::vector<std::vector<double>>& d);

/**
 * Shortens an open tour that must start at order[0] (and may end anywhere): 2-opt (segment
 * reversal, the last segment included) and Or-opt (moving runs of 1-3 stops, either way round),
 * until neither improves by more than 1e-9. d must be symmetric.
 */
void improveOpenTour(std::vector<int>& order, const std::vector<std::vector<double>>& d);

}  // namespace explorer_core
