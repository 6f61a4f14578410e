#include "explorer/escape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace explorer
{
namespace
{
/// Clearance [m] at a world point; 0 outside the grid.
double clearanceAt(const cv::Mat& field, const explorer_core::GridGeometry& g, double x, double y)
{
  const explorer_core::Cell c = g.worldToCell(x, y);
  if (!g.contains(c))
    return 0.0;
  return field.at<float>(c.y, c.x);
}
}  // namespace

std::optional<EscapeMove> planEscape(const cv::Mat& distance_field, const explorer_core::GridGeometry& g,
                                     const explorer_core::Pose2D& robot, double robot_radius, double distance,
                                     double min_gain)
{
  if (distance_field.type() != CV_32F || distance_field.rows != g.height || distance_field.cols != g.width ||
      !explorer_core::isFinite(robot) || !(distance > 0.0))
    return std::nullopt;
  const double now = clearanceAt(distance_field, g, robot.x, robot.y);
  const double floor = std::min(now, robot_radius) - 1e-6;
  const double step = 0.5 * g.resolution;
  constexpr int kDirections = 16;
  // A forward move costs a turn: it must beat backing up by this much clearance.
  constexpr double kTurnPenalty = 0.03;
  std::optional<EscapeMove> best;
  double best_score = -1e9;
  for (int k = 0; k < kDirections; ++k)
  {
    const double dir = explorer_core::normalizeAngle(robot.yaw + M_PI + 2.0 * M_PI * k / kDirections);
    const double c = std::cos(dir), s = std::sin(dir);
    bool ok = true;
    for (double d = step; d <= distance + 1e-9 && ok; d += step)
      ok = clearanceAt(distance_field, g, robot.x + c * d, robot.y + s * d) >= floor;
    if (!ok)
      continue;
    const double gain = clearanceAt(distance_field, g, robot.x + c * distance, robot.y + s * distance) - now;
    const bool reverse = std::abs(explorer_core::normalizeAngle(dir - robot.yaw)) > M_PI / 2;
    // Backing straight needs no turn; any other direction needs one, forward or reverse.
    const bool straight_back = k == 0;
    const double score = gain - (straight_back ? 0.0 : kTurnPenalty);
    if (gain >= min_gain && score > best_score)
    {
      best_score = score;
      EscapeMove m;
      m.direction = dir;
      m.distance = distance;
      m.reverse = reverse;
      m.heading = reverse ? explorer_core::normalizeAngle(dir + M_PI) : dir;
      m.clearance_gain = gain;
      best = m;
    }
  }
  return best;
}

std::vector<explorer_core::Pose2D> escapePath(const explorer_core::Pose2D& robot, const EscapeMove& move,
                                              double spacing)
{
  std::vector<explorer_core::Pose2D> path;
  if (!(spacing > 0.0) || !(move.distance > 0.0))
    return path;
  const double c = std::cos(move.direction), s = std::sin(move.direction);
  const int n = static_cast<int>(std::ceil(move.distance / spacing));
  for (int i = 0; i <= n; ++i)
  {
    const double d = std::min(move.distance, i * spacing);
    path.push_back(explorer_core::Pose2D{robot.x + d * c, robot.y + d * s, move.direction});
  }
  return path;
}

std::vector<explorer_core::Pose2D> wayItCame(const std::vector<explorer_core::TimedPose>& samples,
                                             const std::vector<std::pair<double, double>>& excluded,
                                             const explorer_core::Pose2D& robot, std::size_t max_samples,
                                             double join)
{
  auto escaping = [&](double t) {
    return std::any_of(excluded.begin(), excluded.end(),
                       [t](const std::pair<double, double>& e) { return t >= e.first && t <= e.second; });
  };
  std::vector<explorer_core::Pose2D> trail;
  for (auto it = samples.rbegin(); it != samples.rend() && trail.size() < max_samples; ++it)
    if (!escaping(it->time))
      trail.push_back(it->pose);
  std::reverse(trail.begin(), trail.end());
  // The newest stretch of the trail within `join` of the robot, cut at its pose nearest the robot
  // (an older pass by the same place is another way, not the last one).
  auto dist = [&](std::size_t k) { return std::hypot(trail[k].x - robot.x, trail[k].y - robot.y); };
  std::size_t k = trail.size();
  while (k > 0 && !(dist(k - 1) <= join))
    --k;
  if (k == 0)
    return {};
  std::size_t nearest = k - 1;
  for (; k > 0 && dist(k - 1) <= join; --k)
    if (dist(k - 1) < dist(nearest))
      nearest = k - 1;
  trail.resize(nearest + 1);
  return trail;
}

std::vector<explorer_core::Pose2D> retracePath(const std::vector<explorer_core::Pose2D>& trajectory,
                                               const cv::Mat& distance_field, const explorer_core::GridGeometry& g,
                                               const explorer_core::Pose2D& robot, double clearance,
                                               double max_distance, double join, double min_gain,
                                               double min_distance)
{
  auto dist = [](const explorer_core::Pose2D& a, const explorer_core::Pose2D& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
  };
  if (distance_field.type() != CV_32F || distance_field.rows != g.height || distance_field.cols != g.width ||
      !explorer_core::isFinite(robot) || trajectory.empty() || !(dist(trajectory.back(), robot) <= join))
    return {};
  std::vector<explorer_core::Pose2D> path{robot};
  const double now = clearanceAt(distance_field, g, robot.x, robot.y);
  // Index in path of the pose with the most clearance among those that count (the robot's own
  // only without min_distance).
  std::size_t best = 0;
  double best_clearance = min_distance > 0.0 ? -std::numeric_limits<double>::infinity() : now, walked = 0.0;
  bool arrived = false;
  for (auto it = trajectory.rbegin(); it != trajectory.rend() && !arrived; ++it)
  {
    if (!explorer_core::isFinite(*it))
      break;
    const double step = dist(*it, path.back());
    if (step < 1e-3)
      continue;
    if (walked + step > max_distance)
      break;
    walked += step;
    path.push_back(*it);
    if (walked < min_distance)
      continue;
    const double c = clearanceAt(distance_field, g, it->x, it->y);
    if (c > best_clearance)
    {
      best_clearance = c;
      best = path.size() - 1;
    }
    arrived = c >= clearance;
  }
  if (!arrived && min_distance > 0.0)
  {
    if (path.size() < 2)
      return {};
    if (best > 0)
      path.resize(best + 1);  // else the way is shorter than min_distance: all of it
  }
  else if (!arrived)
  {
    if (best == 0 || best_clearance - now < min_gain)
      return {};
    path.resize(best + 1);
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    path[i].yaw = std::atan2(path[i + 1].y - path[i].y, path[i + 1].x - path[i].x);
  path.back().yaw = path[path.size() - 2].yaw;
  return path;
}

}  // namespace explorer
