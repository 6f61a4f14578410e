#include "explorer_controller/adaptive_pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "explorer_controller/regulation.h"

namespace explorer_controller
{
const char* toString(ControllerState s)
{
  switch (s)
  {
    case ControllerState::IDLE:
      return "IDLE";
    case ControllerState::TRACKING:
      return "TRACKING";
    case ControllerState::ROTATING:
      return "ROTATING";
    case ControllerState::FINAL_TURN:
      return "FINAL_TURN";
    case ControllerState::REACHED:
      return "REACHED";
    case ControllerState::BLOCKED:
      return "BLOCKED";
    case ControllerState::FAILED:
      return "FAILED";
  }
  return "?";
}

const char* toString(SpeedLimit s)
{
  switch (s)
  {
    case SpeedLimit::kNone:
      return "none";
    case SpeedLimit::kCruise:
      return "cruise";
    case SpeedLimit::kCurvature:
      return "curvature";
    case SpeedLimit::kProximity:
      return "proximity";
    case SpeedLimit::kHeading:
      return "heading";
    case SpeedLimit::kApproach:
      return "approach";
    case SpeedLimit::kBraking:
      return "braking";
    case SpeedLimit::kTurnRate:
      return "turn_rate";
    case SpeedLimit::kAcceleration:
      return "acceleration";
  }
  return "?";
}

AdaptivePurePursuit::AdaptivePurePursuit(const ControllerParams& params) : params_(params)
{
  const std::string why = params_.validate();
  if (!why.empty())
    throw std::invalid_argument("controller: " + why);
}

bool AdaptivePurePursuit::setPath(const std::vector<explorer_core::Pose2D>& path, const explorer_core::Pose2D& robot,
                                  std::string* why, bool recovery)
{
  if (!tracker_.setPath(path, robot, why))
  {
    clearPath();
    return false;
  }
  state_ = ControllerState::TRACKING;
  recovery_ = recovery;
  // A robot standing at the start of a path that leaves in another direction (an escape move
  // beside an obstacle, a tree rooted at another heading) turns in place to the path's heading
  // first: turning sweeps nothing, whereas pure pursuit would start on a tight arc.
  const explorer_core::Pose2D& first = path.front();
  start_yaw_ = first.yaw;
  align_start_ = path.size() > 1 && std::fabs(last_v_) < 0.05 &&
                 std::hypot(first.x - robot.x, first.y - robot.y) <= 2.0 * params_.xy_goal_tolerance &&
                 std::fabs(explorer_core::normalizeAngle(first.yaw - robot.yaw)) > params_.rotate_exit_threshold;
  return true;
}

void AdaptivePurePursuit::clearPath()
{
  tracker_.clear();
  align_start_ = false;
  recovery_ = false;
  state_ = ControllerState::IDLE;
  last_v_ = last_w_ = 0.0;
}

void AdaptivePurePursuit::setMap(const explorer_core::OccupancyGrid& map)
{
  checker_.setMap(map, params_.map_occupied_threshold);
}

ControlOutput AdaptivePurePursuit::stopWith(ControlOutput out, ControllerState state, const std::string& message)
{
  state_ = state;
  last_v_ = last_w_ = 0.0;
  out.linear = out.angular = 0.0;
  out.state = state;
  out.message = message;
  return out;
}

void AdaptivePurePursuit::turnInPlace(ControlOutput& out, double angle_error, double dt)
{
  const ControllerParams& p = params_;
  const double target = rotateCommand(angle_error, p.rotate_gain, p.min_rotate_velocity, p.max_rotate_velocity,
                                      p.max_angular_acceleration);
  // Linear speed goes to zero at once: a disc turning in place sweeps nothing new, whereas a
  // decelerating arc of arbitrary curvature would not have been checked.
  out.linear = 0.0;
  out.angular = rateLimit(target, last_w_, p.max_angular_acceleration, dt);
  out.curvature = 0.0;
  last_v_ = 0.0;
  last_w_ = out.angular;
}

ControlOutput AdaptivePurePursuit::compute(const explorer_core::Pose2D& robot, const std::vector<Point2>& scan_points,
                                           double dt)
{
  const ControllerParams& p = params_;
  ControlOutput out;
  out.state = state_;
  if (!std::isfinite(dt))
    dt = 0.05;
  dt = clampTo(dt, 1e-3, 0.2);

  if (state_ == ControllerState::IDLE || tracker_.empty())
    return stopWith(out, ControllerState::IDLE, "no path");
  if (!explorer_core::isFinite(robot) || std::abs(robot.x) > PathTracker::kMaxCoordinate ||
      std::abs(robot.y) > PathTracker::kMaxCoordinate)
  {
    // Transient: the state is kept, so tracking resumes with the next usable pose. A pose 1000 km
    // or more from the origin is a broken transform, and its squared distances overflow (a NaN
    // angular command, found by fuzz_path_tracker).
    last_v_ = last_w_ = 0.0;
    out.state = ControllerState::FAILED;
    char buf[200];
    std::snprintf(buf, sizeof(buf), "robot pose (%g, %g, %g) is not finite or more than 1000 km from the origin",
                  robot.x, robot.y, robot.yaw);
    out.message = buf;
    return out;
  }

  const PathProjection proj = tracker_.update(robot.x, robot.y, p.progress_search_distance);
  const double length = tracker_.length();
  const explorer_core::Pose2D& goal = tracker_.goal();
  const double gx = goal.x - robot.x, gy = goal.y - robot.y;
  const double goal_dist = std::hypot(gx, gy);
  const double along_left = length - proj.s;
  // Distance still to go: along the path, or once the projection is at the end, along the final
  // direction (negative when past the goal).
  double remaining = along_left;
  if (along_left < 1e-6)
    remaining = gx * tracker_.finalDirection().x + gy * tracker_.finalDirection().y;
  out.progress = length > 0.0 ? clampTo(proj.s / length, 0.0, 1.0) : 1.0;
  out.cross_track_error = proj.cross_track;
  out.distance_to_goal = std::max(0.0, remaining);

  if (state_ == ControllerState::REACHED)
    return stopWith(out, ControllerState::REACHED, "goal reached");
  if (state_ != ControllerState::FINAL_TURN && goal_dist <= p.xy_goal_tolerance &&
      along_left <= p.xy_goal_tolerance + 1e-3)
  {
    if (!p.use_goal_yaw)
      return stopWith(out, ControllerState::REACHED, "goal reached");
    state_ = ControllerState::FINAL_TURN;
  }
  if (state_ == ControllerState::FINAL_TURN)
  {
    // Once begun, the final turn holds until the heading is within tolerance, whatever the position
    // does (it cannot drift much while turning in place): no flipping between turning and driving.
    const double err = explorer_core::normalizeAngle(goal.yaw - robot.yaw);
    if (std::fabs(err) <= p.yaw_goal_tolerance)
      return stopWith(out, ControllerState::REACHED, "goal reached");
    turnInPlace(out, err, dt);
    out.state = state_;
    return out;
  }

  if (align_start_)
  {
    // Aligned to the goal yaw tolerance: a move that starts askew may approach what it leaves.
    const double err = explorer_core::normalizeAngle(start_yaw_ - robot.yaw);
    if (std::fabs(err) > p.yaw_goal_tolerance)
    {
      state_ = ControllerState::ROTATING;
      turnInPlace(out, err, dt);
      out.state = state_;
      return out;
    }
    align_start_ = false;
    state_ = ControllerState::TRACKING;
  }

  // Lookahead point, in the path frame and in the robot frame.
  out.lookahead = adaptiveLookahead(last_v_, p.lookahead_time, p.min_lookahead, p.max_lookahead);
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  const auto carrotAt = [&](double lookahead, Point2& carrot) {
    carrot = remaining <= 0.0 ? Point2{goal.x, goal.y}  // past the goal (outside tolerance): head back to it
                              : tracker_.carrot(robot.x, robot.y, lookahead);
    const double dx = carrot.x - robot.x, dy = carrot.y - robot.y;
    return Point2{c * dx + s * dy, -s * dx + c * dy};
  };
  Point2 carrot;
  Point2 local = carrotAt(out.lookahead, carrot);
  double alpha = std::atan2(local.y, local.x);
  out.carrot = carrot;

  if (state_ == ControllerState::ROTATING && std::fabs(alpha) < p.rotate_exit_threshold)
    state_ = ControllerState::TRACKING;
  else if (state_ != ControllerState::ROTATING && std::fabs(alpha) > p.rotate_to_heading_threshold)
    state_ = ControllerState::ROTATING;
  if (state_ == ControllerState::ROTATING)
  {
    turnInPlace(out, alpha, dt);
    out.state = state_;
    return out;
  }

  // The commanded arc and its swept disc.
  double cruise = recovery_ ? std::min(p.recovery_velocity, p.desired_linear_velocity) : p.desired_linear_velocity;
  double margin = recovery_ ? p.recovery_collision_margin : p.collision_margin;
  double check_length = std::max(p.min_collision_distance, cruise * p.collision_horizon);
  // Beyond the goal the robot will not drive: a wall just behind the goal must not stop it.
  check_length = std::min(check_length, std::max(remaining, 0.0) + p.stop_distance + p.collision_step);
  const double needed = state_ == ControllerState::BLOCKED ? p.resume_distance : 0.0;
  double kappa = 0.0, free_distance = 0.0;
  ArcCheck arc;
  // The arc of curvature k with the current margin and length: its check, the distance free before
  // the stop, and whether it is blocked (no room to drive at the least regulated speed).
  const auto checkArc = [&](double k, ArcCheck& a, double& fd) {
    a = checker_.check(robot, k, check_length, p.collision_step, p.robot_radius + margin, p.robot_radius,
                       scan_points, p.use_map_collision, recovery_ ? p.recovery_approach_tolerance : 1e-3);
    fd = a.collision ? a.contact_distance - p.stop_distance : std::numeric_limits<double>::infinity();
    return a.collision && (fd <= needed || brakingSpeed(fd, p.max_linear_acceleration) < p.min_regulated_velocity);
  };
  const auto blockedArc = [&]() {
    kappa = curvatureToPoint(local.x, local.y);
    return checkArc(kappa, arc, free_distance);
  };
  bool blocked = blockedArc();
  // Pure pursuit cuts the path's corners by up to the lookahead; where that arc meets a door jamb,
  // a nearer carrot follows the path itself (which keeps the planner's margin) more closely.
  for (double lookahead = 0.5 * out.lookahead; blocked && remaining > 0.0; lookahead *= 0.5)
  {
    lookahead = std::max(lookahead, p.blocked_min_lookahead);
    if (lookahead >= out.lookahead)
      break;
    Point2 near_carrot;
    const Point2 near_local = carrotAt(lookahead, near_carrot);
    const double near_alpha = std::atan2(near_local.y, near_local.x);
    if (std::fabs(near_alpha) > p.rotate_to_heading_threshold)
    {
      // The path turns under the robot: a disc turning in place touches nothing.
      out.lookahead = lookahead;
      out.carrot = near_carrot;
      state_ = ControllerState::ROTATING;
      turnInPlace(out, near_alpha, dt);
      out.state = state_;
      return out;
    }
    local = near_local;
    out.lookahead = lookahead;
    out.carrot = near_carrot;
    blocked = blockedArc();
    if (lookahead <= p.blocked_min_lookahead)
      break;
  }
  if (blocked && !recovery_ && remaining > 0.0)
  {
    // Still blocked on the path itself, in a passage the planner could only pass with its narrow
    // margin (a 0.5 m door): creep along it at the recovery speed and margin, as an escape does.
    margin = p.recovery_collision_margin;
    cruise = std::min(p.recovery_velocity, p.desired_linear_velocity);
    check_length = std::min(std::max(p.min_collision_distance, cruise * p.collision_horizon),
                            std::max(remaining, 0.0) + p.stop_distance + p.collision_step);
    blocked = blockedArc();
  }
  const bool along_path =
      std::fabs(explorer_core::normalizeAngle(proj.tangent_yaw - robot.yaw)) < p.rotate_to_heading_threshold;
  if (blocked && remaining > 0.0 && along_path)
  {
    // Still blocked, along the path: in a door that leaves a few centimetres a side (0.5 m for the
    // 0.354 m Kobuki), the arc towards a carrot beyond a turn swings the disc into a jamb that a
    // straighter arc clears (doors_a: blocked in a 0.5 m door of a one-cell wall until the goals
    // beyond it were given up). The arc halved, then straight, at the creep speed and margin, each
    // checked as any arc; the path is taken up again once past the jamb.
    const double toward = kappa;
    for (const double k : {0.5 * toward, 0.0})
    {
      ArcCheck straighter;
      double fd = 0.0;
      if (!checkArc(k, straighter, fd))
      {
        kappa = k;
        arc = std::move(straighter);
        free_distance = fd;
        blocked = false;
        break;
      }
    }
  }
  out.curvature = kappa;
  out.clearance = arc.clearance;
  out.predicted_arc = std::move(arc.arc);
  if (blocked)
  {
    char buf[200];
    std::snprintf(buf, sizeof(buf), "obstacle %.2f m ahead on the commanded arc (curvature %.2f 1/m; %s (%.3f, %.3f))",
                  arc.contact_distance, kappa, arc.from_map ? "map cell near" : "scan point", arc.contact_point.x,
                  arc.contact_point.y);
    return stopWith(out, ControllerState::BLOCKED, buf);
  }
  state_ = ControllerState::TRACKING;

  // Regulated linear speed.
  const double heading_error = explorer_core::normalizeAngle(proj.tangent_yaw - robot.yaw);
  const ClosingClearance closing =
      closingClearance(kappa, arc.collision ? arc.contact_distance : check_length, p.collision_step, p.robot_radius,
                       p.obstacle_slowdown_clearance, scan_points);
  // The binding limit is kept for the status (why the robot is slow, not only that it is).
  SpeedLimit limit = SpeedLimit::kCruise;
  double scale = 1.0;
  const auto bound = [&](double s, SpeedLimit why) {
    if (s < scale)
    {
      scale = s;
      limit = why;
    }
  };
  bound(curvatureSpeedScale(kappa, p.regulated_min_radius), SpeedLimit::kCurvature);
  bound(proximitySpeedScale(closing.now, closing.ahead, p.obstacle_slowdown_clearance, p.obstacle_slowdown_approach),
        SpeedLimit::kProximity);
  bound(headingSpeedScale(heading_error, p.heading_slowdown_angle), SpeedLimit::kHeading);
  double v = std::max(cruise * scale, std::min(p.min_regulated_velocity, cruise));
  const double approach = approachSpeedLimit(std::max(remaining, 0.0), p.approach_distance, cruise,
                                             p.min_approach_velocity, p.max_linear_acceleration);
  if (approach < v)
  {
    v = approach;
    limit = SpeedLimit::kApproach;
  }
  if (arc.collision && brakingSpeed(free_distance, p.max_linear_acceleration) < v)
  {
    v = brakingSpeed(free_distance, p.max_linear_acceleration);
    limit = SpeedLimit::kBraking;
  }
  v = std::min(v, p.max_linear_velocity);
  const double wanted = v;
  v = std::max(0.0, rateLimit(v, last_v_, p.max_linear_acceleration, dt));
  if (v < wanted)
    limit = SpeedLimit::kAcceleration;

  // Angular velocity on the arc; the turn-rate limits lower the speed rather than leave the arc.
  double w = v * kappa;
  if (std::fabs(w) > p.max_angular_velocity)
  {
    w = std::copysign(p.max_angular_velocity, w);
    v = p.max_angular_velocity / std::fabs(kappa);
    limit = SpeedLimit::kTurnRate;
  }
  const double w_limited = rateLimit(w, last_w_, p.max_angular_acceleration, dt);
  if (w_limited != w)
  {
    if (w_limited * kappa > 0.0 && w_limited / kappa < v)
    {
      v = w_limited / kappa;
      limit = SpeedLimit::kTurnRate;
    }
    w = w_limited;
  }
  out.speed_limit = limit;
  last_v_ = v;
  last_w_ = w;
  out.linear = v;
  out.angular = w;
  out.state = state_;
  return out;
}

}  // namespace explorer_controller
