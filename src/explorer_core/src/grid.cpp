#include "explorer_core/grid.h"

#include <sstream>

namespace explorer_core
{
std::string GridGeometry::describe() const
{
  std::ostringstream s;
  s << width << "x" << height << " cells of " << resolution << " m, origin (" << origin_x << ", " << origin_y << ")";
  return s.str();
}

bool OccupancyGrid::valid(std::string* why) const
{
  std::ostringstream s;
  if (geometry.width <= 0 || geometry.height <= 0)
    s << "grid has no cells (" << geometry.width << "x" << geometry.height << ")";
  else if (!(geometry.resolution > 0.0) || !std::isfinite(geometry.resolution))
    s << "grid resolution " << geometry.resolution << " is not a positive number";
  else if (!std::isfinite(geometry.origin_x) || !std::isfinite(geometry.origin_y))
    s << "grid origin (" << geometry.origin_x << ", " << geometry.origin_y << ") is not finite";
  else if (data.size() != geometry.size())
    s << "grid data holds " << data.size() << " cells, but " << geometry.width << "x" << geometry.height << " = "
      << geometry.size() << " are needed";
  if (why)
    *why = s.str();
  return s.str().empty();
}

bool OccupancyThresholds::valid(std::string* why) const
{
  std::ostringstream s;
  if (free_max < 0 || free_max > 100)
    s << "free_max " << free_max << " is outside [0, 100]";
  else if (occupied_min < 0 || occupied_min > 100)
    s << "occupied_min " << occupied_min << " is outside [0, 100]";
  else if (free_max >= occupied_min)
    s << "free_max " << free_max << " must be below occupied_min " << occupied_min;
  if (why)
    *why = s.str();
  return s.str().empty();
}

}  // namespace explorer_core
