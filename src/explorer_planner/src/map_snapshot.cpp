#include "explorer_planner/map_snapshot.h"

#include <algorithm>
#include <limits>

#include "explorer_core/inflation.h"

namespace explorer_planner
{
using explorer_core::Cell;

MapSnapshot::MapSnapshot(const explorer_core::OccupancyGrid& grid, const explorer_core::OccupancyThresholds& thresholds)
  : geometry_(grid.geometry)
{
  clearance_ = explorer_core::distanceField(explorer_core::obstacleMask(grid, thresholds, false), geometry_.resolution);
  unknown_ = cv::Mat(geometry_.height, geometry_.width, CV_8U, cv::Scalar(0));
  for (int r = 0; r < geometry_.height; ++r)
  {
    uint8_t* u = unknown_.ptr<uint8_t>(r);
    for (int c = 0; c < geometry_.width; ++c)
      u[c] = thresholds.isUnknown(grid.at(c, r)) && !thresholds.isOccupied(grid.at(c, r)) ? 255 : 0;
  }
}

ValidityRule::ValidityRule(const MapSnapshot& map, const PlannerParams& params, const explorer_core::Pose2D& start)
  : map_(map)
  , required_(params.clearance())
  , start_required_(params.clearance())
  , policy_(params.unknownPolicy())
  , unknown_radius2_(params.unknown_start_radius * params.unknown_start_radius)
  , escape_radius2_(params.start_escape_radius * params.start_escape_radius)
  , start_(start)
{
  const auto& g = map_.geometry();
  if (explorer_core::isFinite(start) && g.containsWorld(start.x, start.y))
  {
    const Cell c = g.worldToCell(start.x, start.y);
    // Slightly below the start's clearance so that the start itself passes.
    start_required_ = std::min(required_, static_cast<double>(map_.clearance(c.x, c.y)) - 1e-6);
  }
}

double ValidityRule::requiredAt(double x, double y) const
{
  const double dx = x - start_.x;
  const double dy = y - start_.y;
  return dx * dx + dy * dy <= escape_radius2_ ? start_required_ : required_;
}

double ValidityRule::margin(double x, double y) const
{
  constexpr double kInvalid = -std::numeric_limits<double>::infinity();
  const auto& g = map_.geometry();
  if (!g.containsWorld(x, y))
    return kInvalid;
  const Cell c = g.worldToCell(x, y);
  const float clear = map_.clearance(c.x, c.y);
  if (clear <= 0.0f)
    return kInvalid;  // an obstacle cell is never valid, even at the start
  if (policy_ != UnknownPolicy::kFree && map_.unknown(c.x, c.y))
  {
    const double dx = x - start_.x;
    const double dy = y - start_.y;
    if (policy_ == UnknownPolicy::kForbidden || dx * dx + dy * dy > unknown_radius2_)
      return kInvalid;
  }
  return clear - requiredAt(x, y);
}

bool ValidityRule::valid(double x, double y) const { return margin(x, y) > 0.0; }

double ValidityRule::safeRadius(double x, double y) const
{
  const auto& g = map_.geometry();
  if (policy_ != UnknownPolicy::kFree || !g.containsWorld(x, y))
    return 0.0;
  const Cell c = g.worldToCell(x, y);
  const double to_border = std::min({x - g.origin_x, g.origin_x + g.width * g.resolution - x, y - g.origin_y,
                                     g.origin_y + g.height * g.resolution - y});
  return std::max(0.0, std::min(map_.clearance(c.x, c.y) - required_ - 1.5 * g.resolution, to_border - 1e-9));
}

}  // namespace explorer_planner
