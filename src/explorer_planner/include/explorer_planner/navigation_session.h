// One navigation goal at a time, from "go there" to a typed outcome: plan, hand the path to the
// controller, replan when the map blocks it, wait out a controller on stale sensors, succeed on
// REACHED. The planner nodelet's state machine, without ROS: the nodelet feeds it events and
// carries out the actions it returns; planning itself runs elsewhere (a worker thread), so a
// query is a job whose result comes back later and is dropped when it belongs to an older goal.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explorer_core/types.h"
#include "explorer_planner/dubins_planner.h"

namespace explorer_planner
{
/// How a goal ended; the values are explorer_msgs/NavigationResult's codes.
enum class NavCode : uint8_t
{
  kSucceeded = 0,
  kGoalInvalid = 1,       ///< the goal is in an obstacle, off the map or not finite
  kStartInvalid = 2,      ///< the robot stands where no path can start (too close to an obstacle)
  kNoSolution = 3,        ///< no path within the planner's budget (after the replans allowed)
  kBlocked = 4,           ///< the controller stopped before an obstacle on the path
  kControllerFailed = 5,  ///< the controller stood still on bad input longer than its patience
  kPreempted = 6,         ///< replaced by a newer goal
  kCanceled = 7,          ///< cancelled by the client (or the node shutting down)
  kNoMap = 8,
};
const char* toString(NavCode code);
/// The navigation code for a failed plan.
NavCode navCodeOf(PlanStatus status);

/// The controller's state as far as a navigation goal is concerned.
enum class TrackState
{
  kIdle,
  kTracking,  ///< driving, rotating, final turn
  kReached,
  kBlocked,
  kFailed,
};

struct NavParams
{
  int max_replan_failures{3};       ///< consecutive failed replans before the goal is aborted
  double controller_patience{10.0}; ///< [s] of FAILED (stale sensors) before the goal is aborted
  bool use_goal_heading{true};      ///< plan to the goal's heading (RViz goals) or to its position only
};

/// What the nodelet must do after an event. Several fields may be set at once.
struct NavActions
{
  /// Start this planning job (the previous one's result will be dropped if it comes back).
  std::optional<PlanRequest> plan;
  uint64_t plan_job{0};
  /// Hand this path to the controller (empty: stop). Its id is path_id; the controller's statuses
  /// about it must be given back with that id.
  std::optional<std::vector<explorer_core::Pose2D>> publish_path;
  uint64_t path_id{0};
  /// The goal ended, with this code and text (the goal's id is `goal_id`).
  std::optional<NavCode> finished;
  uint64_t goal_id{0};
  std::string message;
};

class NavigationSession
{
public:
  explicit NavigationSession(const NavParams& params = NavParams()) : params_(params) {}

  /**
   * A new goal (id chosen by the caller, e.g. a counter). A goal in progress is preempted
   * (finished with kPreempted) *without* stopping the robot: the controller keeps its path until
   * the new one is planned. `seed` is the planner's RNG seed of the query.
   */
  NavActions start(uint64_t goal_id, const explorer_core::Pose2D& goal, const explorer_core::Pose2D& robot, int seed);
  /// The client gave the goal up (or a goal could not even be read): stop and finish with `code`.
  NavActions cancel(NavCode code, const std::string& why);
  /// A planning job came back.
  NavActions planDone(uint64_t job, const PlanResult& result);
  /**
   * The map changed; `blocked_index` is the first pose of the current path the new map blocks
   * (-1: none). A blocked path is replanned from `robot`; after a failed replan (the robot stood
   * still) every new map gets another try.
   */
  NavActions mapChanged(int blocked_index, const explorer_core::Pose2D& robot, int seed);
  /// A controller status about path `path_id` at time `now` [s]; statuses of other paths are ignored.
  NavActions controllerStatus(uint64_t path_id, TrackState state, double now, const std::string& message);

  bool active() const { return active_; }
  bool planning() const { return job_in_flight_; }
  uint64_t goalId() const { return goal_id_; }
  const explorer_core::Pose2D& goal() const { return goal_; }
  const std::vector<explorer_core::Pose2D>& path() const { return path_; }
  uint64_t pathId() const { return path_id_; }
  /// [m] the safety margin the current path was planned with (PlanResult::safety_margin): the
  /// map is checked against the path with that margin, or a path through a narrow door would be
  /// "blocked" by the very map it was planned on.
  double pathMargin() const { return path_margin_; }
  int replanFailures() const { return replan_failures_; }

private:
  NavActions requestPlan(NavActions a, const explorer_core::Pose2D& robot, int seed);
  NavActions finish(NavActions a, NavCode code, const std::string& message, bool stop);
  NavActions publish(NavActions a, std::vector<explorer_core::Pose2D> path);

  NavParams params_;
  bool active_{false};
  uint64_t goal_id_{0};
  explorer_core::Pose2D goal_;
  std::vector<explorer_core::Pose2D> path_;  ///< the path the controller was last given (for this goal)
  uint64_t path_id_{0};
  double path_margin_{-1.0};
  uint64_t next_job_{1};
  uint64_t job_{0};             ///< the job whose result is awaited
  bool job_in_flight_{false};
  bool replan_after_job_{false};  ///< the map blocked the path while a job ran
  explorer_core::Pose2D replan_from_;
  int replan_seed_{0};
  bool have_path_for_goal_{false};
  int replan_failures_{0};
  double failed_since_{-1.0};
};

}  // namespace explorer_planner
