// Parameters of the mapping nodelet's ROS side (frames, rates, paths). No ROS here, so that the
// config test can load them from YAML through the same loader.
#pragma once

#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer_mapping
{
struct MappingNodeParams
{
  std::string map_frame{explorer_core::defaultRobotProfile().map_frame};    ///< frame of the published map (robot profile key)
  std::string odom_frame{explorer_core::defaultRobotProfile().odom_frame};  ///< odometry frame (robot profile key)
  /// true: this mapper is the map source and publishes map -> odom as a static identity, and the
  /// laser pose is looked up in odom_frame; false: a SLAM or localizer provides map -> odom and the
  /// laser pose is looked up in map_frame.
  bool publish_map_to_odom{true};
  /// true: each scan is matched against the map before integration (MatchingMapper) and map -> odom
  /// is the correction, on /tf at map_to_odom_rate; false: odometry alone, map -> odom a static
  /// identity (needs publish_map_to_odom).
  bool scan_matching{true};
  double map_to_odom_rate{20.0};    ///< [Hz] of map -> odom on /tf with scan_matching
  /// [s] map -> odom is stamped this far ahead of now, as gmapping and amcl do, so that lookups at
  /// the latest odometry stamp find it; must cover one period of map_to_odom_rate.
  double transform_tolerance{0.1};
  double map_rate{2.0};           ///< /map and map_metadata publications per second [Hz], when changed
  int scan_queue_size{100};       ///< scans held while waiting for tf (bag playback bursts)
  std::string save_path{"map"};   ///< default base path of ~save_map (<path>.pgm + <path>.yaml)
  /// A results folder of an earlier exploration to continue: its map.yaml is the prior map, and
  /// map -> odom starts at the last pose of its path.csv (where the robot stood, its odometry
  /// restarted at zero). Needs publish_map_to_odom. Empty: start with an empty map.
  std::string resume_dir;

  bool validate(std::string* why = nullptr) const;
};

/// Reads every MappingNodeParams field through `get(key, value&)` (untouched when absent).
template <class Get>
void readParams(Get&& get, MappingNodeParams& p)
{
  get("map_frame", p.map_frame);
  get("odom_frame", p.odom_frame);
  get("publish_map_to_odom", p.publish_map_to_odom);
  get("scan_matching", p.scan_matching);
  get("map_to_odom_rate", p.map_to_odom_rate);
  get("transform_tolerance", p.transform_tolerance);
  get("map_rate", p.map_rate);
  get("scan_queue_size", p.scan_queue_size);
  get("save_path", p.save_path);
  get("resume_dir", p.resume_dir);
}

}  // namespace explorer_mapping
