#include "explorer_frontiers/frontier_tour.h"

#include <algorithm>
#include <limits>

#include "explorer_core/open_tour.h"

namespace explorer_frontiers
{
namespace
{
std::vector<std::vector<double>> nested(const std::vector<double>& cost, int n)
{
  std::vector<std::vector<double>> d(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      d[i][j] = cost[i * n + j];
  return d;
}

std::vector<int> openTourOn(const std::vector<std::vector<double>>& d, int first, double* length)
{
  std::vector<int> t = explorer_core::nearestNeighbourTour(d, first);
  explorer_core::improveOpenTour(t, d);
  if (length)
    *length = explorer_core::openTourLength(t, d);
  return t;
}
}  // namespace

std::vector<int> openTour(const std::vector<double>& cost, int n, int first, double* length)
{
  if (length)
    *length = 0.0;
  if (n <= 0 || first < 0 || first >= n || cost.size() < static_cast<std::size_t>(n) * n)
    return {};
  return openTourOn(nested(cost, n), first, length);
}

std::vector<double> tourCosts(const std::vector<double>& first_leg, const std::vector<double>& cost, int n)
{
  std::vector<double> out(std::max(n, 0), std::numeric_limits<double>::infinity());
  if (n <= 0 || cost.size() < static_cast<std::size_t>(n) * n)
    return out;
  // One copy of the matrix for all n tours.
  const std::vector<std::vector<double>> d = nested(cost, n);
  for (int i = 0; i < n && i < static_cast<int>(first_leg.size()); ++i)
  {
    double rest = 0.0;
    openTourOn(d, i, &rest);
    out[i] = first_leg[i] + rest;
  }
  return out;
}

}  // namespace explorer_frontiers
