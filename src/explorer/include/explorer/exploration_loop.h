// The exploration loop as a ROS-free state machine: select a frontier, drive to it, watch progress,
// blacklist what fails, finish when nothing reachable is left (frontier-based exploration,
// Yamauchi 1997; goals and costs come from explorer_frontiers, paths from explorer_planner).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explorer_core/types.h"

namespace explorer
{
/// Loop states; the values are those of explorer_msgs/ExplorationStatus.
enum class LoopState : uint8_t
{
  kWaiting = 0,    ///< for the map and the robot pose
  kSelecting = 1,  ///< asking for the best frontier
  kPlanning = 2,   ///< goal sent, no path being followed yet
  kFollowing = 3,
  kRecovering = 4,
  kPaused = 5,
  kComplete = 6,
  kFailed = 7,
  kStopped = 8
};

/// Typed outcomes (never only log text).
enum class Outcome
{
  kRunning,
  kComplete,        ///< no reachable frontier left
  kAllBlacklisted,  ///< frontiers remain, but every one of them failed recently
  kNoFrontiers,     ///< no frontier was ever found (after a 10 s wait while the map knew < 0.5 m2)
  kPlannerFailed,   ///< the last goal could not be planned
  kBlocked,         ///< the last goal was blocked on the way
  kNoProgress,      ///< the last goal saw no progress within the timeout
  kStalled,         ///< frontiers remain, but nothing was gained (area, approach) through max_stalls recoveries
  /// frontiers remain, unreachable from a pocket that the robot drove into but the map has closed
  /// round it (LoopParams::cut_off_share), through cut_off_retries longer ways back
  kCutOff,
  kMaxTime,
  kStopped
};

const char* toString(LoopState s);
const char* toString(Outcome o);

/// A frontier as the loop sees it: where to go and how good it is (lower cost is better).
struct FrontierGoal
{
  explorer_core::Pose2D viewpoint;  ///< map frame
  double cost{0.0};
  /// [m^2] unknown area the sensor would see from the viewpoint (the frontier node's ray-cast
  /// information gain); < 0: not known (always worth a visit).
  double gain_area{-1.0};
  /// [m] grid path length from the robot (the frontier node's wavefront); < 0: not known. The
  /// approach to the goal is measured with it: a path round a wall first leads away from the goal.
  double path_distance{-1.0};
};

/// What the navigation (planner + controller) says about the current goal.
enum class GoalStatus
{
  kNone,       ///< no goal sent
  kActive,     ///< planning or driving
  kSucceeded,
  kPlanFailed,  ///< no path (goal invalid, no solution)
  kBlocked,     ///< stopped by an obstacle, or aborted on the way
};

struct LoopParams
{
  double blacklist_radius{0.6};        ///< [m] around a failed goal
  double blacklist_duration{180.0};    ///< [s]; 0 = for ever
  /// [s] without progress -> give up on the goal. Progress is what exploration gains: min_gain_area
  /// of newly known area, or an approach by min_progress to the goal beyond the closest the robot
  /// ever came to it (so re-selecting the same place, or alternating between two, is no progress).
  double progress_timeout{25.0};
  double min_progress{0.25};           ///< [m]
  double min_gain_area{0.5};           ///< [m^2] of newly known area that counts as progress
  /// [s] Loop-level stall: no progress at all (no gain, no approach) for this long while frontiers
  /// remain, whatever the goals did meanwhile -> a recovery (the goal is blacklisted, an escape
  /// move is asked for, another frontier is taken); after max_stalls of them in a row the
  /// exploration ends as stalled. 0: off.
  double stall_timeout{60.0};
  int max_stalls{3};
  /// [s] a goal given up for a better one is not switched back to voluntarily for this long (two
  /// frontiers whose costs cross as the robot turns must not make it shuttle between them).
  double switch_back_block{60.0};
  double frontier_match_radius{1.0};   ///< [m]: the current goal's frontier still exists if one lies this close
  double switch_margin{1.0};           ///< cost units a new frontier must beat the current one by
  /// ... and at least this share of the current goal's cost (its magnitude): a goal 10 m away is
  /// not given up for one 9 m away in another direction, which the robot would then have to come
  /// back from. The larger of the two margins applies.
  double switch_fraction{0.25};
  double min_switch_interval{5.0};     ///< [s] between voluntary goal switches
  double max_time{0.0};                ///< [s] of exploration; 0 = no limit
  int max_consecutive_failures{12};    ///< then end with the last failure's outcome
  /// [m] A frontier whose viewpoint lies this close to a goal the robot already reached is
  /// exhausted: the robot stood there and the sensor saw what it can from there (a slot behind a
  /// desk seen at a grazing angle stays a frontier for ever). It is never selected again, and does
  /// not keep the exploration from completing. 0: off.
  double exhausted_radius{0.5};
  /// [m] a goal counts as reached (and its frontier as exhausted) only when the robot stands
  /// within this of it as the success arrives; a success status that arrives late, with the robot
  /// elsewhere, is not a visit. Two goals this close are also one place for the memory of the
  /// closest approach (progress).
  double reached_radius{0.5};
  /// When only blacklisted frontiers are left, the blacklist is cleared (here and in the frontier
  /// node) and they are tried again, at most this many times in an exploration; then the
  /// exploration ends as all_blacklisted. A goal that failed once (a sensor hiccup, an unlucky
  /// plan) does not end an exploration with half the building unknown.
  int blacklist_retries{2};
  /// No frontier selectable and some unreachable (LoopInputs::unreachable_frontiers), blacklisted
  /// ones beside them or not: this many escape moves, each followed by a fresh look, before the
  /// exploration is complete (or the blacklist is retried); counted again after each goal the loop
  /// could send. 0: no escape move.
  int unreachable_retries{1};
  /// The robot is cut off when the area it can reach from where it stands (the frontier node's
  /// wavefront, LoopInputs::reachable_area) is less than this share of the most it could reach
  /// during the exploration: it drove here from there, so the map has closed a way that the robot
  /// passed (a door's dilation, a shadow at a neck). Unreachable frontiers are then no verdict:
  /// after the unreachable_retries moves come cut_off_retries more, each going twice as far back
  /// the way the robot came (2, 4, 8, ... m), and if it is still cut off after them the run ends
  /// as cut_off, never complete (willow_2010 on 47a371a: complete at 0.43 of the floor, boxed
  /// in a nook with 29 frontiers unreachable). 0: off.
  double cut_off_share{0.5};
  int cut_off_retries{4};
  /// [m^2] a frontier whose viewpoint would show less unknown area than this is not worth a visit:
  /// neither a goal nor a reason not to complete (the slot behind a chair leg, a sliver at a wall).
  /// "Complete" means no frontier is left from which the robot could still see more. 0: off.
  double min_frontier_gain{0.5};

  bool validate(std::string* why) const;
};

/// Calls `get(key, field)` for every LoopParams field (key = field name, config/explorer.yaml): the
/// one key list of the nodelet's rosparam reader and the config test's YAML reader.
template <class Get>
void forEachParam(LoopParams& p, Get&& get)
{
  get("blacklist_radius", p.blacklist_radius);
  get("blacklist_duration", p.blacklist_duration);
  get("progress_timeout", p.progress_timeout);
  get("min_progress", p.min_progress);
  get("frontier_match_radius", p.frontier_match_radius);
  get("switch_margin", p.switch_margin);
  get("switch_fraction", p.switch_fraction);
  get("min_switch_interval", p.min_switch_interval);
  get("max_time", p.max_time);
  get("max_consecutive_failures", p.max_consecutive_failures);
  get("exhausted_radius", p.exhausted_radius);
  get("blacklist_retries", p.blacklist_retries);
  get("unreachable_retries", p.unreachable_retries);
  get("cut_off_share", p.cut_off_share);
  get("cut_off_retries", p.cut_off_retries);
  get("min_gain_area", p.min_gain_area);
  get("stall_timeout", p.stall_timeout);
  get("max_stalls", p.max_stalls);
  get("switch_back_block", p.switch_back_block);
  get("reached_radius", p.reached_radius);
  get("min_frontier_gain", p.min_frontier_gain);
}

/// Everything the loop looks at in one step.
struct LoopInputs
{
  double now{0.0};  ///< [s]
  bool map_ready{false};
  std::optional<explorer_core::Pose2D> pose;  ///< robot in the map frame
  /// Ranked frontiers (best first), reachable and not blacklisted; nullopt when none arrived yet.
  std::optional<std::vector<FrontierGoal>> frontiers;
  /// Frontiers left out of `frontiers` because they are blacklisted (by the frontier node),
  /// reachable from here or not: when nothing else is left, the run ends as all_blacklisted.
  std::size_t blacklisted_frontiers{0};
  /// Frontiers worth a visit that the frontier node calls unreachable (not blacklisted). When
  /// nothing selectable is left they do not end the exploration at once: the reachability of a
  /// robot standing in a door, where the dilated map closes, is no verdict. The loop waits for
  /// fresh frontiers and asks for an escape move (unreachable_retries) before it calls it complete
  /// or retries the blacklisted ones.
  std::size_t unreachable_frontiers{0};
  /// Viewpoints of every frontier of the same message, reachable or not, blacklisted or not: the
  /// goal's frontier still exists while one lies near it, even when the frontier node calls it
  /// unreachable for a moment (a door closing and opening again as the map is refined). Empty: the
  /// ranked frontiers are used.
  std::vector<explorer_core::Pose2D> all_frontiers;
  GoalStatus goal_status{GoalStatus::kNone};
  /// [m^2] known area of the map (free + occupied); < 0: not measured (no area-based progress).
  double known_area{-1.0};
  /// [m^2] area the robot can reach from where it stands (the frontier node's wavefront, of the
  /// same message as `frontiers`); < 0: not known (never cut off).
  double reachable_area{-1.0};
};

/// What the loop asks its wrapper to do after a step.
struct LoopCommand
{
  std::optional<explorer_core::Pose2D> send_goal;  ///< replaces any current goal
  /// Why send_goal replaces the previous goal, for the log ("the last goal was reached", ...);
  /// empty for the first goal and after a pause or an escape move.
  std::string why;
  bool cancel_goal{false};
  /// Goals to exclude from selection (viewpoint, radius and duration from the params).
  std::vector<explorer_core::Pose2D> blacklist;
  /// Succeeded near here: blacklisted goals within blacklist_radius may be tried again.
  std::optional<explorer_core::Pose2D> clear_blacklist_near;
  /// Only blacklisted frontiers are left: clear the whole blacklist and try them again.
  bool clear_blacklist_all{false};
  /// The loop stalled: an escape move (out of a tight spot) before the next goal, which the loop
  /// selects at its next step.
  bool escape{false};
  /// The escape is for frontiers unreachable from where the robot stands (no goal failed).
  bool escape_for_unreachable{false};
  /// [m] with escape_for_unreachable: how far back the way the robot came the move should end, at
  /// least (1 m, then 2, 4, 8, ... m while the robot is cut off).
  double escape_back{0.0};
  /// With escape_for_unreachable: the robot is cut off from where it came (LoopParams::cut_off_share).
  bool cut_off{false};
  /// The goal's frontier left the frontier node's reach while the planner follows a path to it,
  /// nothing else is selectable and some frontiers are unreachable: the goal is kept, the planner
  /// judges whether it can be reached. Set at the first step of such a stretch only (for the log).
  bool kept_goal{false};
  bool finished{false};  ///< the loop reached kComplete, kFailed or kStopped in this step
};

class ExplorationLoop
{
public:
  /// A map that knows less than this [m^2] before any frontier was found is no verdict (a lidar
  /// spinning up, a robot inside an obstacle): the loop waits kEmptyMapWait [s] since the start
  /// for one that knows more before it ends with no_frontiers.
  static constexpr double kEmptyMapArea = 0.5;
  static constexpr double kEmptyMapWait = 10.0;

  explicit ExplorationLoop(const LoopParams& params);

  /// One step of the state machine; call it on every new input (a few Hz is plenty).
  LoopCommand step(const LoopInputs& in);

  void pause();
  void resume();
  void stop();
  /// Starts over (after stop or completion); the blacklist record is cleared.
  void restart();

  LoopState state() const { return state_; }
  Outcome outcome() const { return outcome_; }
  /// Why the most recent goal was given up (kRunning when none was).
  Outcome lastFailure() const { return last_failure_; }
  std::optional<explorer_core::Pose2D> goal() const { return goal_; }
  unsigned failures() const { return failures_; }
  unsigned goalsSent() const { return goals_sent_; }
  unsigned switches() const { return switches_; }
  /// Stall recoveries so far.
  unsigned stalls() const { return stalls_; }
  /// True once the exploration has run for max_time (the next step() ends it as max_time).
  bool timeUp(double now) const
  {
    return params_.max_time > 0.0 && started_at_ >= 0.0 && now - started_at_ >= params_.max_time;
  }
  /// Frontiers left out of the last selection because their viewpoint was already reached.
  std::size_t exhaustedFrontiers() const { return exhausted_frontiers_; }
  /// Frontiers left out of the last selection because they would show less than min_frontier_gain.
  std::size_t unproductiveFrontiers() const { return unproductive_frontiers_; }
  /// Blacklist entries the loop made that have not expired at `now`.
  std::size_t activeBlacklist(double now) const;
  /// [m^2] the most the robot could reach during the exploration (LoopInputs::reachable_area).
  double maxReachableArea() const { return max_reachable_area_; }

private:
  struct Blacklisted
  {
    explorer_core::Pose2D where;
    double until;
  };

  struct Visited
  {
    explorer_core::Pose2D where;
    double best_distance;  ///< the closest the robot came to it [m]
  };
  struct SwitchedFrom
  {
    explorer_core::Pose2D where;
    double until;
  };

  LoopCommand selectGoal(const LoopInputs& in, LoopCommand cmd);
  /// Blacklists the goal; then selects the next one, unless `select` is false.
  LoopCommand failGoal(const LoopInputs& in, Outcome why, LoopCommand cmd = LoopCommand(), bool select = true);
  bool frontierStillThere(const LoopInputs& in) const;
  /// Two goals that count as one place for the closest-approach memory (visited_).
  bool samePlace(const explorer_core::Pose2D& a, const explorer_core::Pose2D& b) const;
  bool exhausted(const explorer_core::Pose2D& viewpoint) const;
  bool blacklisted(const explorer_core::Pose2D& viewpoint, double now) const;
  bool unproductive(const FrontierGoal& f) const
  {
    return params_.min_frontier_gain > 0.0 && f.gain_area >= 0.0 && f.gain_area < params_.min_frontier_gain;
  }
  /// The best frontier the loop itself would take (not exhausted, not blacklisted), or null.
  const FrontierGoal* bestEligible(const std::vector<FrontierGoal>& frontiers, double now) const;
  /// Progress towards the goal or in known area since the last step; updates the records.
  /// [m] from the robot to the goal: the goal frontier's path distance, else straight.
  double goalDistance(const LoopInputs& in) const;
  bool progressed(const LoopInputs& in);
  void rememberBestDistance();
  void finish(LoopState s, Outcome o, LoopCommand& cmd);

  LoopParams params_;
  LoopState state_{LoopState::kWaiting};
  LoopState state_before_pause_{LoopState::kWaiting};
  Outcome outcome_{Outcome::kRunning};
  Outcome last_failure_{Outcome::kRunning};
  std::optional<explorer_core::Pose2D> goal_;
  double goal_cost_{0.0};
  double best_distance_{0.0};
  double last_progress_at_{-1.0};  ///< goal watchdog: last gain or approach (not reset by a switch)
  double last_any_progress_at_{-1.0};  ///< stall detector: idem, reset by nothing but progress
  double progress_area_{-1.0};     ///< known area at the last area progress [m^2]
  unsigned stalls_{0};
  int stalls_in_row_{0};
  std::vector<Visited> visited_;   ///< recent goals and the closest approach to each
  std::vector<SwitchedFrom> switched_from_;
  double last_switch_at_{-1e9};
  double started_at_{-1.0};
  unsigned failures_{0};
  unsigned consecutive_failures_{0};
  unsigned goals_sent_{0};
  unsigned switches_{0};
  bool ever_had_frontiers_{false};
  std::vector<Blacklisted> blacklist_;
  std::vector<explorer_core::Pose2D> reached_;  ///< goals reached (succeeded)
  std::size_t exhausted_frontiers_{0};
  std::size_t unproductive_frontiers_{0};
  int blacklist_clears_{0};
  int unreachable_escapes_{0};  ///< escape moves since the last goal, for unreachable frontiers
  double max_reachable_area_{-1.0};  ///< [m^2] the most LoopInputs::reachable_area has been
  bool keeping_goal_{false};  ///< the goal is kept although its frontier left the frontier node's reach
  double unreachable_wait_until_{-1.0};  ///< only unreachable frontiers: fresh ones awaited until then
  double retry_wait_until_{-1.0};  ///< after a clear: fresh frontiers are awaited until then
};

}  // namespace explorer
