#include "explorer_core/distance_ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "explorer_core/inflation.h"

namespace explorer_core
{
namespace
{
// Thresholds on the stored step value (1 + safe advance in 1/16 cells, see kUnits).
/// Below a safe advance of 1.5 cells sphere tracing gains too little: traverse cells exactly.
constexpr int kMinJump = static_cast<int>(1.5 * 16) + 1;
/// During exact traversal, a cell with a safe advance of 3 cells resumes sphere tracing.
constexpr int kResumeJump = static_cast<int>(3.0 * 16) + 1;
}  // namespace

DistanceRayCaster::DistanceRayCaster(const GridGeometry& geometry, const cv::Mat& blocked_mask)
  : geometry_(geometry)
{
  if (blocked_mask.type() != CV_8U || blocked_mask.rows != geometry.height || blocked_mask.cols != geometry.width)
    throw std::invalid_argument("DistanceRayCaster: mask size or type does not match the grid " +
                                geometry.describe());
  // Distance in cells between cell centres. Any point of a cell lies within sqrt(2)/2 of its centre
  // and any point of a blocked cell within sqrt(2)/2 of that centre, so a point of this cell is at
  // least d - sqrt(2) from every blocked point; a small margin absorbs float rounding.
  const cv::Mat dist = distanceField(blocked_mask, 1.0);
  step_.resize(geometry.size());
  const double margin = std::sqrt(2.0) + 1e-3;
  for (int r = 0; r < geometry.height; ++r)
  {
    const uint8_t* m = blocked_mask.ptr<uint8_t>(r);
    const float* d = dist.ptr<float>(r);
    uint16_t* out = step_.data() + geometry.index(0, r);
    for (int c = 0; c < geometry.width; ++c)
    {
      const double safe = std::max(0.0, d[c] - margin) * kUnits;
      out[c] = m[c] != 0 ? kBlocked : static_cast<uint16_t>(1.0 + std::min(safe, 65534.0));
    }
  }
}

double DistanceRayCaster::clearance(int cx, int cy) const
{
  const uint16_t s = step_[geometry_.index(cx, cy)];
  return s == kBlocked ? 0.0 : (s - 1) / kUnits * geometry_.resolution;
}

RayHit DistanceRayCaster::cast(double x, double y, double ux, double uy, double max_range) const
{
  RayHit result;
  const GridGeometry& g = geometry_;
  const double gx0 = g.worldToGridX(x);
  const double gy0 = g.worldToGridY(y);
  int cx = static_cast<int>(std::floor(gx0));
  int cy = static_cast<int>(std::floor(gy0));
  if (!g.contains(cx, cy))
    return result;  // as castRay: leaves at once, range 0
  const double len = max_range / g.resolution;  // [cells]; t below is in cells along the unit ray
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int sx = ux > 0.0 ? 1 : (ux < 0.0 ? -1 : 0);
  const int sy = uy > 0.0 ? 1 : (uy < 0.0 ? -1 : 0);
  // Where the ray leaves the grid rectangle [0, W] x [0, H].
  const double inv_x = sx != 0 ? 1.0 / ux : kInf;
  const double inv_y = sy != 0 ? 1.0 / uy : kInf;
  const double t_exit_x = sx > 0 ? (g.width - gx0) * inv_x : (sx < 0 ? -gx0 * inv_x : kInf);
  const double t_exit_y = sy > 0 ? (g.height - gy0) * inv_y : (sy < 0 ? -gy0 * inv_y : kInf);
  const double t_exit = std::min(t_exit_x, t_exit_y);
  auto noHit = [&](RayHit& r) {
    r.hit = false;
    r.range = t_exit < len ? t_exit * g.resolution : max_range;
    return r;
  };

  const uint16_t* step = step_.data();
  constexpr double kCellsPerUnit = 1.0 / kUnits;
  const std::size_t width = static_cast<std::size_t>(g.width);
  double t = 0.0;  // ray parameter of the current point, which lies in (or on the border of) cell (cx, cy)
  if (step[cy * width + cx] == kBlocked)
  {
    result.hit = true;
    result.cell = Cell{cx, cy};
    result.range = 0.0;
    return result;
  }
  for (;;)
  {
    int s = step[cy * width + cx];
    // Sphere tracing: no blocked point lies within s of the current point.
    while (s >= kMinJump)
    {
      t += (s - 1) * kCellsPerUnit;
      if (t >= t_exit || t > len)
        return noHit(result);
      // t < t_exit keeps the point inside [0, W) x [0, H): truncation is floor; clamp rounding.
      cx = std::min(static_cast<int>(gx0 + ux * t), g.width - 1);
      cy = std::min(static_cast<int>(gy0 + uy * t), g.height - 1);
      s = step[cy * width + cx];
    }
    // Exact traversal from the point at t, as traverseCells() does from the ray's origin.
    const double t_delta_x = std::abs(inv_x);
    const double t_delta_y = std::abs(inv_y);
    // Borders are computed from the ray's origin so that the crossings agree with castRay.
    double t_max_x = sx > 0 ? (cx + 1 - gx0) * inv_x : (sx < 0 ? (cx - gx0) * inv_x : kInf);
    double t_max_y = sy > 0 ? (cy + 1 - gy0) * inv_y : (sy < 0 ? (cy - gy0) * inv_y : kInf);
    for (;;)
    {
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
      if (t > len)
        return noHit(result);
      if (!g.contains(cx, cy))
        return noHit(result);
      const int c = step[cy * width + cx];
      if (c == kBlocked)
      {
        result.hit = true;
        result.cell = Cell{cx, cy};
        result.range = t * g.resolution;
        return result;
      }
      if (c >= kResumeJump)
        break;
    }
  }
}

}  // namespace explorer_core
