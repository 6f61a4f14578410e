#include "scenarios.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "explorer_core/ray_casting.h"

namespace explorer_controller
{
namespace scenarios
{
std::vector<Pose2D> straightPath(double length, double spacing)
{
  std::vector<Pose2D> path;
  const int n = static_cast<int>(std::ceil(length / spacing));
  for (int i = 0; i <= n; ++i)
    path.push_back(Pose2D{std::min(length, i * spacing), 0.0, 0.0});
  return path;
}

std::vector<Pose2D> circlePath(double radius, double spacing)
{
  std::vector<Pose2D> path;
  const int n = static_cast<int>(std::ceil(2.0 * M_PI * radius / spacing));
  for (int i = 0; i <= n; ++i)
  {
    const double a = 2.0 * M_PI * i / n;
    path.push_back(Pose2D{radius * std::sin(a), radius * (1.0 - std::cos(a)), explorer_core::normalizeAngle(a)});
  }
  return path;
}

std::vector<Pose2D> sCurvePath(double length, double amplitude, double wavelength, double spacing)
{
  std::vector<Pose2D> path;
  const double k = 2.0 * M_PI / wavelength;
  // Step in x so that the arc-length spacing stays close to `spacing`.
  double x = 0.0;
  while (true)
  {
    const double slope = amplitude * k * std::cos(k * x);
    path.push_back(Pose2D{x, amplitude * std::sin(k * x), std::atan(slope)});
    if (x >= length)
      break;
    x = std::min(length, x + spacing / std::sqrt(1.0 + slope * slope));
  }
  return path;
}

std::vector<Pose2D> dubinsPath(const Pose2D& from, const Pose2D& to, double turning_radius, double spacing)
{
  namespace ob = ompl::base;
  auto space = std::make_shared<ob::DubinsStateSpace>(turning_radius, false);
  ob::ScopedState<ob::DubinsStateSpace> a(space), b(space), s(space);
  a->setXY(from.x, from.y);
  a->setYaw(from.yaw);
  b->setXY(to.x, to.y);
  b->setYaw(to.yaw);
  const double length = space->distance(a.get(), b.get());
  const int n = std::max(1, static_cast<int>(std::ceil(length / spacing)));
  std::vector<Pose2D> path;
  for (int i = 0; i <= n; ++i)
  {
    space->interpolate(a.get(), b.get(), static_cast<double>(i) / n, s.get());
    path.push_back(Pose2D{s->getX(), s->getY(), explorer_core::normalizeAngle(s->getYaw())});
  }
  return path;
}

double distanceToPolyline(const std::vector<Pose2D>& path, double x, double y)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const double ax = path[i].x, ay = path[i].y;
    const double dx = path[i + 1].x - ax, dy = path[i + 1].y - ay;
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    best = std::min(best, std::hypot(x - ax - t * dx, y - ay - t * dy));
  }
  if (path.size() == 1)
    best = std::hypot(x - path[0].x, y - path[0].y);
  return best;
}

std::vector<Point2> scanFromGrid(const explorer_core::OccupancyGrid& grid, const Pose2D& pose, int beams,
                                 double max_range)
{
  std::vector<Point2> points;
  explorer_core::OccupancyThresholds th;
  for (int i = 0; i < beams; ++i)
  {
    const double a = -M_PI + 2.0 * M_PI * i / beams;
    const explorer_core::RayHit hit = explorer_core::castRay(grid.geometry, pose.x, pose.y, pose.yaw + a, max_range,
                                                             [&](int cx, int cy) { return th.isOccupied(grid.at(cx, cy)); });
    if (hit.hit)
      points.push_back(Point2{hit.range * std::cos(a), hit.range * std::sin(a)});
  }
  return points;
}

namespace
{
double gridObstacleDistance(const explorer_core::OccupancyGrid& grid, double x, double y)
{
  // Brute force over nearby occupied cells (tests only): centre to the nearest cell border.
  const auto& g = grid.geometry;
  const explorer_core::Cell c = g.worldToCell(x, y);
  const int r = static_cast<int>(std::ceil(1.0 / g.resolution));
  double best = 1e9;
  explorer_core::OccupancyThresholds th;
  for (int cy = c.y - r; cy <= c.y + r; ++cy)
    for (int cx = c.x - r; cx <= c.x + r; ++cx)
    {
      if (!g.contains(cx, cy) || !th.isOccupied(grid.at(cx, cy)))
        continue;
      const double x0 = g.origin_x + cx * g.resolution, y0 = g.origin_y + cy * g.resolution;
      const double dx = std::max({x0 - x, 0.0, x - (x0 + g.resolution)});
      const double dy = std::max({y0 - y, 0.0, y - (y0 + g.resolution)});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}
}  // namespace

RunResult runClosedLoop(AdaptivePurePursuit& controller, const std::vector<Pose2D>& path, RunOptions options)
{
  RunResult result;
  Pose2D pose = options.start;
  std::string why;
  if (!controller.setPath(path, pose, &why))
    return result;
  if (options.grid && options.map_to_controller)
    controller.setMap(*options.grid);
  double sum2 = 0.0;
  int samples = 0;
  int last_sign = 0;
  const int substeps = 10;
  std::vector<std::pair<double, double>> queue(std::max(0, options.delay_cycles), {0.0, 0.0});
  double v_act = 0.0, w_act = 0.0;
  double t = 0.0;
  for (; t < options.max_time; t += options.dt)
  {
    if (options.on_cycle)
      options.on_cycle(t, options);
    std::vector<Point2> scan;
    if (options.grid)
      scan = scanFromGrid(*options.grid, pose);
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (const Point2& o : options.obstacles)
    {
      const double dx = o.x - pose.x, dy = o.y - pose.y;
      const double d = std::hypot(dx, dy);
      result.min_obstacle_distance = std::min(result.min_obstacle_distance, d);
      if (d < 8.0)
        scan.push_back(Point2{c * dx + s * dy, -s * dx + c * dy});
    }
    if (options.grid)
      result.min_obstacle_distance =
          std::min(result.min_obstacle_distance, gridObstacleDistance(*options.grid, pose.x, pose.y));

    const ControlOutput out = controller.compute(pose, scan, options.dt);
    result.states.push_back(out.state);
    result.ever_blocked = result.ever_blocked || out.state == ControllerState::BLOCKED;
    result.max_speed = std::max(result.max_speed, out.linear);
    const double e = distanceToPolyline(path, pose.x, pose.y);
    sum2 += e * e;
    ++samples;
    result.xtrack_max = std::max(result.xtrack_max, e);
    if (out.linear > 1e-3 && std::fabs(out.angular) > 0.05)
    {
      const int sign = out.angular > 0.0 ? 1 : -1;
      if (last_sign != 0 && sign != last_sign)
        ++result.turn_sign_changes;
      last_sign = sign;
    }
    // Done once REACHED and the robot has come to rest (the delayed commands have played out).
    if (out.state == ControllerState::REACHED && std::fabs(v_act) < 1e-3 && std::fabs(w_act) < 1e-3 &&
        std::all_of(queue.begin(), queue.end(), [](const auto& q) { return q.first == 0.0 && q.second == 0.0; }))
    {
      result.final_state = out.state;
      break;
    }
    result.final_state = out.state;
    // The command reaches the wheels delay_cycles later, then a first-order lag; unicycle integration.
    queue.emplace_back(out.linear, out.angular);
    const auto applied = queue.front();
    queue.erase(queue.begin());
    const double h = options.dt / substeps;
    for (int k = 0; k < substeps; ++k)
    {
      if (options.time_constant > 0.0)
      {
        const double a = 1.0 - std::exp(-h / options.time_constant);
        v_act += a * (applied.first - v_act);
        w_act += a * (applied.second - w_act);
      }
      else
      {
        v_act = applied.first;
        w_act = applied.second;
      }
      const double yaw_mid = pose.yaw + 0.5 * w_act * h;
      pose.x += v_act * h * std::cos(yaw_mid);
      pose.y += v_act * h * std::sin(yaw_mid);
      pose.yaw = explorer_core::normalizeAngle(pose.yaw + w_act * h);
    }
    result.trajectory.push_back(pose);
  }
  result.time = t;
  result.xtrack_rms = samples > 0 ? std::sqrt(sum2 / samples) : 0.0;
  const Pose2D& goal = path.back();
  const explorer_controller::Point2 dir = controller.tracker().finalDirection();
  result.overshoot = (pose.x - goal.x) * dir.x + (pose.y - goal.y) * dir.y;
  result.final_distance = std::hypot(pose.x - goal.x, pose.y - goal.y);
  result.final_yaw_error = explorer_core::normalizeAngle(goal.yaw - pose.yaw);
  return result;
}

}  // namespace scenarios
}  // namespace explorer_controller
