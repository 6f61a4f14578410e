#include "explorer_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace explorer_sim
{
using explorer_core::Pose2D;

namespace
{
int64_t periodNs(double rate_hz) { return rate_hz > 0.0 ? static_cast<int64_t>(std::llround(1e9 / rate_hz)) : 0; }

DiffDriveLimits limitsOf(const SimulatorParams& p)
{
  return DiffDriveLimits{p.max_linear_velocity, p.max_angular_velocity, p.max_linear_acceleration,
                         p.max_angular_acceleration};
}

LaserConfig laserOf(const SimulatorParams& p)
{
  return LaserConfig{p.laser_beams, p.laserFov(), p.laser_range_min, p.laser_range_max, p.laser_noise_stddev,
                     p.laser_no_return_as_range_max};
}

OdometryNoise odomNoiseOf(const SimulatorParams& p)
{
  return OdometryNoise{p.odom_linear_noise, p.odom_angular_noise, p.odom_linear_scale_error, p.odom_yaw_drift};
}

const SimulatorParams& checked(const SimulatorParams& p)
{
  const std::string why = p.validate();
  if (!why.empty())
    throw std::invalid_argument("explorer_sim: " + why);
  return p;
}
}  // namespace

bool Simulator::Schedule::due(int64_t now_ns)
{
  if (period_ns == 0)
    return true;
  if (now_ns < next_ns)
    return false;
  next_ns += period_ns;
  if (next_ns <= now_ns)  // fell behind (period shorter than a step): do not burst
    next_ns = now_ns + period_ns;
  return true;
}

Simulator::Simulator(const SimulatorParams& params, World world)
  : params_(checked(params))
  , world_(std::move(world))
  , robot_(limitsOf(params))
  , laser_(laserOf(params), static_cast<uint32_t>(params.seed))
  , odom_(odomNoiseOf(params), static_cast<uint32_t>(params.seed) * 2654435761u + 1u)
  , step_ns_(periodNs(params.physics_rate))
  , timeout_ns_(static_cast<int64_t>(std::llround(params.cmd_vel_timeout * 1e9)))
  , command_time_ns_(-timeout_ns_ - 1)
{
  // Outputs fall on the step grid: the first one after one period.
  auto schedule = [&](double rate) {
    Schedule s;
    s.period_ns = periodNs(rate);
    // A period that is a whole number of steps within rounding snaps to it.
    if (s.period_ns > 0)
    {
      const int64_t steps = std::max<int64_t>(1, std::llround(static_cast<double>(s.period_ns) / step_ns_));
      if (std::abs(steps * step_ns_ - s.period_ns) <= step_ns_ / 1000)
        s.period_ns = steps * step_ns_;
    }
    s.next_ns = s.period_ns;
    return s;
  };
  scan_schedule_ = schedule(params.scan_rate);
  odom_schedule_ = schedule(params.odom_rate);
  clock_schedule_ = schedule(params.clock_rate);
  reset();
}

Pose2D Simulator::odomOrigin(const Pose2D& truth) const
{
  return params_.odom_origin == "world" ? truth : Pose2D{};
}

void Simulator::reset()
{
  const Pose2D start{params_.start_x, params_.start_y, explorer_core::normalizeAngle(params_.start_yaw)};
  robot_.setPose(start);
  robot_.stop();
  odom_.reset(start, odomOrigin(start));
  v_cmd_ = w_cmd_ = 0.0;
  command_time_ns_ = time_ns_ - timeout_ns_ - 1;
  first_motion_ns_ = -1;
  contacts_ = 0;
  in_contact_ = false;
}

bool Simulator::setCommand(double v, double w)
{
  if (!std::isfinite(v) || !std::isfinite(w))
    return false;
  v_cmd_ = v;
  w_cmd_ = w;
  command_time_ns_ = time_ns_;
  if (first_motion_ns_ < 0 && (std::abs(v) > 1e-3 || std::abs(w) > 1e-3))
    first_motion_ns_ = time_ns_;
  return true;
}

bool Simulator::setPose(const Pose2D& pose, bool reset_state, std::string& why)
{
  if (!explorer_core::isFinite(pose))
  {
    why = "pose is not finite";
    return false;
  }
  const double c = world_.clearance(pose.x, pose.y, params_.robot_radius);
  if (c < params_.robot_radius)
  {
    why = "the robot (radius " + std::to_string(params_.robot_radius) + " m) would overlap an obstacle at (" +
          std::to_string(pose.x) + ", " + std::to_string(pose.y) + ")";
    return false;
  }
  const Pose2D p{pose.x, pose.y, explorer_core::normalizeAngle(pose.yaw)};
  robot_.setPose(p);
  robot_.stop();
  v_cmd_ = w_cmd_ = 0.0;
  in_contact_ = false;
  if (reset_state)
  {
    odom_.reset(p, odomOrigin(p));
    contacts_ = 0;
  }
  else
  {
    // Odometry does not see a teleport: it keeps its own pose, and its offset to the truth changes.
    odom_.reset(p, odom_.pose());
  }
  return true;
}

Pose2D Simulator::laserPose() const
{
  return compose(robot_.pose(), Pose2D{params_.laser_x, params_.laser_y, params_.laser_yaw});
}

StepOutputs Simulator::step()
{
  StepOutputs out;
  const double dt = step_ns_ * 1e-9;
  const bool timed_out = commandTimedOut();
  robot_.accelerate(timed_out ? 0.0 : v_cmd_, timed_out ? 0.0 : w_cmd_, dt);

  const Pose2D before = robot_.pose();
  const Pose2D after = robot_.predict(dt);
  const double r = params_.robot_radius;
  const double limit = r + params_.contact_release_distance;
  const double c_after = world_.clearance(after.x, after.y, limit);
  // A step into overlap is refused, unless it frees a robot that was placed overlapping.
  double c_before = -1.0;  // computed when needed: most steps are nowhere near an obstacle
  auto into = [&](double c) {
    if (c >= r)
      return false;
    if (c_before < 0.0)
      c_before = world_.clearance(before.x, before.y, limit);
    return c <= c_before;
  };
  bool blocked = false;
  if (after.x != before.x || after.y != before.y)
  {
    // A disc that moves farther than its radius in one step (fast robot, slow physics) could jump
    // a thin wall between two overlap-free poses. Poses at most a radius apart along the arc cover
    // the path: a wall that crosses it lies within a radius of one of them.
    const double travel = std::abs(robot_.linearVelocity()) * dt;
    const int n = static_cast<int>(std::min(std::ceil(travel / r), 10000.0));
    for (int k = 1; k < n && !blocked; ++k)
    {
      const Pose2D p = robot_.predict(dt * k / n);
      blocked = into(world_.clearance(p.x, p.y, limit));
    }
    blocked = blocked || into(c_after);
  }
  double c_now;
  if (blocked)
  {
    robot_.stop();
    if (!in_contact_)
    {
      in_contact_ = true;
      ++contacts_;
      out.contact = true;
    }
    c_now = 0.0;
  }
  else
  {
    robot_.setPose(after);
    if (odomFrozen())
      odom_.reset(after, odom_.pose());  // the pose stays; afterwards it integrates on from here
    else
      odom_.update(before, after);
    c_now = c_after;
  }
  if (in_contact_ && !blocked && c_now >= limit)
    in_contact_ = false;

  time_ns_ += step_ns_;
  out.odom = odom_schedule_.due(time_ns_);
  out.clock = clock_schedule_.due(time_ns_);
  out.scan = scan_schedule_.due(time_ns_);
  // Injected faults: the sensor's messages are not due while it is silent.
  const auto silent = [this](double start, double duration) {
    return start >= 0.0 && time() >= start && time() < start + duration;
  };
  out.scan = out.scan && !silent(params_.lidar_outage_start, params_.lidar_outage_duration);
  out.odom = out.odom && !silent(params_.odom_outage_start, params_.odom_outage_duration);
  if (out.scan)
  {
    scan_pose_ = laserPose();
    if (!deferred_scans_)
      laser_.scan(world_, scan_pose_, ranges_);
  }
  return out;
}

}  // namespace explorer_sim
