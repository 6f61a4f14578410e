#include "explorer_sim/world.h"

#include <algorithm>
#include <cmath>

#include "explorer_core/inflation.h"
#include "explorer_core/map_io.h"

namespace explorer_sim
{
World::World(const explorer_core::OccupancyGrid& grid, bool unknown_is_obstacle)
  : caster_(grid.geometry, explorer_core::obstacleMask(grid, explorer_core::OccupancyThresholds(), unknown_is_obstacle))
{
}

bool World::load(const std::string& yaml_path, bool unknown_is_obstacle, World& world, std::string& error)
{
  explorer_core::LoadedMap map;
  if (!explorer_core::loadMap(yaml_path, map, error))
    return false;
  world = World(map.grid, unknown_is_obstacle);
  return true;
}

double World::clearance(double x, double y, double limit) const
{
  const explorer_core::GridGeometry& g = geometry();
  if (!std::isfinite(x) || !std::isfinite(y) || g.empty())
    return 0.0;
  // Distance to the grid's border (outside is solid for the robot).
  const double x_max = g.origin_x + g.width * g.resolution;
  const double y_max = g.origin_y + g.height * g.resolution;
  double best = std::min({limit, x - g.origin_x, x_max - x, y - g.origin_y, y_max - y});
  if (best <= 0.0)
    return 0.0;
  const explorer_core::Cell c = g.worldToCell(x, y);
  if (!g.contains(c))
    return 0.0;
  if (caster_.clearance(c.x, c.y) >= best)
    return best;  // the distance field already guarantees it
  // Exact point-to-square distances over the cells that could be closer than `best`.
  const double h = 0.5 * g.resolution;
  const int n = static_cast<int>(std::ceil(best / g.resolution)) + 1;
  for (int cy = std::max(0, c.y - n); cy <= std::min(g.height - 1, c.y + n); ++cy)
  {
    const double dy = std::max(0.0, std::abs(y - g.cellCenterY(cy)) - h);
    if (dy >= best)
      continue;
    for (int cx = std::max(0, c.x - n); cx <= std::min(g.width - 1, c.x + n); ++cx)
    {
      if (!caster_.blocked(cx, cy))
        continue;
      const double dx = std::max(0.0, std::abs(x - g.cellCenterX(cx)) - h);
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace explorer_sim
