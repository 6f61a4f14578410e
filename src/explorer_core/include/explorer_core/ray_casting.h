// Exact cell traversal (Amanatides & Woo 1987) and ray casting on a grid. No ROS here.
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>

#include "explorer_core/grid.h"

namespace explorer_core
{
/**
 * Visits, in order, every cell that the segment from (gx0, gy0) to (gx1, gy1) passes through.
 * Coordinates are continuous grid coordinates [cells] (GridGeometry::worldToGridX/Y); cells are
 * not bounds-checked, so visit() must check GridGeometry::contains() itself where needed.
 *
 * @param visit  callable `bool(int cx, int cy, double t)`; t in [0, 1] is the segment parameter at
 *               which the segment enters the cell (0 for the first cell); return false to stop.
 * @return false when visit() stopped the traversal, true when the last cell was reached.
 */
template <class Visit>
bool traverseCells(double gx0, double gy0, double gx1, double gy1, Visit&& visit)
{
  int cx = static_cast<int>(std::floor(gx0));
  int cy = static_cast<int>(std::floor(gy0));
  const int ex = static_cast<int>(std::floor(gx1));
  const int ey = static_cast<int>(std::floor(gy1));
  const double dx = gx1 - gx0;
  const double dy = gy1 - gy0;
  const int sx = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0);
  const int sy = dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t at which the segment crosses the next vertical (x) and horizontal (y) cell border.
  const double t_delta_x = sx != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = sy != 0 ? 1.0 / std::abs(dy) : kInf;
  double t_max_x = sx > 0 ? (cx + 1 - gx0) / dx : (sx < 0 ? (gx0 - cx) / -dx : kInf);
  double t_max_y = sy > 0 ? (cy + 1 - gy0) / dy : (sy < 0 ? (gy0 - cy) / -dy : kInf);

  if (!visit(cx, cy, 0.0))
    return false;
  const int steps = std::abs(ex - cx) + std::abs(ey - cy);
  for (int i = 0; i < steps; ++i)
  {
    double t;
    if (t_max_x < t_max_y)
    {
      cx += sx;
      t = t_max_x;
      t_max_x += t_delta_x;
    }
    else
    {
      cy += sy;
      t = t_max_y;
      t_max_y += t_delta_y;
    }
    if (!visit(cx, cy, t))
      return false;
  }
  return true;
}

/// Result of one ray cast.
struct RayHit
{
  bool hit{false};   ///< a blocked cell was met within range
  double range{0};   ///< distance [m] from the origin to the hit (to the cell border), or the range covered
  Cell cell;         ///< the blocked cell when hit
};

/**
 * Casts a ray from the world point (x, y) [m] along `angle` [rad] for at most `max_range` [m] and
 * returns the distance to the border of the first cell for which blocked(cx, cy) is true. A ray
 * that leaves the grid stops there without a hit; a ray that starts in a blocked cell hits at 0.
 */
template <class Blocked>
RayHit castRay(const GridGeometry& g, double x, double y, double angle, double max_range, Blocked&& blocked)
{
  RayHit result;
  const double gx0 = g.worldToGridX(x);
  const double gy0 = g.worldToGridY(y);
  const double len = max_range / g.resolution;
  const double gx1 = gx0 + std::cos(angle) * len;
  const double gy1 = gy0 + std::sin(angle) * len;
  bool left = false;
  double t_stop = 1.0;
  traverseCells(gx0, gy0, gx1, gy1, [&](int cx, int cy, double t) {
    if (!g.contains(cx, cy))
    {
      left = true;
      t_stop = t;
      return false;
    }
    if (blocked(cx, cy))
    {
      result.hit = true;
      result.cell = Cell{cx, cy};
      t_stop = t;
      return false;
    }
    return true;
  });
  result.range = (result.hit || left) ? t_stop * max_range : max_range;
  return result;
}

}  // namespace explorer_core
