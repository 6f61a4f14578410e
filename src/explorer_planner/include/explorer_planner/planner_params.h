// Parameters of the Dubins RRT* planner (config/planner.yaml keys = field names). No ROS here.
#pragma once

#include <cstdint>
#include <string>

#include "explorer_core/robot_profile.h"

namespace explorer_planner
{
/// How cells of unknown occupancy are treated by the validity checker.
enum class UnknownPolicy
{
  kFree,       ///< unknown is traversable (exploration: the map is refined as the robot drives)
  kForbidden,  ///< a pose whose centre cell is unknown is invalid
  kNearStart   ///< forbidden, except within unknown_start_radius of the start
};

/// Parses "free" | "forbidden" | "near_start"; false for anything else.
bool parseUnknownPolicy(const std::string& text, UnknownPolicy& policy);
std::string toString(UnknownPolicy policy);

struct PlannerParams
{
  // Robot and map.
  double turning_radius{0.2};      ///< Dubins minimum turning radius [m] (paper: 0.2 and 0.4)
  double robot_radius{explorer_core::defaultRobotProfile().robot_radius};  ///< disc footprint [m] (robot profile key)
  double safety_margin{0.10};      ///< extra clearance beyond robot_radius [m] (room for the controller)
  /// [m] when no path keeps safety_margin (NO_SOLUTION: a door 0.5 m wide for a 0.354 m robot),
  /// the query is tried again keeping only this much; the path then says so
  /// (PlanResult::safety_margin).
  /// >= safety_margin: no second try.
  double narrow_safety_margin{0.04};
  /// A path found keeping safety_margin that is longer than this times the Dubins lower bound is
  /// planned once more keeping narrow_safety_margin, and the narrow path is taken when it is this
  /// many times shorter: a 0.5 m door beside the robot is used rather than a detour through the
  /// building. 0: the narrow margin only when no path keeps safety_margin.
  double narrow_detour_ratio{1.5};
  /// [m] A path being followed is blocked only when the map comes closer to it than the margin it
  /// was planned with minus this slack (never below robot_radius alone): one cell of mapping noise
  /// at a door jamb does not send the robot around the building. What the lidar sees closer than
  /// robot_radius + collision_margin still stops the controller.
  double keep_margin_slack{0.05};
  int free_max{25};                ///< occupancy values in [0, free_max] are free
  int occupied_min{65};            ///< values >= occupied_min are obstacles
  std::string unknown_policy{"free"};  ///< free | forbidden | near_start
  double unknown_start_radius{0.5};    ///< [m] for near_start
  /// A start inside the inflated zone (but not on an obstacle cell) is accepted; within this radius
  /// [m] of the start the required clearance is relaxed to the start's own, so the robot can leave.
  double start_escape_radius{1.0};
  double goal_tolerance{0.1};      ///< goal position tolerance [m]
  /// A goal that is invalid (too close to an obstacle, in one, in forbidden unknown) is moved to the
  /// nearest valid position within this radius [m] (move_base's planner tolerance); 0: refused.
  double goal_search_radius{0.3};

  // RRT* (Karaman & Frazzoli 2011) as OMPL implements it.
  double goal_bias{0.05};          ///< probability of sampling the goal
  double range{3.0};               ///< maximum extension length [m]
  double rewire_factor{1.1};       ///< k_rrt = rewire_factor * k_rrt*
  int max_iterations{5000};        ///< termination: iterations ...
  double time_budget{2.0};         ///< ... or time [s], whichever comes first
  /// Stop as soon as the tree's cost is within this fraction of the Dubins lower bound (0.02 = 2%);
  /// 0 disables early stopping.
  double early_stop_ratio{0.02};
  /// Once a path to the goal exists, stop after this many more iterations (0: never stop early
  /// this way). With a high max_iterations, hard queries keep searching while easy ones do not
  /// spend the whole budget polishing a path that RRT* will barely shorten.
  int improve_iterations{300};
  int seed{1};                     ///< RNG seed; the same request with the same seed gives the same tree

  // Post-processing.
  int shortcut_attempts{150};      ///< random Dubins shortcut attempts after vertex reduction
  /// Vertex reduction and shortcuts minimise length + clearance_weight * the integral over the path
  /// of (robot_radius + safety_margin + preferred_clearance - clearance), where positive [m]: a
  /// shortcut that would cut a corner or run along a wall closer than this to it must save more
  /// length than the clearance it gives up. 0 (either): the shortest path, whatever its clearance.
  double preferred_clearance{0.2};
  double clearance_weight{5.0};    ///< [1/m] see preferred_clearance
  /// A differential drive turns in place: the tree is rooted at this many evenly spaced headings at
  /// the start position (the robot's own first), so a goal behind the robot in a corridor too
  /// narrow for a forward U-turn is still reached; the controller turns to the path's first
  /// heading. 1: only the robot's heading (a pure Dubins vehicle).
  int start_headings{8};
  /// Probability that a sample is drawn near the grid shortest path start -> goal (with the
  /// path's heading) instead of uniformly over the free cells: doors and bends become easy for
  /// the Dubins tree. 0: uniform sampling only (plain RRT*).
  double guide_bias{0.5};
  double path_spacing{0.05};       ///< maximum spacing [m] of the returned poses (half a cell at most)

  /// Checks every value; on failure `why` names the parameter and its value.
  bool validate(std::string* why = nullptr) const;
  UnknownPolicy unknownPolicy() const;
  double clearance() const { return robot_radius + safety_margin; }
  /// The margin a path planned with `planned_margin` (< 0: safety_margin) must keep to stay valid.
  double keepMargin(double planned_margin) const
  {
    const double m = planned_margin >= 0.0 ? planned_margin : safety_margin;
    return m > keep_margin_slack ? m - keep_margin_slack : 0.0;
  }
};

/**
 * Reads every field through `get(name, value)` (overloads for double&, int&, std::string&; each
 * returns false when the key is absent and leaves the value untouched). One list of keys, used by
 * the ROS parameter loader and by the YAML loader of the tests and the benchmark.
 */
template <class Get>
void readParams(PlannerParams& p, Get&& get)
{
  get("turning_radius", p.turning_radius);
  get("robot_radius", p.robot_radius);
  get("safety_margin", p.safety_margin);
  get("narrow_safety_margin", p.narrow_safety_margin);
  get("narrow_detour_ratio", p.narrow_detour_ratio);
  get("keep_margin_slack", p.keep_margin_slack);
  get("free_max", p.free_max);
  get("occupied_min", p.occupied_min);
  get("unknown_policy", p.unknown_policy);
  get("unknown_start_radius", p.unknown_start_radius);
  get("start_escape_radius", p.start_escape_radius);
  get("goal_tolerance", p.goal_tolerance);
  get("goal_search_radius", p.goal_search_radius);
  get("goal_bias", p.goal_bias);
  get("range", p.range);
  get("rewire_factor", p.rewire_factor);
  get("max_iterations", p.max_iterations);
  get("time_budget", p.time_budget);
  get("improve_iterations", p.improve_iterations);
  get("early_stop_ratio", p.early_stop_ratio);
  get("seed", p.seed);
  get("shortcut_attempts", p.shortcut_attempts);
  get("preferred_clearance", p.preferred_clearance);
  get("clearance_weight", p.clearance_weight);
  get("start_headings", p.start_headings);
  get("guide_bias", p.guide_bias);
  get("path_spacing", p.path_spacing);
}

/**
 * Loads the keys present in one or more YAML files (later files override earlier ones; unknown keys
 * are ignored, e.g. the robot profile's velocity limits). False with `error` on a parse error or a
 * value of the wrong type.
 */
bool loadParamsYaml(const std::string& path, PlannerParams& params, std::string& error);

}  // namespace explorer_planner
