// Small synthetic worlds for the simulator's tests.
#pragma once

#include "explorer_core/grid.h"

namespace explorer_sim_test
{
/// A free box room: `w` x `h` cells of `res` [m], origin (0, 0), with a one-cell wall all round.
inline explorer_core::OccupancyGrid boxRoom(int w, int h, double res)
{
  explorer_core::GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  for (int x = 0; x < w; ++x)
    grid.at(x, 0) = grid.at(x, h - 1) = explorer_core::kOccupied;
  for (int y = 0; y < h; ++y)
    grid.at(0, y) = grid.at(w - 1, y) = explorer_core::kOccupied;
  return grid;
}
}  // namespace explorer_sim_test
