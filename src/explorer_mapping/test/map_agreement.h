// Agreement of a built map with a ground-truth world, for the tests. No ROS here.
#pragma once

#include "explorer_core/grid.h"

namespace explorer_mapping_test
{
struct Agreement
{
  long known{0};       ///< cells known (free or occupied) in both the map and the world
  long agree{0};       ///< ... with the same class
  long free_truth{0};  ///< free cells of the world (by the map's cells)
  long free_seen{0};   ///< ... known free in the map
  long occ_known{0};   ///< occupied cells of the world known in the map
  long occ_agree{0};   ///< ... known occupied
  double ratio() const { return known ? static_cast<double>(agree) / static_cast<double>(known) : 0.0; }
  double freeSeen() const { return free_truth ? static_cast<double>(free_seen) / static_cast<double>(free_truth) : 0.0; }
};

/// Classifies each cell of `map` and the world cell under its centre with the default thresholds;
/// counts the cells both know. World cells outside the world's grid are unknown.
inline Agreement compareWithWorld(const explorer_core::OccupancyGrid& map, const explorer_core::OccupancyGrid& world)
{
  const explorer_core::OccupancyThresholds th;
  Agreement a;
  for (int cy = 0; cy < map.geometry.height; ++cy)
    for (int cx = 0; cx < map.geometry.width; ++cx)
    {
      const auto wc = world.geometry.worldToCell(map.geometry.cellCenterX(cx), map.geometry.cellCenterY(cy));
      const int8_t t = world.geometry.contains(wc) ? world.at(wc.x, wc.y) : explorer_core::kUnknown;
      const int8_t v = map.at(cx, cy);
      if (th.isFree(t))
      {
        ++a.free_truth;
        a.free_seen += th.isFree(v);
      }
      if (th.isUnknown(v) || th.isUnknown(t))
        continue;
      ++a.known;
      a.agree += th.isFree(v) == th.isFree(t);
      if (th.isOccupied(t))
      {
        ++a.occ_known;
        a.occ_agree += th.isOccupied(v);
      }
    }
  return a;
}

}  // namespace explorer_mapping_test
