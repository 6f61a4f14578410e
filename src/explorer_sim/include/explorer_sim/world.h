// The static world of the simulator: a map_server map with its blocked cells. No ROS here.
#pragma once

#include <string>

#include "explorer_core/distance_ray_caster.h"
#include "explorer_core/grid.h"

namespace explorer_sim
{
/**
 * Blocked cells are the occupied ones (explorer_core::OccupancyThresholds defaults) and, when
 * unknown_is_obstacle, the unknown ones; beyond the grid's border is solid for the robot but
 * rays leave through it without a return (as in Stage).
 */
class World
{
public:
  World() = default;
  World(const explorer_core::OccupancyGrid& grid, bool unknown_is_obstacle);

  /// Loads a map_server YAML; on failure `error` names the file and field (see explorer_core::loadMap).
  static bool load(const std::string& yaml_path, bool unknown_is_obstacle, World& world, std::string& error);

  const explorer_core::GridGeometry& geometry() const { return caster_.geometry(); }
  const explorer_core::DistanceRayCaster& caster() const { return caster_; }
  bool blocked(int cx, int cy) const { return caster_.blocked(cx, cy); }

  /**
   * Exact distance [m] from the world point (x, y) to the nearest blocked cell (as a square) or to
   * the grid's border, capped at `limit` [m]; 0 inside a blocked cell or outside the grid.
   */
  double clearance(double x, double y, double limit) const;

  /// True when a disc of `radius` [m] centred at (x, y) overlaps a blocked cell or the outside.
  bool overlaps(double x, double y, double radius) const { return clearance(x, y, radius) < radius; }

private:
  explorer_core::DistanceRayCaster caster_;
};

}  // namespace explorer_sim
