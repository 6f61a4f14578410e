#include "explorer_frontiers/frontier_params.h"

#include <cmath>
#include <sstream>

namespace explorer_frontiers
{
bool parseStrategy(const std::string& name, Strategy& out)
{
  if (name == "nearest")
    out = Strategy::kNearest;
  else if (name == "farthest")
    out = Strategy::kFarthest;
  else if (name == "combined")
    out = Strategy::kCombined;
  else if (name == "tour")
    out = Strategy::kTour;
  else
    return false;
  return true;
}

std::string toString(Strategy s)
{
  switch (s)
  {
    case Strategy::kNearest:
      return "nearest";
    case Strategy::kFarthest:
      return "farthest";
    case Strategy::kCombined:
      return "combined";
    case Strategy::kTour:
      return "tour";
  }
  return "?";
}

Strategy FrontierParams::strategyEnum() const
{
  Strategy s = Strategy::kCombined;
  parseStrategy(strategy, s);
  return s;
}

bool FrontierParams::validate(std::string* why) const
{
  std::ostringstream s;
  auto finite_nonneg = [&](const char* name, double v) {
    if (s.str().empty() && !(std::isfinite(v) && v >= 0.0))
      s << name << " " << v << " must be a finite number >= 0";
  };
  std::string t;
  if (!thresholds().valid(&t))
    s << t;
  if (s.str().empty() && !(std::isfinite(robot_radius) && robot_radius > 0.0))
    s << "robot_radius " << robot_radius << " must be > 0";
  finite_nonneg("inflation_margin", inflation_margin);
  if (s.str().empty() && neighbourhood != 4 && neighbourhood != 8)
    s << "neighbourhood " << neighbourhood << " must be 4 or 8";
  finite_nonneg("min_frontier_length", min_frontier_length);
  if (s.str().empty() && !(std::isfinite(max_frontier_extent) && max_frontier_extent > 0.0))
    s << "max_frontier_extent " << max_frontier_extent << " must be > 0";
  finite_nonneg("min_narrow_gain", min_narrow_gain);
  finite_nonneg("narrow_standoff", narrow_standoff);
  finite_nonneg("viewpoint_search_radius", viewpoint_search_radius);
  finite_nonneg("viewpoint_margin", viewpoint_margin);
  if (s.str().empty() && !(std::isfinite(sensor_range) && sensor_range > 0.0 && sensor_range <= 100.0))
    s << "sensor_range " << sensor_range << " must be in (0, 100] m";
  if (s.str().empty() && (gain_rays < 1 || gain_rays > 10000))
    s << "gain_rays " << gain_rays << " must be in [1, 10000]";
  if (s.str().empty() && !(std::isfinite(gain_wall_gap) && gain_wall_gap >= 0.0 && gain_wall_gap <= 100.0))
    s << "gain_wall_gap " << gain_wall_gap << " must be in [0, 100] m";
  Strategy st;
  if (s.str().empty() && !parseStrategy(strategy, st))
    s << "strategy '" << strategy << "' must be nearest, farthest, combined or tour";
  finite_nonneg("w_dist", w_dist);
  finite_nonneg("w_orient", w_orient);
  finite_nonneg("w_gain", w_gain);
  finite_nonneg("w_size", w_size);
  finite_nonneg("min_distance", min_distance);
  finite_nonneg("hysteresis_margin", hysteresis_margin);
  finite_nonneg("hysteresis_radius", hysteresis_radius);
  if (s.str().empty() && (tour_max_frontiers < 1 || tour_max_frontiers > 1000))
    s << "tour_max_frontiers " << tour_max_frontiers << " must be in [1, 1000]";
  finite_nonneg("leftover_gain", leftover_gain);
  finite_nonneg("leftover_detour", leftover_detour);
  if (why)
    *why = s.str();
  return s.str().empty();
}

}  // namespace explorer_frontiers
