#include "explorer_planner/navigation_session.h"

namespace explorer_planner
{
const char* toString(NavCode code)
{
  switch (code)
  {
    case NavCode::kSucceeded:
      return "SUCCEEDED";
    case NavCode::kGoalInvalid:
      return "GOAL_INVALID";
    case NavCode::kStartInvalid:
      return "START_INVALID";
    case NavCode::kNoSolution:
      return "NO_SOLUTION";
    case NavCode::kBlocked:
      return "BLOCKED";
    case NavCode::kControllerFailed:
      return "CONTROLLER_FAILED";
    case NavCode::kPreempted:
      return "PREEMPTED";
    case NavCode::kCanceled:
      return "CANCELED";
    case NavCode::kNoMap:
      return "NO_MAP";
  }
  return "unknown";
}

NavCode navCodeOf(PlanStatus status)
{
  switch (status)
  {
    case PlanStatus::kStartInvalid:
      return NavCode::kStartInvalid;
    case PlanStatus::kGoalInvalid:
    case PlanStatus::kInvalidRequest:
      return NavCode::kGoalInvalid;
    case PlanStatus::kNoMap:
      return NavCode::kNoMap;
    case PlanStatus::kSuccess:  // not a failure; callers only ask for failures
    case PlanStatus::kNoSolution:
      break;
  }
  return NavCode::kNoSolution;
}

NavActions NavigationSession::start(uint64_t goal_id, const explorer_core::Pose2D& goal,
                                    const explorer_core::Pose2D& robot, int seed)
{
  NavActions a;
  if (active_)
  {
    // Preempted without a stop: the controller keeps the old path until the new one is there.
    a.finished = NavCode::kPreempted;
    a.goal_id = goal_id_;
    a.message = "preempted by a new goal";
  }
  active_ = true;
  goal_id_ = goal_id;
  goal_ = goal;
  have_path_for_goal_ = false;
  replan_failures_ = 0;
  replan_after_job_ = false;
  failed_since_ = -1.0;
  return requestPlan(a, robot, seed);
}

NavActions NavigationSession::cancel(NavCode code, const std::string& why)
{
  if (!active_)
    return NavActions();
  return finish(NavActions(), code, why, true);
}

NavActions NavigationSession::requestPlan(NavActions a, const explorer_core::Pose2D& robot, int seed)
{
  PlanRequest req;
  req.start = robot;
  req.goal = goal_;
  req.use_goal_heading = params_.use_goal_heading;
  req.seed = seed;
  job_ = next_job_++;
  job_in_flight_ = true;
  replan_after_job_ = false;
  a.plan = req;
  a.plan_job = job_;
  return a;
}

NavActions NavigationSession::planDone(uint64_t job, const PlanResult& result)
{
  NavActions a;
  if (!active_ || !job_in_flight_ || job != job_)
    return a;  // an older goal's (or an older replan's) query: its result is of no use now
  job_in_flight_ = false;
  const bool replan = have_path_for_goal_;
  if (result.status == PlanStatus::kSuccess)
  {
    have_path_for_goal_ = true;
    replan_failures_ = 0;
    // A map that blocked the old path while this one was planned is checked against the new path
    // when the next map arrives; the new path was planned on a snapshot at least as recent.
    replan_after_job_ = false;
    path_margin_ = result.safety_margin;
    return publish(a, result.path);
  }
  const NavCode code = navCodeOf(result.status);
  const std::string& text = result.message;
  if (!replan)
    return finish(a, code, text, true);
  ++replan_failures_;
  if (replan_failures_ > params_.max_replan_failures)
    return finish(a, code, "replan " + std::to_string(replan_failures_) + " failed: " + text, true);
  a.message = "replan " + std::to_string(replan_failures_) + " of " + std::to_string(params_.max_replan_failures + 1) +
              " failed: " + text;
  if (replan_after_job_)
    return requestPlan(a, replan_from_, replan_seed_);
  // Stop in front of the obstacle; the next map that arrives gets another replan.
  return publish(a, {});
}

NavActions NavigationSession::mapChanged(int blocked_index, const explorer_core::Pose2D& robot, int seed)
{
  NavActions a;
  if (!active_)
    return a;
  const bool stopped = have_path_for_goal_ && path_.empty();
  if (blocked_index < 0 && !stopped)
    return a;
  if (job_in_flight_)
  {
    // One query at a time: replan once this one is back, if it fails.
    replan_after_job_ = true;
    replan_from_ = robot;
    replan_seed_ = seed;
    return a;
  }
  if (!have_path_for_goal_)
    return a;  // the goal's first query is not back yet (and would have been in flight)
  return requestPlan(a, robot, seed);
}

NavActions NavigationSession::controllerStatus(uint64_t path_id, TrackState state, double now,
                                               const std::string& message)
{
  NavActions a;
  // Only the statuses about this goal's current path count: while a new goal's first path is
  // being planned, the controller still reports on the previous goal's path (often REACHED).
  if (!active_ || !have_path_for_goal_ || path_id != path_id_ || path_.empty())
    return a;
  switch (state)
  {
    case TrackState::kReached:
      return finish(a, NavCode::kSucceeded, "goal reached", false);
    case TrackState::kBlocked:
      return finish(a, NavCode::kBlocked, "controller blocked: " + message, true);
    case TrackState::kFailed:
      if (failed_since_ < 0.0 || now < failed_since_)  // first FAILED, or the clock went back
      {
        failed_since_ = now;
        a.message = "controller stopped (" + message + "); waiting up to " +
                    std::to_string(params_.controller_patience) + " s";
      }
      if (now - failed_since_ >= params_.controller_patience)
        return finish(a, NavCode::kControllerFailed, "controller failed: " + message, true);
      return a;
    case TrackState::kIdle:
    case TrackState::kTracking:
      break;
  }
  failed_since_ = -1.0;
  return a;
}

NavActions NavigationSession::finish(NavActions a, NavCode code, const std::string& message, bool stop)
{
  a.finished = code;
  a.goal_id = goal_id_;
  a.message = message;
  active_ = false;
  job_in_flight_ = false;
  replan_after_job_ = false;
  if (stop)
    return publish(a, {});
  return a;
}

NavActions NavigationSession::publish(NavActions a, std::vector<explorer_core::Pose2D> path)
{
  path_ = std::move(path);
  path_id_ = path_id_ + 1;
  a.publish_path = path_;
  a.path_id = path_id_;
  return a;
}

}  // namespace explorer_planner
