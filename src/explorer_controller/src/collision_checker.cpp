#include "explorer_controller/collision_checker.h"

#include <algorithm>
#include <cmath>

#include "explorer_core/inflation.h"

namespace explorer_controller
{
namespace
{
// The map's cells do not jitter: a pose this much closer to one than the start approaches it.
constexpr double kApproachEpsilon = 1e-3;
}  // namespace

void CollisionChecker::setMap(const explorer_core::OccupancyGrid& map, int occupied_threshold)
{
  explorer_core::OccupancyThresholds th;
  th.occupied_min = occupied_threshold;
  th.free_max = std::min(th.free_max, occupied_threshold - 1);
  geometry_ = map.geometry;
  distance_ = explorer_core::distanceField(explorer_core::obstacleMask(map, th), map.geometry.resolution);
}

void CollisionChecker::clearMap()
{
  distance_.release();
  geometry_ = explorer_core::GridGeometry{};
}

double CollisionChecker::mapDistance(double x, double y) const
{
  if (distance_.empty() || !geometry_.containsWorld(x, y))
    return std::numeric_limits<double>::infinity();
  const explorer_core::Cell c = geometry_.worldToCell(x, y);
  // The field holds centre-to-centre distances; an occupied cell reaches half a cell closer.
  return std::max(0.0, distance_.at<float>(c.y, c.x) - 0.5 * geometry_.resolution);
}

ArcCheck CollisionChecker::check(const explorer_core::Pose2D& pose, double kappa, double length, double step,
                                 double radius, double robot_radius, const std::vector<Point2>& points, bool use_map,
                                 double approach_tolerance) const
{
  ArcCheck out;
  use_map = use_map && hasMap();
  // Only points the swept disc can reach matter: within length + radius of the robot.
  const double reach2 = (length + radius) * (length + radius);
  std::vector<Point2> near;
  std::vector<double> d0;  // squared distance at the start pose, less the approach tolerance
  near.reserve(64);
  double min_d = std::numeric_limits<double>::infinity();
  // The disc centre stays on the circle of curvature kappa (centre (0, 1/kappa)): a point at least
  // `radius` from that circle (or, straight ahead, from the x axis) can never be touched.
  const bool straight = std::fabs(kappa) < 1e-6;
  const double arc_r = straight ? 0.0 : 1.0 / std::fabs(kappa);
  const double arc_cy = straight ? 0.0 : 1.0 / kappa;
  for (const Point2& p : points)
  {
    const double d2 = p.x * p.x + p.y * p.y;
    if (!std::isfinite(d2))
      continue;
    min_d = std::min(min_d, d2);
    if (d2 > reach2)
      continue;
    const double off = straight ? std::fabs(p.y) : std::fabs(std::hypot(p.x, p.y - arc_cy) - arc_r);
    if (off >= radius)
      continue;
    near.push_back(p);
    const double d = std::sqrt(d2) - approach_tolerance;
    d0.push_back(d > 0.0 ? d * d : 0.0);
  }
  const double radius2 = radius * radius;
  out.clearance = std::sqrt(min_d) - robot_radius;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double map_d0 = use_map ? mapDistance(pose.x, pose.y) : std::numeric_limits<double>::infinity();
  if (use_map)
    out.clearance = std::min(out.clearance, map_d0 - robot_radius);

  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  out.arc.reserve(n + 1);
  out.arc.push_back(pose);
  for (int k = 1; k <= n; ++k)
  {
    const double sk = std::min(length, k * step);
    const explorer_core::Pose2D r = arcPose(kappa, sk);
    explorer_core::Pose2D w;
    w.x = pose.x + c * r.x - s * r.y;
    w.y = pose.y + s * r.x + c * r.y;
    w.yaw = explorer_core::normalizeAngle(pose.yaw + r.yaw);
    out.arc.push_back(w);
    bool hit = false;
    for (std::size_t i = 0; i < near.size() && !hit; ++i)
    {
      const double dx = near[i].x - r.x, dy = near[i].y - r.y;
      const double d2 = dx * dx + dy * dy;
      hit = d2 < radius2 && d2 < d0[i];
      if (hit)
        out.contact_point = near[i];
    }
    if (!hit && use_map)
    {
      const double d = mapDistance(w.x, w.y);
      hit = d < radius && d < map_d0 - kApproachEpsilon;
      if (hit)
      {
        out.contact_point = Point2{w.x, w.y};
        out.from_map = true;
      }
    }
    if (hit)
    {
      out.collision = true;
      out.contact_distance = sk;
      break;
    }
  }
  return out;
}

ClosingClearance closingClearance(double kappa, double length, double step, double robot_radius, double reach,
                                  const std::vector<Point2>& points)
{
  ClosingClearance out;
  const double within = length + robot_radius + reach;  // farther points are out of reach all along the arc
  std::vector<Point2> near;
  near.reserve(64);
  double now2 = std::numeric_limits<double>::infinity();
  for (const Point2& p : points)
  {
    const double d2 = p.x * p.x + p.y * p.y;
    if (!std::isfinite(d2) || p.x < 0.0)
      continue;  // a point behind the axle is left behind, not passed (the swept check still sees it)
    now2 = std::min(now2, d2);
    if (d2 <= within * within)
      near.push_back(p);
  }
  out.now = std::sqrt(now2) - robot_radius;
  if (near.empty())
    return out;
  const double reach_d = robot_radius + reach;
  double ahead2 = reach_d * reach_d;
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  for (int k = 1; k <= n; ++k)
  {
    const explorer_core::Pose2D r = arcPose(kappa, std::min(length, k * step));
    const double hx = std::cos(r.yaw), hy = std::sin(r.yaw);
    for (const Point2& p : near)
    {
      const double dx = p.x - r.x, dy = p.y - r.y;
      if (dx * hx + dy * hy <= 0.0)  // passed: beside or behind the pose
        ahead2 = std::min(ahead2, dx * dx + dy * dy);
    }
  }
  if (ahead2 < reach_d * reach_d)
    out.ahead = std::sqrt(ahead2) - robot_radius;
  return out;
}

}  // namespace explorer_controller
