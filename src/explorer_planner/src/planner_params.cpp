#include "explorer_planner/planner_params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

namespace explorer_planner
{
bool parseUnknownPolicy(const std::string& text, UnknownPolicy& policy)
{
  if (text == "free")
    policy = UnknownPolicy::kFree;
  else if (text == "forbidden")
    policy = UnknownPolicy::kForbidden;
  else if (text == "near_start")
    policy = UnknownPolicy::kNearStart;
  else
    return false;
  return true;
}

std::string toString(UnknownPolicy policy)
{
  switch (policy)
  {
    case UnknownPolicy::kFree:
      return "free";
    case UnknownPolicy::kForbidden:
      return "forbidden";
    case UnknownPolicy::kNearStart:
      return "near_start";
  }
  return "?";
}

UnknownPolicy PlannerParams::unknownPolicy() const
{
  UnknownPolicy p = UnknownPolicy::kFree;
  parseUnknownPolicy(unknown_policy, p);
  return p;
}

namespace
{
template <class T>
bool refuse(std::string* why, const char* name, const T& value, const char* rule)
{
  if (why)
  {
    std::ostringstream s;
    s << name << " = " << value << ": " << rule;
    *why = s.str();
  }
  return false;
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

bool PlannerParams::validate(std::string* why) const
{
  if (!positive(turning_radius))
    return refuse(why, "turning_radius", turning_radius, "must be > 0");
  if (!positive(robot_radius))
    return refuse(why, "robot_radius", robot_radius, "must be > 0");
  if (!nonNegative(safety_margin))
    return refuse(why, "safety_margin", safety_margin, "must be >= 0");
  if (!nonNegative(narrow_safety_margin))
    return refuse(why, "narrow_safety_margin", narrow_safety_margin, "must be >= 0");
  if (!(narrow_detour_ratio == 0.0 || narrow_detour_ratio >= 1.0) || !std::isfinite(narrow_detour_ratio))
    return refuse(why, "narrow_detour_ratio", narrow_detour_ratio, "must be 0 (off) or >= 1");
  if (!nonNegative(keep_margin_slack))
    return refuse(why, "keep_margin_slack", keep_margin_slack, "must be >= 0");
  if (free_max < 0 || free_max > 100)
    return refuse(why, "free_max", free_max, "must be in [0, 100]");
  if (occupied_min <= free_max || occupied_min > 100)
    return refuse(why, "occupied_min", occupied_min, "must be in (free_max, 100]");
  UnknownPolicy p;
  if (!parseUnknownPolicy(unknown_policy, p))
    return refuse(why, "unknown_policy", unknown_policy, "must be free, forbidden or near_start");
  if (!nonNegative(unknown_start_radius))
    return refuse(why, "unknown_start_radius", unknown_start_radius, "must be >= 0");
  if (!nonNegative(start_escape_radius))
    return refuse(why, "start_escape_radius", start_escape_radius, "must be >= 0");
  if (!positive(goal_tolerance))
    return refuse(why, "goal_tolerance", goal_tolerance, "must be > 0");
  if (!(goal_search_radius >= 0.0 && goal_search_radius <= 5.0))
    return refuse(why, "goal_search_radius", goal_search_radius, "must be in [0, 5] m");
  if (!(goal_bias >= 0.0 && goal_bias < 1.0))
    return refuse(why, "goal_bias", goal_bias, "must be in [0, 1)");
  if (!positive(range))
    return refuse(why, "range", range, "must be > 0");
  if (!(std::isfinite(rewire_factor) && rewire_factor >= 1.0))
    return refuse(why, "rewire_factor", rewire_factor, "must be >= 1 (RRT* asymptotic optimality)");
  if (max_iterations < 1)
    return refuse(why, "max_iterations", max_iterations, "must be >= 1");
  if (improve_iterations < 0)
    return refuse(why, "improve_iterations", improve_iterations, "must be >= 0 (0: off)");
  if (!positive(time_budget))
    return refuse(why, "time_budget", time_budget, "must be > 0");
  if (!nonNegative(early_stop_ratio))
    return refuse(why, "early_stop_ratio", early_stop_ratio, "must be >= 0 (0 disables)");
  if (seed < 0)
    return refuse(why, "seed", seed, "must be >= 0");
  if (shortcut_attempts < 0)
    return refuse(why, "shortcut_attempts", shortcut_attempts, "must be >= 0");
  if (!nonNegative(preferred_clearance))
    return refuse(why, "preferred_clearance", preferred_clearance, "must be >= 0");
  if (!nonNegative(clearance_weight))
    return refuse(why, "clearance_weight", clearance_weight, "must be >= 0");
  if (start_headings < 1 || start_headings > 64)
    return refuse(why, "start_headings", start_headings, "must be in [1, 64]");
  if (!(guide_bias >= 0.0 && guide_bias < 1.0))
    return refuse(why, "guide_bias", guide_bias, "must be in [0, 1)");
  if (!positive(path_spacing) || path_spacing > 1.0)
    return refuse(why, "path_spacing", path_spacing, "must be in (0, 1] m");
  return true;
}

bool loadParamsYaml(const std::string& path, PlannerParams& params, std::string& error)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const std::exception& e)
  {
    error = path + ": " + e.what();
    return false;
  }
  bool ok = true;
  auto get = [&](const char* name, auto& value) {
    const YAML::Node n = root[name];
    if (!n)
      return false;
    try
    {
      value = n.as<std::remove_reference_t<decltype(value)>>();
      return true;
    }
    catch (const std::exception& e)
    {
      if (ok)
        error = path + ": " + name + ": " + e.what();
      ok = false;
      return false;
    }
  };
  readParams(params, get);
  return ok;
}

}  // namespace explorer_planner
