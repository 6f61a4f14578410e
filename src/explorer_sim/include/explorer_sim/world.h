// The static world of the simulator: a map_server map with its blocked cells. No ROS here.
#pragma once

#include <string>

#include "explorer_core/distance_ray_caster.h"
#include "explorer_core/grid.h"

namespace explorer_sim
{
/**
 * Blocked cells are the occupied ones (explorer_core::OccupancyThresholds defaults) and, when
 * unknown_is_obstacle, the unknown ones. What lies beyond the image is decided here, once, for
 * both the contact model (clearance()) and the lidar (cast()):
 * - outside_is_obstacle (the default): a wall. The blocked mask gets a one-cell frame of blocked
 *   cells around the image, so beams hit the image's border exactly as they would hit a wall drawn
 *   just outside the outermost pixels, and the robot touches the same border (Stage closes a world
 *   with its floorplan's boundary the same way).
 * - otherwise: free space. The robot may drive off the image and beams that leave it return
 *   nothing; a beam from outside that enters the image sees what lies in it.
 */
class World
{
public:
  World() = default;
  World(const explorer_core::OccupancyGrid& grid, bool unknown_is_obstacle, bool outside_is_obstacle = true);

  /// Loads a map_server YAML; on failure `error` names the file and field (see explorer_core::loadMap).
  static bool load(const std::string& yaml_path, bool unknown_is_obstacle, bool outside_is_obstacle, World& world,
                   std::string& error);

  /// Geometry of the image (without the frame that closes it when outside_is_obstacle).
  const explorer_core::GridGeometry& geometry() const { return geometry_; }
  bool outsideIsObstacle() const { return frame_ > 0; }
  /// Whether an in-image cell (geometry().contains(cx, cy)) is blocked.
  bool blocked(int cx, int cy) const { return caster_.blocked(cx + frame_, cy + frame_); }

  /**
   * Exact distance [m] from the world point (x, y) to the nearest blocked cell (as a square),
   * which includes the frame beyond the image when outside_is_obstacle, capped at `limit` [m];
   * 0 inside a blocked cell or beyond the frame.
   */
  double clearance(double x, double y, double limit) const;

  /// True when a disc of `radius` [m] centred at (x, y) overlaps a blocked cell (or the outside, when solid).
  bool overlaps(double x, double y, double radius) const { return clearance(x, y, radius) < radius; }

  /**
   * A beam from the world point (x, y) [m] along the unit direction (ux, uy) for at most
   * `max_range` [m]: hit and range to the first blocked cell's border, or no hit (range covered).
   * The lidar's view of the same cells clearance() measures.
   */
  explorer_core::RayHit cast(double x, double y, double ux, double uy, double max_range) const
  {
    if (frame_ > 0 || geometry_.containsWorld(x, y))
      return caster_.cast(x, y, ux, uy, max_range);
    return castFromOutside(x, y, ux, uy, max_range);
  }

private:
  /// A beam that starts off the image of a world whose outside is free.
  explorer_core::RayHit castFromOutside(double x, double y, double ux, double uy, double max_range) const;

  explorer_core::GridGeometry geometry_;  ///< the image
  int frame_{0};  ///< width [cells] of the blocked frame around the image in caster_ (1 or 0)
  explorer_core::DistanceRayCaster caster_;  ///< on the image plus its frame
};

}  // namespace explorer_sim
