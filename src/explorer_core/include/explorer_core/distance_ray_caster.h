// Ray casting accelerated by a precomputed distance field (sphere tracing). No ROS here.
#pragma once

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/ray_casting.h"

namespace explorer_core
{
/**
 * Casts rays on a static grid with the same result as castRay() (same hit cell, range to the border
 * of the first blocked cell, same behaviour at max range and at the grid border), but much faster
 * in open space: far from obstacles the ray advances by the clearance of its cell (sphere tracing,
 * Hart 1996), which the distance field bounds from below; within a few cells of an obstacle it
 * switches to exact cell traversal (Amanatides & Woo 1987), so the first blocked cell is never
 * skipped. Build once per map (one distance transform), then cast from any thread (const).
 */
class DistanceRayCaster
{
public:
  DistanceRayCaster() = default;
  /**
   * @param geometry     grid geometry (frame of the rays)
   * @param blocked_mask CV_8U, geometry.height rows x geometry.width cols, non-zero = blocked;
   *                     row r is grid row r (as obstacleMask() returns it)
   */
  DistanceRayCaster(const GridGeometry& geometry, const cv::Mat& blocked_mask);

  /**
   * Ray from the world point (x, y) [m] along `angle` [rad], at most `max_range` [m]. As castRay():
   * hit with range to the first blocked cell's border; no hit with range = max_range; a ray leaving
   * the grid has no hit and the range to the grid border; a start outside the grid gives range 0.
   */
  RayHit cast(double x, double y, double angle, double max_range) const
  {
    return cast(x, y, std::cos(angle), std::sin(angle), max_range);
  }
  /// The same along the unit direction (cos_a, sin_a), for callers that rotate precomputed beams.
  RayHit cast(double x, double y, double cos_a, double sin_a, double max_range) const;

  const GridGeometry& geometry() const { return geometry_; }
  bool blocked(int cx, int cy) const { return step_[geometry_.index(cx, cy)] == kBlocked; }
  /// Lower bound [m] on the distance from any point of an in-bounds cell to the nearest blocked
  /// cell (0 next to or on an obstacle; large with no obstacle at all).
  double clearance(int cx, int cy) const;

private:
  GridGeometry geometry_;
  /// Per cell: kBlocked, or 1 + a safe advance from any point of the cell in 1/kUnits cells
  /// (rounded down, capped). 16 bits keep the table small enough to stay in cache.
  static constexpr uint16_t kBlocked = 0;
  static constexpr double kUnits = 16.0;
  std::vector<uint16_t> step_;
};

}  // namespace explorer_core
