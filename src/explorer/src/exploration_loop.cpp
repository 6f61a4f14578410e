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
  // The goal was cancelled while paused: select again with fresh frontiers.
  state_ = LoopState::kSelecting;
  goal_.reset();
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

bool ExplorationLoop::frontierStillThere(const std::vector<FrontierGoal>& frontiers) const
{
  for (const auto& f : frontiers)
    if (distance(f.viewpoint, *goal_) <= params_.frontier_match_radius)
      return true;
  return false;
}

bool ExplorationLoop::exhausted(const explorer_core::Pose2D& viewpoint) const
{
  for (const auto& r : reached_)
    if (distance(r, viewpoint) <= params_.exhausted_radius)
      return true;
  return false;
}

LoopCommand ExplorationLoop::selectGoal(const LoopInputs& in, LoopCommand cmd)
{
  state_ = LoopState::kSelecting;
  if (!in.frontiers)
    return cmd;  // wait for the first frontiers
  const FrontierGoal* best = nullptr;
  std::size_t excluded_here = 0;
  exhausted_frontiers_ = 0;
  for (const auto& f : *in.frontiers)
  {
    if (exhausted(f.viewpoint))
    {
      ++exhausted_frontiers_;
      continue;  // seen from there already: neither a goal nor a reason not to complete
    }
    bool excluded = false;
    for (const auto& b : blacklist_)
      excluded = excluded || (b.until > in.now && distance(b.where, f.viewpoint) <= params_.blacklist_radius);
    if (!excluded)
    {
      best = &f;
      break;  // ranked best first
    }
    ++excluded_here;
  }
  if (best == nullptr)
  {
    // Frontiers that failed recently and are still there: not complete. Blacklisted places that
    // have been explored since (no frontier left there) do not count, nor exhausted ones.
    Outcome o = Outcome::kComplete;
    if (excluded_here + in.blacklisted_frontiers > 0)
    {
      constexpr double kFreshFrontiersWait = 3.0;  // [s] for the frontier node to republish
      if (in.now < retry_wait_until_)
        return cmd;
      if (blacklist_clears_ < params_.blacklist_retries)
      {
        ++blacklist_clears_;
        blacklist_.clear();
        cmd.clear_blacklist_all = true;
        retry_wait_until_ = in.now + kFreshFrontiersWait;
        return cmd;
      }
      o = Outcome::kAllBlacklisted;
    }
    else if (!ever_had_frontiers_)
      o = Outcome::kNoFrontiers;
    finish(LoopState::kComplete, o, cmd);
    return cmd;
  }
  ever_had_frontiers_ = true;
  goal_ = best->viewpoint;
  goal_cost_ = best->cost;
  goal_sent_at_ = in.now;
  best_distance_ = in.pose ? distance(*in.pose, *goal_) : std::numeric_limits<double>::infinity();
  best_distance_at_ = in.now;
  ++goals_sent_;
  state_ = LoopState::kPlanning;
  cmd.send_goal = goal_;
  return cmd;
}

LoopCommand ExplorationLoop::failGoal(const LoopInputs& in, Outcome why)
{
  LoopCommand cmd;
  last_failure_ = why;
  ++failures_;
  ++consecutive_failures_;
  const double until =
      params_.blacklist_duration > 0.0 ? in.now + params_.blacklist_duration : std::numeric_limits<double>::infinity();
  blacklist_.push_back(Blacklisted{*goal_, until});
  cmd.blacklist.push_back(*goal_);
  cmd.cancel_goal = true;
  goal_.reset();
  if (consecutive_failures_ >= static_cast<unsigned>(params_.max_consecutive_failures))
  {
    finish(LoopState::kFailed, why, cmd);
    return cmd;
  }
  return selectGoal(in, cmd);
}

LoopCommand ExplorationLoop::step(const LoopInputs& in)
{
  LoopCommand cmd;
  if (state_ == LoopState::kComplete || state_ == LoopState::kFailed || state_ == LoopState::kStopped ||
      state_ == LoopState::kPaused)
    return cmd;
  if (started_at_ < 0.0 && in.map_ready && in.pose)
    started_at_ = in.now;
  if (params_.max_time > 0.0 && started_at_ >= 0.0 && in.now - started_at_ >= params_.max_time)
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
      consecutive_failures_ = 0;
      cmd.clear_blacklist_near = goal_;
      if (params_.exhausted_radius > 0.0)
        reached_.push_back(*goal_);
      {
        const auto reached = *goal_;
        blacklist_.erase(std::remove_if(blacklist_.begin(), blacklist_.end(),
                                        [&](const Blacklisted& b) {
                                          return distance(b.where, reached) <= params_.blacklist_radius;
                                        }),
                         blacklist_.end());
      }
      goal_.reset();
      return selectGoal(in, cmd);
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

  // Progress: the robot's own approach to the goal.
  const double d = distance(*in.pose, *goal_);
  if (d < best_distance_ - params_.min_progress)
  {
    best_distance_ = d;
    best_distance_at_ = in.now;
  }
  else if (in.now - best_distance_at_ > params_.progress_timeout)
  {
    return failGoal(in, Outcome::kNoProgress);
  }

  if (in.frontiers)
  {
    const auto& fs = *in.frontiers;
    if (!frontierStillThere(fs))
    {
      // The frontier was explored (or moved): a new goal, no blame.
      consecutive_failures_ = 0;
      goal_.reset();
      cmd.cancel_goal = true;
      return selectGoal(in, cmd);
    }
    for (const auto& f : fs)
      if (distance(f.viewpoint, *goal_) <= params_.frontier_match_radius)
      {
        goal_cost_ = f.cost;
        break;
      }
    if (!fs.empty() && fs.front().cost + params_.switch_margin < goal_cost_ &&
        distance(fs.front().viewpoint, *goal_) > params_.frontier_match_radius &&
        in.now - last_switch_at_ >= params_.min_switch_interval)
    {
      last_switch_at_ = in.now;
      ++switches_;
      goal_.reset();
      cmd.cancel_goal = true;
      return selectGoal(in, cmd);
    }
  }
  return cmd;
}

}  // namespace explorer
