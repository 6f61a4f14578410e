#include "explorer_sim/world.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "explorer_core/inflation.h"
#include "explorer_core/map_io.h"

namespace explorer_sim
{
namespace
{
/**
 * The mask and geometry the caster works on. A solid outside becomes a one-cell frame of blocked
 * cells around the image (the geometry's origin moves out by one cell): the caster then stops at
 * the image's border like at any wall, and clearance() measures the border as the frame's cells,
 * so lidar and contact model read the same cells and need no special case for the border.
 */
explorer_core::DistanceRayCaster makeCaster(const explorer_core::OccupancyGrid& grid, bool unknown_is_obstacle,
                                            int frame)
{
  const cv::Mat mask = explorer_core::obstacleMask(grid, explorer_core::OccupancyThresholds(), unknown_is_obstacle);
  if (frame == 0)
    return explorer_core::DistanceRayCaster(grid.geometry, mask);
  cv::Mat framed;
  cv::copyMakeBorder(mask, framed, frame, frame, frame, frame, cv::BORDER_CONSTANT, cv::Scalar(255));
  explorer_core::GridGeometry g = grid.geometry;
  g.width += 2 * frame;
  g.height += 2 * frame;
  g.origin_x -= frame * g.resolution;
  g.origin_y -= frame * g.resolution;
  return explorer_core::DistanceRayCaster(g, framed);
}
}  // namespace

World::World(const explorer_core::OccupancyGrid& grid, bool unknown_is_obstacle, bool outside_is_obstacle)
  : geometry_(grid.geometry)
  , frame_(outside_is_obstacle ? 1 : 0)
  , caster_(makeCaster(grid, unknown_is_obstacle, frame_))
{
}

bool World::load(const std::string& yaml_path, bool unknown_is_obstacle, bool outside_is_obstacle, World& world,
                 std::string& error)
{
  explorer_core::LoadedMap map;
  if (!explorer_core::loadMap(yaml_path, map, error))
    return false;
  world = World(map.grid, unknown_is_obstacle, outside_is_obstacle);
  return true;
}

double World::clearance(double x, double y, double limit) const
{
  // The caster's grid: the image, plus the blocked frame when the outside is solid.
  const explorer_core::GridGeometry& g = caster_.geometry();
  if (!std::isfinite(x) || !std::isfinite(y) || !(limit > 0.0) || g.empty())
    return 0.0;
  double best = limit;
  const double gx = g.worldToGridX(x);
  const double gy = g.worldToGridY(y);
  const bool inside = gx >= 0.0 && gy >= 0.0 && gx < g.width && gy < g.height;
  if (!inside)
  {
    if (frame_ > 0)
      return 0.0;  // beyond the frame: inside the solid outside
    // Free outside: only the image's cells can be near. Farther than `best` from the image (this
    // also keeps the cell indices below in int range for a finite limit) nothing is.
    const double x1 = g.origin_x + g.width * g.resolution;
    const double y1 = g.origin_y + g.height * g.resolution;
    const double out_x = std::max({0.0, g.origin_x - x, x - x1});
    const double out_y = std::max({0.0, g.origin_y - y, y - y1});
    if (std::hypot(out_x, out_y) >= best)
      return best;
  }
  const explorer_core::Cell c{static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy))};
  if (inside && caster_.clearance(c.x, c.y) >= best)
    return best;  // the distance field already guarantees it
  // Exact point-to-square distances over the cells that could be closer than `best`.
  const double h = 0.5 * g.resolution;
  const int n = static_cast<int>(std::min(std::ceil(best / g.resolution) + 1.0, static_cast<double>(g.width + g.height)));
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

explorer_core::RayHit World::castFromOutside(double x, double y, double ux, double uy, double max_range) const
{
  explorer_core::RayHit miss;
  miss.range = max_range;
  const explorer_core::GridGeometry& g = geometry_;
  if (g.empty() || !std::isfinite(x) || !std::isfinite(y))
    return miss;
  // The free space outside returns nothing: the beam sees only what it meets once it enters the
  // image, as the robot that drove off it would bump into it. Entry and exit by the slab method.
  const double lo[2] = {g.origin_x, g.origin_y};
  const double hi[2] = {g.origin_x + g.width * g.resolution, g.origin_y + g.height * g.resolution};
  const double p[2] = {x, y};
  const double u[2] = {ux, uy};
  double t_in = 0.0, t_out = max_range;
  for (int k = 0; k < 2; ++k)
  {
    if (u[k] == 0.0)
    {
      if (p[k] < lo[k] || p[k] >= hi[k])
        return miss;  // parallel to the image, beside it
      continue;
    }
    double t0 = (lo[k] - p[k]) / u[k];
    double t1 = (hi[k] - p[k]) / u[k];
    if (t0 > t1)
      std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  // Start a hair inside, so that rounding cannot put the entry point back on the outside (the
  // caster gives no return from there); a millionth of a cell changes no range measurably.
  const double t = t_in + 1e-6 * g.resolution;
  if (t >= t_out)
    return miss;
  explorer_core::RayHit hit = caster_.cast(x + ux * t, y + uy * t, ux, uy, max_range - t);
  hit.range += t;
  return hit;
}

}  // namespace explorer_sim
