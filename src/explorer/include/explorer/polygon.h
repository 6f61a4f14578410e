// A bounding polygon for exploration (from config or RViz clicked points). ROS-free.
#pragma once

#include <vector>

namespace explorer
{
struct Point2
{
  double x{0.0};
  double y{0.0};
};

/// Even-odd rule point-in-polygon; a polygon with fewer than 3 vertices contains every point (no bound).
inline bool insidePolygon(const std::vector<Point2>& polygon, double x, double y)
{
  if (polygon.size() < 3)
    return true;
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

}  // namespace explorer
