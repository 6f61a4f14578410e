#include "explorer_frontiers/frontier_tour.h"

#include <algorithm>
#include <limits>

#include "explorer_core/open_tour.h"

namespace explorer_frontiers
{
std::vector<int> openTour(const std::vector<double>& cost, int n, int first, double* length)
{
  std::vector<int> t;
  if (length)
    *length = 0.0;
  if (n <= 0 || first < 0 || first >= n || cost.size() < static_cast<std::size_t>(n) * n)
    return t;
  // Nearest neighbour from the first node (ties to the lower index).
  std::vector<char> used(n, 0);
  t.reserve(n);
  t.push_back(first);
  used[first] = 1;
  for (int k = 1; k < n; ++k)
  {
    const int u = t.back();
    int best = -1;
    for (int v = 0; v < n; ++v)
      if (!used[v] && (best < 0 || cost[u * n + v] < cost[u * n + best]))
        best = v;
    t.push_back(best);
    used[best] = 1;
  }
  std::vector<std::vector<double>> d(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      d[i][j] = cost[i * n + j];
  explorer_core::improveOpenTour(t, d);
  if (length)
    *length = explorer_core::openTourLength(t, d);
  return t;
}

std::vector<double> tourCosts(const std::vector<double>& first_leg, const std::vector<double>& cost, int n)
{
  std::vector<double> out(std::max(n, 0), std::numeric_limits<double>::infinity());
  for (int i = 0; i < n && i < static_cast<int>(first_leg.size()); ++i)
  {
    double rest = 0.0;
    openTour(cost, n, i, &rest);
    out[i] = first_leg[i] + rest;
  }
  return out;
}

}  // namespace explorer_frontiers
