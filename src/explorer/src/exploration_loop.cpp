#include "explorer/exploration_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace explorer
{
namespace
{
double distance(const explorer_core::Pose2D& a, const explorer_core::Pose2D& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}
}  // namespace

const char* toString(LoopState s)
{
  switch (s)
  {
    case LoopState::kWaiting:
      return "waiting";
    case LoopState::kSelecting:
      return "selecting";
    case LoopState::kPlanning:
      return "planning";
    case LoopState::kFollowing:
      return "following";
    case LoopState::kRecovering:
      return "recovering";
    case LoopState::kPaused:
      return "paused";
    case LoopState::kComplete:
      return "complete";
    case LoopState::kFailed:
      return "failed";
    case LoopState::kStopped:
      return "stopped";
  }
  return "unknown";
}

const char* toString(Outcome o)
{
  switch (o)
  {
    case Outcome::kRunning:
      return "running";
    case Outcome::kComplete:
      return "complete";
    case Outcome::kAllBlacklisted:
      return "all_blacklisted";
    case Outcome::kNoFrontiers:
      return "no_frontiers";
    case Outcome::kPlannerFailed:
      return "planner_failed";
    case Outcome::kBlocked:
      return "blocked";
    case Outcome::kNoProgress:
      return "no_progress";
    case Outcome::kStalled:
      return "stalled";
    case Outcome::kCutOff:
      return "cut_off";
    case Outcome::kMaxTime:
      return "max_time";
    case Outcome::kStopped:
      return "stopped";
  }
  return "unknown";
}

bool LoopParams::validate(std::string* why) const
{
  std::ostringstream s;
  if (!(blacklist_radius > 0.0))
    s << "blacklist_radius " << blacklist_radius << " must be > 0";
  else if (!(blacklist_duration >= 0.0))
    s << "blacklist_duration " << blacklist_duration << " must be >= 0 (0 = for ever)";
  else if (!(progress_timeout > 0.0))
    s << "progress_timeout " << progress_timeout << " must be > 0";
  else if (!(min_progress > 0.0))
    s << "min_progress " << min_progress << " must be > 0";
  else if (!(frontier_match_radius > 0.0))
    s << "frontier_match_radius " << frontier_match_radius << " must be > 0";
  else if (!(switch_margin >= 0.0))
    s << "switch_margin " << switch_margin << " must be >= 0";
  else if (!(switch_fraction >= 0.0 && switch_fraction < 1.0))
    s << "switch_fraction " << switch_fraction << " must be in [0, 1)";
  else if (!(min_switch_interval >= 0.0))
    s << "min_switch_interval " << min_switch_interval << " must be >= 0";
  else if (!(max_time >= 0.0))
    s << "max_time " << max_time << " must be >= 0 (0 = no limit)";
  else if (max_consecutive_failures < 1)
    s << "max_consecutive_failures " << max_consecutive_failures << " must be >= 1";
  else if (!(exhausted_radius >= 0.0))
    s << "exhausted_radius " << exhausted_radius << " must be >= 0 (0: off)";
  else if (blacklist_retries < 0)
    s << "blacklist_retries " << blacklist_retries << " must be >= 0";
  else if (unreachable_retries < 0)
    s << "unreachable_retries " << unreachable_retries << " must be >= 0";
  else if (!(cut_off_share >= 0.0 && cut_off_share < 1.0))
    s << "cut_off_share " << cut_off_share << " must be in [0, 1) (0: off)";
  else if (cut_off_retries < 0 || cut_off_retries > 10)
    s << "cut_off_retries " << cut_off_retries << " must be in [0, 10] (each goes twice as far back as the one before)";
  else if (!(min_gain_area > 0.0))
    s << "min_gain_area " << min_gain_area << " must be > 0";
  else if (!(stall_timeout >= 0.0))
    s << "stall_timeout " << stall_timeout << " must be >= 0 (0: off)";
  else if (max_stalls < 1)
    s << "max_stalls " << max_stalls << " must be >= 1";
  else if (!(switch_back_block >= 0.0))
    s << "switch_back_block " << switch_back_block << " must be >= 0";
  else if (!(reached_radius > 0.0))
    s << "reached_radius " << reached_radius << " must be > 0";
  else if (!(min_frontier_gain >= 0.0))
    s << "min_frontier_gain " << min_frontier_gain << " must be >= 0 (0: off)";
  if (why)
    *why = s.str();
  return s.str().empty();
}

ExplorationLoop::ExplorationLoop(const LoopParams& params) : params_(params) {}

void ExplorationLoop::pause()
{
  if (state_ == LoopState::kPaused || state_ == LoopState::kComplete || state_ == LoopState::kFailed ||
      state_ == LoopState::kStopped)
    return;
  state_before_pause_ = state_;
  state_ = LoopState::kPaused;
}

void ExplorationLoop::resume()
{
  if (state_ != LoopState::kPaused)
    return;
  // The goal was cancelled while paused: select again with fresh frontiers. Time spent paused is
  // no stall.
  state_ = LoopState::kSelecting;
  goal_.reset();
  last_progress_at_ = last_any_progress_at_ = -1.0;
}

void ExplorationLoop::stop()
{
  if (state_ == LoopState::kComplete || state_ == LoopState::kFailed || state_ == LoopState::kStopped)
    return;
  state_ = LoopState::kStopped;
  outcome_ = Outcome::kStopped;
  goal_.reset();
}

void ExplorationLoop::restart()
{
  const LoopParams p = params_;
  *this = ExplorationLoop(p);
}

std::size_t ExplorationLoop::activeBlacklist(double now) const
{
  std::size_t n = 0;
  for (const auto& b : blacklist_)
    n += b.until > now;
  return n;
}

void ExplorationLoop::finish(LoopState s, Outcome o, LoopCommand& cmd)
{
  if (goal_)
    cmd.cancel_goal = true;
  goal_.reset();
  state_ = s;
  outcome_ = o;
  cmd.finished = true;
}

bool ExplorationLoop::frontierStillThere(const LoopInputs& in) const
{
  for (const auto& v : in.all_frontiers)
    if (distance(v, *goal_) <= params_.frontier_match_radius)
      return true;
  for (const auto& f : *in.frontiers)
    if (distance(f.viewpoint, *goal_) <= params_.frontier_match_radius)
      return true;
  return false;
}

bool ExplorationLoop::samePlace(const explorer_core::Pose2D& a, const explorer_core::Pose2D& b) const
{
  // Within reached_radius: one visit serves both. Farther, a wall may stand between them: two
  // viewpoints with the planner's margin on either side of a 0.1 m divider are 0.65 m apart at
  // least, and the closest approach to one (through the wall) says nothing about the other.
  return distance(a, b) <= params_.reached_radius;
}

bool ExplorationLoop::exhausted(const explorer_core::Pose2D& viewpoint) const
{
  for (const auto& r : reached_)
    if (distance(r, viewpoint) <= params_.exhausted_radius)
      return true;
  return false;
}

bool ExplorationLoop::blacklisted(const explorer_core::Pose2D& viewpoint, double now) const
{
  for (const auto& b : blacklist_)
    if (b.until > now && distance(b.where, viewpoint) <= params_.blacklist_radius)
      return true;
  return false;
}

const FrontierGoal* ExplorationLoop::bestEligible(const std::vector<FrontierGoal>& frontiers, double now) const
{
  for (const auto& f : frontiers)  // ranked best first
    if (!unproductive(f) && !exhausted(f.viewpoint) && !blacklisted(f.viewpoint, now))
      return &f;
  return nullptr;
}

void ExplorationLoop::rememberBestDistance()
{
  if (!goal_)
    return;
  for (auto& v : visited_)
    if (samePlace(v.where, *goal_))
    {
      v.best_distance = std::min(v.best_distance, best_distance_);
      return;
    }
  constexpr std::size_t kKept = 16;  // recent goals are enough to tell a shuttle
  if (visited_.size() >= kKept)
    visited_.erase(visited_.begin());
  visited_.push_back(Visited{*goal_, best_distance_});
}

LoopCommand ExplorationLoop::selectGoal(const LoopInputs& in, LoopCommand cmd)
{
  state_ = LoopState::kSelecting;
  if (!in.frontiers)
    return cmd;  // wait for the first frontiers
  exhausted_frontiers_ = 0;
  unproductive_frontiers_ = 0;
  std::size_t excluded_here = 0;
  for (const auto& f : *in.frontiers)
  {
    if (unproductive(f))
      ++unproductive_frontiers_;  // nothing (much) to see from there: not a reason to go on
    else if (exhausted(f.viewpoint))
      ++exhausted_frontiers_;  // seen from there already: neither a goal nor a reason not to complete
    else if (blacklisted(f.viewpoint, in.now))
      ++excluded_here;
  }
  const FrontierGoal* best = bestEligible(*in.frontiers, in.now);
  if (best == nullptr)
  {
    // Frontiers that failed recently and are still there: not complete. Blacklisted places that
    // have been explored since (no frontier left there) do not count, nor exhausted ones.
    Outcome o = Outcome::kComplete;
    constexpr double kFreshFrontiersWait = 3.0;  // [s] for the frontier node to republish
    // The robot drove here from where it could reach far more: the map closed the way it came.
    // (With no area known yet the most is -1, and no area >= 0 is below a share of it.)
    const bool cut_off = params_.cut_off_share > 0.0 && in.reachable_area >= 0.0 &&
                         in.reachable_area < params_.cut_off_share * max_reachable_area_;
    if (in.unreachable_frontiers > 0)
    {
      // Unreachable from here, now: a fresh look first, then an escape move (out of the door
      // whose dilation closed around the robot), then a fresh look again. Blacklisted frontiers
      // beside them do not spare the move: a robot boxed into a nook after a blocked goal sees
      // all the others unreachable and the failed one blacklisted (willow_2010: all_blacklisted
      // at 0.49 of the floor with 45 unreachable and 1 blacklisted, no escape tried).
      if (unreachable_wait_until_ < 0.0 || in.now < unreachable_wait_until_)
      {
        if (unreachable_wait_until_ < 0.0)
          unreachable_wait_until_ = in.now + kFreshFrontiersWait;
        return cmd;
      }
      // Cut off, the moves go on after unreachable_retries, each twice as far back the way the
      // robot came as the one before: out through the neck the map closed behind it.
      const int allowed = params_.unreachable_retries + (cut_off ? params_.cut_off_retries : 0);
      if (unreachable_escapes_ < allowed)
      {
        ++unreachable_escapes_;
        cmd.escape = true;
        cmd.escape_for_unreachable = true;
        cmd.cut_off = cut_off;
        const int beyond = unreachable_escapes_ - params_.unreachable_retries;
        cmd.escape_back = beyond > 0 ? std::ldexp(1.0, beyond) : 1.0;
        unreachable_wait_until_ = in.now + kFreshFrontiersWait;
        // The move is the loop's own decision, away from where the robot stood: the next goal is a
        // fresh approach with the whole timeout. Otherwise the time of the waits and the move counts
        // against it, and a goal taken up again must get closer than before the robot backed off
        // (doors_a seed 3: two goals given up as no_progress 11 s after the move).
        last_progress_at_ = -1.0;
        visited_.clear();
        return cmd;
      }
    }
    if (excluded_here + in.blacklisted_frontiers > 0)
    {
      if (in.now < retry_wait_until_)
        return cmd;
      if (blacklist_clears_ < params_.blacklist_retries)
      {
        ++blacklist_clears_;
        blacklist_.clear();
        // A deliberate retry is a fresh attempt: the closest approach of the earlier ones is
        // forgotten, or a robot that comes back from across the building could never make
        // progress towards a place it once stood near (coarse_rooms, seed 2: all_blacklisted).
        visited_.clear();
        cmd.clear_blacklist_all = true;
        retry_wait_until_ = in.now + kFreshFrontiersWait;
        return cmd;
      }
      o = Outcome::kAllBlacklisted;
    }
    else if (cut_off && in.unreachable_frontiers > 0)
    {
      // Not complete: the frontiers are out of reach of a pocket that the robot drove into.
      finish(LoopState::kFailed, Outcome::kCutOff, cmd);
      return cmd;
    }
    else if (!ever_had_frontiers_)
    {
      // A map that knows (almost) nothing around the robot is no verdict: a lidar that is still
      // spinning up, or whose first scans are all below range_min, gives one. Wait for a map that
      // knows something; a robot whose scans never see anything (one started inside an obstacle)
      // ends with no_frontiers after the wait.
      if (in.known_area >= 0.0 && in.known_area < kEmptyMapArea && started_at_ >= 0.0 &&
          in.now - started_at_ < kEmptyMapWait)
        return cmd;
      o = Outcome::kNoFrontiers;
    }
    finish(LoopState::kComplete, o, cmd);
    return cmd;
  }
  ever_had_frontiers_ = true;
  keeping_goal_ = false;
  unreachable_escapes_ = 0;
  unreachable_wait_until_ = -1.0;
  goal_ = best->viewpoint;
  goal_cost_ = best->cost;
  best_distance_ = in.pose ? goalDistance(in) : std::numeric_limits<double>::infinity();
  // A place chosen before keeps the closest approach it had: coming back to it is no progress
  // until the robot gets closer than it ever was.
  for (const auto& v : visited_)
    if (samePlace(v.where, *goal_))
      best_distance_ = std::min(best_distance_, v.best_distance);
  // The clocks start with the first goal (and again after a pause).
  if (last_progress_at_ < 0.0)
    last_progress_at_ = in.now;
  if (last_any_progress_at_ < 0.0)
    last_any_progress_at_ = in.now;
  ++goals_sent_;
  state_ = LoopState::kPlanning;
  cmd.send_goal = goal_;
  return cmd;
}

LoopCommand ExplorationLoop::failGoal(const LoopInputs& in, Outcome why, LoopCommand cmd, bool select)
{
  last_failure_ = why;
  ++failures_;
  ++consecutive_failures_;
  rememberBestDistance();
  const double until =
      params_.blacklist_duration > 0.0 ? in.now + params_.blacklist_duration : std::numeric_limits<double>::infinity();
  blacklist_.push_back(Blacklisted{*goal_, until});
  cmd.blacklist.push_back(*goal_);
  cmd.cancel_goal = true;
  goal_.reset();
  // A failure is a decision: the next goal gets the whole timeout (the failed place is blacklisted,
  // so this cannot be spent on it again).
  last_progress_at_ = in.now;
  if (consecutive_failures_ >= static_cast<unsigned>(params_.max_consecutive_failures))
  {
    finish(LoopState::kFailed, why, cmd);
    return cmd;
  }
  if (!select)
  {
    state_ = LoopState::kSelecting;
    return cmd;
  }
  cmd.why = std::string("the last goal was given up: ") + toString(why);
  return selectGoal(in, cmd);
}

double ExplorationLoop::goalDistance(const LoopInputs& in) const
{
  // The path distance of the goal's frontier when the frontier node knows it: driving round a
  // wall towards a goal is progress although the straight-line distance grows.
  // Without it (a frontier node that does not say), straight; when the goal's frontier is not
  // in this message at all, no approach is measured (the two lengths are not compared).
  // The nearest frontier is the goal's: two viewpoints at the mouths of two slots on either side of
  // a divider are 0.8 m apart, and 18 m by path (the office).
  if (in.frontiers)
  {
    const FrontierGoal* goal_frontier = nullptr;
    double nearest = params_.frontier_match_radius;
    for (const auto& f : *in.frontiers)
    {
      const double d = distance(f.viewpoint, *goal_);
      if (d <= nearest)
      {
        nearest = d;
        goal_frontier = &f;
      }
    }
    if (!goal_frontier)
      return std::numeric_limits<double>::infinity();
    return goal_frontier->path_distance >= 0.0 ? goal_frontier->path_distance : distance(*in.pose, *goal_);
  }
  return distance(*in.pose, *goal_);
}

bool ExplorationLoop::progressed(const LoopInputs& in)
{
  bool gained = false;
  if (in.known_area >= 0.0)
  {
    if (progress_area_ < 0.0 || in.known_area > progress_area_ + params_.min_gain_area)
    {
      gained = progress_area_ >= 0.0;
      progress_area_ = in.known_area;
      // The map grew: a shuttle between places it knows already has ended, and a place chosen
      // again now is a fresh approach. Otherwise the robot that comes back from across the
      // building to a frontier it once stood near makes no progress until it is closer than it
      // ever was, and a return longer than progress_timeout is driven (coarse_rooms: 10 m at
      // 0.3 m/s) gives up a good goal just before it arrives.
      if (gained)
        visited_.clear();
    }
    else if (in.known_area < progress_area_)
      progress_area_ = in.known_area;  // a smaller map (reset, new origin): measure from there
  }
  if (goal_ && in.pose)
  {
    const double d = goalDistance(in);
    if (d < best_distance_ - params_.min_progress)
    {
      best_distance_ = d;
      gained = true;
    }
  }
  return gained;
}

LoopCommand ExplorationLoop::step(const LoopInputs& in)
{
  LoopCommand cmd;
  if (state_ == LoopState::kComplete || state_ == LoopState::kFailed || state_ == LoopState::kStopped ||
      state_ == LoopState::kPaused)
    return cmd;
  if (started_at_ < 0.0 && in.map_ready && in.pose)
    started_at_ = in.now;
  max_reachable_area_ = std::max(max_reachable_area_, in.reachable_area);
  if (timeUp(in.now))
  {
    finish(LoopState::kStopped, Outcome::kMaxTime, cmd);
    return cmd;
  }
  if (!in.map_ready || !in.pose)
  {
    // Keep a goal that is being driven to; tf or the map may just be late.
    if (!goal_)
      state_ = LoopState::kWaiting;
    return cmd;
  }

  if (!goal_)
    return selectGoal(in, cmd);

  switch (in.goal_status)
  {
    case GoalStatus::kSucceeded:
    {
      consecutive_failures_ = 0;
      last_progress_at_ = in.now;
      cmd.clear_blacklist_near = goal_;
      const auto reached = *goal_;
      const double off = in.pose ? distance(*in.pose, reached) : std::numeric_limits<double>::infinity();
      // Exhausted means the robot really stood there: a success that arrives with the robot
      // elsewhere (a stale status) is no visit.
      if (params_.exhausted_radius > 0.0 && off <= params_.reached_radius)
        reached_.push_back(*in.pose);
      blacklist_.erase(std::remove_if(blacklist_.begin(), blacklist_.end(),
                                      [&](const Blacklisted& b) {
                                        return distance(b.where, reached) <= params_.blacklist_radius;
                                      }),
                       blacklist_.end());
      rememberBestDistance();
      goal_.reset();
      cmd.why = "the last goal was reached";
      return selectGoal(in, cmd);
    }
    case GoalStatus::kPlanFailed:
      return failGoal(in, Outcome::kPlannerFailed);
    case GoalStatus::kBlocked:
      return failGoal(in, Outcome::kBlocked);
    case GoalStatus::kActive:
      state_ = LoopState::kFollowing;
      break;
    case GoalStatus::kNone:
      break;
  }

  // Progress is what exploration gains; re-selecting a place is none.
  if (progressed(in))
  {
    last_progress_at_ = in.now;
    last_any_progress_at_ = in.now;
    stalls_in_row_ = 0;
  }
  else if (params_.stall_timeout > 0.0 && last_any_progress_at_ >= 0.0 &&
           in.now - last_any_progress_at_ > params_.stall_timeout)
  {
    ++stalls_;
    ++stalls_in_row_;
    last_any_progress_at_ = in.now;
    if (stalls_in_row_ > params_.max_stalls)
    {
      last_failure_ = Outcome::kStalled;
      finish(LoopState::kFailed, Outcome::kStalled, cmd);
      return cmd;
    }
    // Give the goal up and ask for an escape move; the next goal is chosen at the next step,
    // once the wrapper has carried the move out (two drivers must never command at once).
    LoopCommand recover;
    recover.escape = true;
    return failGoal(in, Outcome::kStalled, recover, false);
  }
  else if (in.now - last_progress_at_ > params_.progress_timeout)
  {
    return failGoal(in, Outcome::kNoProgress);
  }

  if (in.frontiers)
  {
    const auto& fs = *in.frontiers;
    const bool still_there = frontierStillThere(in);
    if (!still_there && in.goal_status == GoalStatus::kActive && in.unreachable_frontiers > 0 &&
        bestEligible(fs, in.now) == nullptr)
    {
      // Gone from the frontier node's reach while the planner follows a path to it, with nothing
      // else to take and frontiers unreachable from here: the goal is kept. The wavefront keeps no
      // slack; the planner does (its keep_margin_slack), and a door whose jambs are mapped a cell
      // thicker as the robot comes up to it closes to the wavefront while the planner still drives
      // through it. Cancelling there and looking again from the door ended doors_a seed 3
      // `complete` at 0.81 of the floor, the rooms beyond the door "unreachable". The planner
      // fails the goal if it cannot be reached, and the next look is from the far side of the door.
      cmd.kept_goal = !keeping_goal_;
      keeping_goal_ = true;
      return cmd;
    }
    keeping_goal_ = false;
    if (!still_there)
    {
      // The frontier was explored (or moved): a new goal, no blame.
      consecutive_failures_ = 0;
      rememberBestDistance();
      goal_.reset();
      cmd.cancel_goal = true;
      cmd.why = "the last goal's frontier was explored or moved";
      return selectGoal(in, cmd);
    }
    for (const auto& f : fs)
      if (distance(f.viewpoint, *goal_) <= params_.frontier_match_radius)
      {
        goal_cost_ = f.cost;
        break;
      }
    // A voluntary switch: only to a frontier the loop would take itself, clearly better, not the
    // current goal again, and not one it switched away from recently.
    const FrontierGoal* best = bestEligible(fs, in.now);
    const bool switched_from_recently =
        best && std::any_of(switched_from_.begin(), switched_from_.end(), [&](const SwitchedFrom& w) {
          return w.until > in.now && distance(w.where, best->viewpoint) <= params_.frontier_match_radius;
        });
    const double margin = std::max(params_.switch_margin, params_.switch_fraction * std::abs(goal_cost_));
    if (best && !switched_from_recently && best->cost + margin < goal_cost_ &&
        distance(best->viewpoint, *goal_) > params_.frontier_match_radius &&
        in.now - last_switch_at_ >= params_.min_switch_interval)
    {
      last_switch_at_ = in.now;
      ++switches_;
      switched_from_.erase(std::remove_if(switched_from_.begin(), switched_from_.end(),
                                          [&](const SwitchedFrom& w) { return w.until <= in.now; }),
                           switched_from_.end());
      switched_from_.push_back(SwitchedFrom{*goal_, in.now + params_.switch_back_block});
      rememberBestDistance();
      // Replaced, not cancelled: the robot keeps driving until the new path is there.
      std::ostringstream why;
      why.precision(2);
      why << std::fixed << "a frontier of cost " << best->cost << " against the last goal's " << goal_cost_;
      cmd.why = why.str();
      goal_.reset();
      return selectGoal(in, cmd);
    }
  }
  return cmd;
}

}  // namespace explorer
