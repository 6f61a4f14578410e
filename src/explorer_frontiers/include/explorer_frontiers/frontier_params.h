// Parameters of frontier detection and selection, shared by the core, the nodelet and the tests.
#pragma once

#include <string>

#include "explorer_core/grid.h"
#include "explorer_core/robot_profile.h"

namespace explorer_frontiers
{
/// How a goal is chosen among the reachable frontiers (the paper compares nearest and farthest).
enum class Strategy
{
  kNearest,   ///< shortest path distance
  kFarthest,  ///< longest path distance
  kCombined,  ///< w_dist * distance + w_orient * heading change - w_gain * gain - w_size * length
  /// w_dist * (distance + the shortest open tour from there through every other selectable
  /// frontier, on path distances) + w_orient * heading change: the first stop of a tour through
  /// them all, so that a frontier left behind now is not a return trip later
  kTour
};

bool parseStrategy(const std::string& name, Strategy& out);
std::string toString(Strategy s);

/**
 * Every tunable of the frontier pipeline. Keys of config/frontiers.yaml are these field names;
 * robot_radius comes from the robot profile. Lengths in metres, angles in radians.
 */
struct FrontierParams
{
  // Map interpretation: occupancy in [0, free_max] is free, in [occupied_min, 100] occupied.
  int free_max{25};
  int occupied_min{65};

  // Detection.
  double robot_radius{explorer_core::defaultRobotProfile().robot_radius};  ///< [m] disc robot (robot profile key)
  double inflation_margin{0.04};   ///< [m] added to robot_radius for the dilated obstacles
  int neighbourhood{8};            ///< 4 or 8: which unknown neighbours make a free cell a frontier cell

  // Clustering (8-connected components of frontier cells).
  double min_frontier_length{0.5};  ///< [m] clusters with fewer cells x resolution are dropped
  double max_frontier_extent{3.0};  ///< [m] clusters whose bounding-box diagonal exceeds this are split
  /// A cluster shorter than min_frontier_length whose frontier goes on through the dilated
  /// obstacles (a door the dilation nearly closes: its clear middle is a few cells, its jambs'
  /// dilation the rest) is a *narrow* frontier when its clear and dilated cells together are that
  /// long; it is kept only when reachable and its viewpoint sees at least min_narrow_gain.
  bool narrow_frontiers{true};
  double min_narrow_gain{2.0};  ///< [m2] of unknown area seen from a narrow frontier's viewpoint
  /// [m] a narrow frontier's viewpoint: the reachable clear cell nearest to this far in front of
  /// it (against its normal), not the frontier itself; 0: at the frontier like the others.
  double narrow_standoff{0.4};

  // Viewpoints.
  /// [m] around the median cell (a narrow frontier's: its standoff point), for a free, clear,
  /// reachable cell
  double viewpoint_search_radius{1.0};
  /// [m] beyond robot_radius (= the planner's safety_margin): a viewpoint without this much of
  /// known free cells around it (a 0.5 m slot between a wall and a desk whose side is not seen yet,
  /// which the planner can then only enter with its narrow margin and the controller hardly) moves
  /// to the reachable clear cell nearest to the median cell, within viewpoint_search_radius, that
  /// has it and a line of sight over free cells to the median cell: the slot is looked into, not
  /// entered. Where there is none (a long narrow passage) the viewpoint stays; 0: off.
  double viewpoint_margin{0.10};

  // Information gain: unknown cells seen by `gain_rays` rays cast to `sensor_range`.
  double sensor_range{4.0};  ///< [m]
  int gain_rays{90};
  /// Gaps in known walls stop the rays and do not count, so that a gain does not run on through an
  /// unseen stretch of wall into the unknown behind it (the outside of the building behind a desk
  /// against its outer wall): unknown runs of at most gain_wall_gap between two known obstacle
  /// cells of one grid row or column that are not an opening (a straight wall hidden behind a
  /// block). An opening between two wall ends, seen from the side it opens onto, has free cells
  /// beside its first row, and its rows deeper in the wall are stacked on that one: it stays open
  /// (detail::closeWallGaps). Narrow frontiers keep their rays: their gain is bounded by the
  /// known extent instead. false: only known obstacles stop the rays.
  bool gain_closes_gaps{true};
  double gain_wall_gap{2.0};  ///< [m]

  // Selection.
  std::string strategy{"combined"};  ///< nearest | farthest | combined | tour
  double w_dist{1.0};                ///< cost per metre of path
  double w_orient{0.5};              ///< cost per radian of heading change
  double w_gain{0.1};                ///< cost reduction per m^2 of visible unknown area
  double w_size{0.0};                ///< cost reduction per metre of frontier length
  double min_distance{1.0};          ///< [m] frontiers at least this far (path) are preferred
  double hysteresis_margin{0.5};     ///< keep the previous goal unless another is better by this much (cost)
  double hysteresis_radius{0.5};     ///< [m] a frontier within this of the previous goal is "the same"
  /// tour: the tour runs through this many selectable frontiers, the nearest by path distance (one
  /// wavefront each); the others rank after them
  int tour_max_frontiers{40};
  /// combined: a frontier showing at most this much unknown area [m^2] (a corner behind a jamb, a
  /// closet: cleared by one visit) that the best goal would leave behind is a leftover, taken first
  /// when that costs at most leftover_detour more path; 0 = off (shipped: 4 measured no better,
  /// docs/RESULTS.md)
  double leftover_gain{0.0};
  double leftover_detour{4.0};  ///< [m] the most extra path a leftover may cost before the best goal

  /// Refuses inconsistent values; `why` names the parameter and its value.
  bool validate(std::string* why = nullptr) const;

  explorer_core::OccupancyThresholds thresholds() const { return {free_max, occupied_min}; }
  /// Radius [m] of the dilation of obstacles: robot_radius + inflation_margin.
  double inflationRadius() const { return robot_radius + inflation_margin; }
  Strategy strategyEnum() const;

  /**
   * Fills every field from a source: `get(name, field)` overwrites `field` when the source holds
   * `name` and leaves the default otherwise. The nodelet passes ros::NodeHandle::param, the tests a
   * YAML reader, so both go through the same list of keys.
   */
  template <class Get>
  void load(Get&& get)
  {
    get("free_max", free_max);
    get("occupied_min", occupied_min);
    get("robot_radius", robot_radius);
    get("inflation_margin", inflation_margin);
    get("neighbourhood", neighbourhood);
    get("min_frontier_length", min_frontier_length);
    get("max_frontier_extent", max_frontier_extent);
    get("narrow_frontiers", narrow_frontiers);
    get("min_narrow_gain", min_narrow_gain);
    get("narrow_standoff", narrow_standoff);
    get("viewpoint_search_radius", viewpoint_search_radius);
    get("viewpoint_margin", viewpoint_margin);
    get("sensor_range", sensor_range);
    get("gain_rays", gain_rays);
    get("gain_closes_gaps", gain_closes_gaps);
    get("gain_wall_gap", gain_wall_gap);
    get("strategy", strategy);
    get("w_dist", w_dist);
    get("w_orient", w_orient);
    get("w_gain", w_gain);
    get("w_size", w_size);
    get("min_distance", min_distance);
    get("hysteresis_margin", hysteresis_margin);
    get("hysteresis_radius", hysteresis_radius);
    get("tour_max_frontiers", tour_max_frontiers);
    get("leftover_gain", leftover_gain);
    get("leftover_detour", leftover_detour);
  }
};

/// The frontier nodelet's own keys (config/frontiers.yaml's last block; frames from the robot profile).
struct FrontierNodeParams
{
  std::string map_frame{explorer_core::defaultRobotProfile().map_frame};
  std::string base_frame{explorer_core::defaultRobotProfile().base_frame};
  bool publish_cells{false};  ///< fill Frontier.cells in ~frontiers (large messages)

  template <class Get>
  void load(Get&& get)
  {
    get("map_frame", map_frame);
    get("base_frame", base_frame);
    get("publish_cells", publish_cells);
  }
};

}  // namespace explorer_frontiers
