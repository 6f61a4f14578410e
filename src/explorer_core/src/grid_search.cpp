#include "explorer_core/grid_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace explorer_core
{
std::vector<Cell> shortestGridPath(const GridGeometry& g, const std::vector<uint8_t>& passable, const Cell& start,
                                   const Cell& goal)
{
  if (passable.size() != g.size() || !g.contains(start) || !g.contains(goal) || !passable[g.index(start)] ||
      !passable[g.index(goal)])
    return {};
  constexpr double kDiag = M_SQRT2;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(g.size(), kInf);
  std::vector<int32_t> parent(g.size(), -1);
  // Octile distance: the exact cost on an empty 8-connected grid, so A* stays optimal.
  auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return (kDiag - 1.0) * std::min(dx, dy) + std::max(dx, dy);
  };
  using Entry = std::pair<double, std::size_t>;  // f, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::size_t s = g.index(start), t = g.index(goal);
  cost[s] = 0.0;
  open.emplace(heuristic(start.x, start.y), s);
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty())
  {
    const auto [f, i] = open.top();
    open.pop();
    if (i == t)
      break;
    const Cell c = g.cellOf(i);
    if (f > cost[i] + heuristic(c.x, c.y) + 1e-9)
      continue;  // a stale entry
    for (int k = 0; k < 8; ++k)
    {
      const int nx = c.x + kDx[k], ny = c.y + kDy[k];
      if (!g.contains(nx, ny) || !passable[g.index(nx, ny)])
        continue;
      if (k >= 4 && (!passable[g.index(nx, c.y)] || !passable[g.index(c.x, ny)]))
        continue;  // no corner cutting
      const std::size_t n = g.index(nx, ny);
      const double c_new = cost[i] + (k >= 4 ? kDiag : 1.0);
      if (c_new < cost[n])
      {
        cost[n] = c_new;
        parent[n] = static_cast<int32_t>(i);
        open.emplace(c_new + heuristic(nx, ny), n);
      }
    }
  }
  if (cost[t] == kInf)
    return {};
  std::vector<Cell> path;
  for (int64_t i = static_cast<int64_t>(t); i >= 0; i = parent[static_cast<std::size_t>(i)])
    path.push_back(g.cellOf(static_cast<std::size_t>(i)));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace explorer_core
