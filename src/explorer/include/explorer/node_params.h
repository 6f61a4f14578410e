// The exploration nodelet's own settings (config/explorer.yaml's first block, the robot profile's
// radius and frames, results_dir from the launch file); the loop's are LoopParams. No ROS here, so
// that the config test reads them through the same key list as the nodelet.
#pragma once

#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer
{
struct ExplorationNodeParams
{
  double rate{2.0};                ///< [Hz] loop steps
  bool autostart{true};            ///< start when the map and tf arrive (else call ~start)
  bool return_to_start{false};     ///< drive back to the start pose when exploration is complete
  bool recovery{true};             ///< after a blocked goal, a short escape move first
  double checkpoint_period{30.0};  ///< [s] map + report written every period while exploring; 0: only at the end
  std::string results_dir;         ///< where the map and the report go (set by the launch file); empty: none
  /// A results folder of an earlier run whose report this one continues (its times, path, distance
  /// and counters; set by the launch file's resume); empty: a new report.
  std::string resume_dir;
  std::string map_frame{explorer_core::defaultRobotProfile().map_frame};
  std::string base_frame{explorer_core::defaultRobotProfile().base_frame};
  double robot_radius{explorer_core::defaultRobotProfile().robot_radius};  ///< [m] for escape moves

  /// Calls `get(key, field)` for every key (the nodelet's rosparam reader, the config test's YAML).
  template <class Get>
  void load(Get&& get)
  {
    get("rate", rate);
    get("autostart", autostart);
    get("return_to_start", return_to_start);
    get("recovery", recovery);
    get("checkpoint_period", checkpoint_period);
    get("results_dir", results_dir);
    get("resume_dir", resume_dir);
    get("map_frame", map_frame);
    get("base_frame", base_frame);
    get("robot_radius", robot_radius);
  }
};

}  // namespace explorer
