// Global planner: RRT* (Karaman & Frazzoli 2011) over forward-only Dubins curves (Dubins 1957) on an
// occupancy grid, with OMPL, plus our own Dubins-aware post-processing. No ROS here.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"
#include "explorer_planner/map_snapshot.h"
#include "explorer_planner/planner_params.h"

namespace explorer_planner
{
/// Outcome of a query; the values are explorer_msgs/PlanPath's status codes.
enum class PlanStatus : uint8_t
{
  kSuccess = 0,
  kStartInvalid = 1,   ///< start outside the map, on an obstacle, in forbidden unknown, or not finite
  kGoalInvalid = 2,    ///< goal outside the map, too close to an obstacle, in forbidden unknown, or not finite
  kNoSolution = 3,     ///< nothing reached the goal within the budget (path = best partial one, if any)
  kNoMap = 4,
  kInvalidRequest = 5  ///< bad request values (e.g. a NaN time budget)
};
const char* toString(PlanStatus status);

/// One query. Poses in the map's frame [m, rad].
struct PlanRequest
{
  explorer_core::Pose2D start;
  explorer_core::Pose2D goal;
  bool use_goal_heading{true};  ///< false: the goal heading is free and the path's approach heading is kept
  double time_budget{0.0};      ///< [s]; <= 0: params.time_budget
  int max_iterations{0};        ///< <= 0: params.max_iterations
  double early_stop_ratio{-1};  ///< < 0: params.early_stop_ratio
  /// RNG seed of this query; < 0: params.seed. The same request with the same seed gives the same
  /// tree; a caller that retries a failed query passes another seed to get another tree.
  int seed{-1};
  /// Benchmark hooks: the post-processed length of the best tree path after these iteration counts
  /// and at these elapsed times [s] is reported in PlanResult::checkpoints (the budget must cover them).
  std::vector<int> iteration_checkpoints;
  std::vector<double> time_checkpoints;
  /// Benchmark hook: measure the time budget, the checkpoints and the reported times in the calling
  /// thread's CPU time instead of wall-clock time (figures that do not depend on the machine's load).
  bool cpu_time{false};
};

struct PlanStats
{
  unsigned iterations{0};
  unsigned tree_nodes{0};
  double planning_time{0.0};         ///< [s] total, post-processing included
  double first_solution_time{-1.0};  ///< [s] since the start of the query; -1 when none
  int first_solution_iteration{-1};  ///< RRT* iteration of the first path reaching the goal; -1 when none
  double cost{0.0};                  ///< RRT* path length [m] before post-processing
  double final_length{0.0};          ///< [m] after post-processing
  double lower_bound{0.0};           ///< Dubins distance start->goal ignoring obstacles [m]
};

struct Checkpoint
{
  bool is_time{false};
  double at{0.0};           ///< iterations or seconds
  bool solved{false};       ///< the tree reached the goal by then
  double raw_length{0.0};   ///< [m] best tree path
  double length{0.0};       ///< [m] after post-processing
};

struct PlanResult
{
  PlanStatus status{PlanStatus::kNoMap};
  std::string message;
  /// Poses at equal steps of at most min(params.path_spacing, half a cell) along each curve, heading = the curve's tangent; the first is the
  /// start, the last the goal (within goal_tolerance, exactly when reachable). Empty on failure except
  /// for kNoSolution with a partial path towards the goal.
  std::vector<explorer_core::Pose2D> path;
  bool partial{false};
  /// The goal was invalid and was moved to the nearest valid position within goal_search_radius
  /// (message says from where to where); the path ends there.
  bool goal_moved{false};
  /// [m] the clearance beyond robot_radius the path keeps: params.safety_margin, or
  /// params.narrow_safety_margin when only the second try found it.
  double safety_margin{0.0};
  /// Dubins waypoints after post-processing (consecutive ones joined by the shortest forward Dubins curve).
  std::vector<explorer_core::Pose2D> waypoints;
  /// RRT* tree edges (parent, child) for display.
  std::vector<std::pair<explorer_core::Pose2D, explorer_core::Pose2D>> tree;
  PlanStats stats;
  std::vector<Checkpoint> checkpoints;
};

/// Length [m] of the shortest forward Dubins curve from a to b with turning radius r.
double dubinsDistance(const explorer_core::Pose2D& a, const explorer_core::Pose2D& b, double r);
/// Shortest forward Dubins distance [m] from a to the position of b with any final heading
/// (minimum over 360 headings, so within 2*pi*r/360 of the exact value from above).
double dubinsDistanceToPoint(const explorer_core::Pose2D& a, double bx, double by, double r);
/// Poses every `spacing` [m] along the Dubins curve a->b, a included, b excluded; empty when the
/// poses are not finite or the curve would take more than 10^7 samples.
std::vector<explorer_core::Pose2D> sampleDubins(const explorer_core::Pose2D& a, const explorer_core::Pose2D& b,
                                                double r, double spacing);

/**
 * Routes OMPL's console output to `sink(level, text)` (level 0 debug, 1 info, 2 warn, 3 error),
 * process-wide. The RRT*-on-Dubins symmetry warning is dropped: the asymmetry is chosen (see docs).
 * With no sink set, OMPL prints warnings and errors only.
 */
void setOmplLogSink(std::function<void(int, const std::string&)> sink);

/**
 * Plans on the latest map given to setMap(). setMap() and plan() may be called from different
 * threads: a query holds the snapshot it started with. Queries are reproducible: the RNGs are
 * seeded from params.seed at each query.
 */
class DubinsPlanner
{
public:
  /// Throws std::invalid_argument when params do not validate.
  explicit DubinsPlanner(const PlannerParams& params);

  void setMap(const explorer_core::OccupancyGrid& grid);
  bool hasMap() const;
  std::shared_ptr<const MapSnapshot> map() const;
  const PlannerParams& params() const { return params_; }

  /// Plans keeping safety_margin; when no path does (NO_SOLUTION), once more keeping
  /// narrow_safety_margin (a door 0.5 m wide for a 0.354 m robot). A path longer than
  /// narrow_detour_ratio times the lower bound is planned again the narrow way too, and the narrow
  /// path wins when it is narrow_detour_ratio times shorter.
  PlanResult plan(const PlanRequest& request) const;

  /**
   * Index of the first pose of `path` at or after `from_index` that is invalid on the current map
   * (poses at most half a cell apart are tested between consecutive poses), or -1 when none is;
   * the start escape zone is centred on `robot`. -1 without a map. `safety_margin` >= 0: the
   * margin the path was planned with (PlanResult::safety_margin), else params.safety_margin.
   */
  int firstBlockedIndex(const std::vector<explorer_core::Pose2D>& path, const explorer_core::Pose2D& robot,
                        std::size_t from_index = 0, double safety_margin = -1.0) const;

private:
  PlanResult planWith(const PlanRequest& request, const PlannerParams& params) const;

  PlannerParams params_;
  explorer_core::OccupancyThresholds thresholds_;
  std::shared_ptr<const MapSnapshot> map_;
  mutable std::mutex map_mutex_;  ///< guards map_ (the pointer, not the snapshot: that is immutable)
};

}  // namespace explorer_planner
