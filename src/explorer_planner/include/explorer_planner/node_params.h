// The planner nodelet's own settings (config/planner.yaml's nodelet keys; the planner's are
// PlannerParams). No ROS here, so that the config test reads them through the same key list.
#pragma once

#include <cmath>
#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer_planner
{
/// Nodelet-only settings (the planner's own are PlannerParams).
struct NodeParams
{
  std::string map_frame{explorer_core::defaultRobotProfile().map_frame};
  std::string base_frame{explorer_core::defaultRobotProfile().base_frame};
  bool use_goal_heading{true};   ///< for move_base goals (RViz's 2D Nav Goal gives a heading)
  int max_replan_failures{3};    ///< consecutive failed replans before the goal is aborted
  bool publish_tree{true};
  double tf_timeout{0.1};        ///< [s] for the robot pose lookup
  /// [s] the controller may report FAILED (stale odometry or scan: a driver hiccup, a loaded
  /// machine) this long, standing still, before the goal is aborted; 0: abort at once.
  double controller_patience{10.0};

  bool validate(std::string* why) const
  {
    if (map_frame.empty() || base_frame.empty())
      return (*why = "map_frame and base_frame must not be empty"), false;
    if (max_replan_failures < 0)
      return (*why = "max_replan_failures = " + std::to_string(max_replan_failures) + ": must be >= 0"), false;
    if (!(tf_timeout >= 0.0 && tf_timeout <= 5.0))
      return (*why = "tf_timeout = " + std::to_string(tf_timeout) + ": must be in [0, 5] s"), false;
    if (!(controller_patience >= 0.0 && std::isfinite(controller_patience)))
      return (*why = "controller_patience = " + std::to_string(controller_patience) + ": must be >= 0 s"), false;
    return true;
  }

  /// Calls `get(name, field)` for every key (the nodelet's rosparam reader, the config test's YAML).
  template <class Get>
  void load(Get&& get)
  {
    get("map_frame", map_frame);
    get("base_frame", base_frame);
    get("use_goal_heading", use_goal_heading);
    get("max_replan_failures", max_replan_failures);
    get("publish_tree", publish_tree);
    get("tf_timeout", tf_timeout);
    get("controller_patience", controller_patience);
  }
};

}  // namespace explorer_planner
