#include "explorer_controller/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace explorer_controller
{
namespace
{
constexpr double kMergeDistance = 1e-3;

// Smallest t >= t_min in [0, 1] at which a + t (b - a) lies at distance r from c, or -1.
double circleExit(const Point2& a, const Point2& b, const Point2& c, double r, double t_min)
{
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double fx = a.x - c.x, fy = a.y - c.y;
  const double A = dx * dx + dy * dy;
  const double B = 2.0 * (fx * dx + fy * dy);
  const double C = fx * fx + fy * fy - r * r;
  const double disc = B * B - 4.0 * A * C;
  if (A <= 0.0 || disc < 0.0)
    return -1.0;
  // The larger root is where the segment leaves the circle.
  const double t = (-B + std::sqrt(disc)) / (2.0 * A);
  return (t >= t_min && t <= 1.0) ? t : -1.0;
}
}  // namespace

bool PathTracker::setPath(const std::vector<explorer_core::Pose2D>& poses, const explorer_core::Pose2D& start,
                          std::string* why)
{
  clear();
  if (poses.empty())
  {
    if (why)
      *why = "empty path";
    return false;
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    if (!explorer_core::isFinite(poses[i]))
    {
      if (why)
        *why = "path pose " + std::to_string(i) + " is not finite (" + std::to_string(poses[i].x) + ", " +
               std::to_string(poses[i].y) + ", " + std::to_string(poses[i].yaw) + ")";
      return false;
    }
    // Squared distances of such coordinates overflow to inf, and the projection becomes NaN.
    if (std::abs(poses[i].x) > kMaxCoordinate || std::abs(poses[i].y) > kMaxCoordinate)
    {
      if (why)
        *why = "path pose " + std::to_string(i) + " at (" + std::to_string(poses[i].x) + ", " +
               std::to_string(poses[i].y) + ") is more than 1000 km from the frame's origin";
      return false;
    }
    const Point2 p{poses[i].x, poses[i].y};
    if (points_.empty() || std::hypot(p.x - points_.back().x, p.y - points_.back().y) >= kMergeDistance)
      points_.push_back(p);
  }
  goal_ = poses.back();
  if (points_.size() == 1)
  {
    if (!explorer_core::isFinite(start) || std::abs(start.x) > kMaxCoordinate || std::abs(start.y) > kMaxCoordinate)
    {
      if (why)
        *why = "one-pose path needs a finite start pose within 1000 km of the origin";
      clear();
      return false;
    }
    const Point2 p0{start.x, start.y};
    if (std::hypot(points_[0].x - p0.x, points_[0].y - p0.y) >= kMergeDistance)
      points_.insert(points_.begin(), p0);
    else  // Already there: a segment of 1 mm along the goal heading, so that only the final turn is left.
      points_.insert(points_.begin(), Point2{p0.x - kMergeDistance * std::cos(goal_.yaw),
                                             p0.y - kMergeDistance * std::sin(goal_.yaw)});
  }
  s_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    s_[i] = s_[i - 1] + std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y);
  const Point2& a = points_[points_.size() - 2];
  const Point2& b = points_.back();
  const double l = std::hypot(b.x - a.x, b.y - a.y);
  final_dir_ = Point2{(b.x - a.x) / l, (b.y - a.y) / l};
  return true;
}

void PathTracker::clear()
{
  points_.clear();
  s_.clear();
  progress_ = 0.0;
  segment_ = 0;
  final_dir_ = Point2{1.0, 0.0};
}

PathProjection PathTracker::update(double x, double y, double search_distance)
{
  PathProjection best;
  if (empty())
    return best;
  double best_d2 = -1.0;
  std::size_t best_seg = segment_;
  const double s_limit = progress_ + search_distance;
  for (std::size_t i = segment_; i + 1 < points_.size() && s_[i] <= s_limit; ++i)
  {
    const Point2& a = points_[i];
    const Point2& b = points_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = ((x - a.x) * dx + (y - a.y) * dy) / len2;
    // Never behind the current progress, never beyond the search window.
    const double t_min = i == segment_ ? (progress_ - s_[i]) / (s_[i + 1] - s_[i]) : 0.0;
    const double t_max = std::min(1.0, (s_limit - s_[i]) / (s_[i + 1] - s_[i]));
    t = std::min(std::max(t, t_min), std::max(t_min, t_max));
    const double px = a.x + t * dx, py = a.y + t * dy;
    const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
    if (best_d2 < 0.0 || d2 < best_d2)
    {
      best_d2 = d2;
      best_seg = i;
      best.s = s_[i] + t * (s_[i + 1] - s_[i]);
      best.point = Point2{px, py};
      best.tangent_yaw = std::atan2(dy, dx);
      // Sign from the cross product of the tangent with the offset.
      const double cross = dx * (y - py) - dy * (x - px);
      best.cross_track = (cross >= 0.0 ? 1.0 : -1.0) * std::sqrt(d2);
    }
  }
  segment_ = best_seg;
  progress_ = std::max(progress_, best.s);
  return best;
}

Point2 PathTracker::pointAt(double s) const
{
  if (empty())
    return points_.empty() ? Point2{} : points_[0];
  if (std::isnan(s))  // no arc length; upper_bound would give the end and i + 1 past it
    return points_[0];
  std::size_t i;
  if (s <= 0.0)
    i = 0;
  else if (s >= s_.back())
    i = points_.size() - 2;
  else
    i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
  const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
  const Point2& a = points_[i];
  const Point2& b = points_[i + 1];
  return Point2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

Point2 PathTracker::carrot(double x, double y, double lookahead) const
{
  if (empty())
    return Point2{x, y};
  const Point2 c{x, y};
  const Point2 start = pointAt(progress_);
  if (std::hypot(start.x - x, start.y - y) >= lookahead)
    return start;
  for (std::size_t i = segment_; i + 1 < points_.size(); ++i)
  {
    const Point2& b = points_[i + 1];
    if (std::hypot(b.x - x, b.y - y) < lookahead)
      continue;
    const Point2 a = i == segment_ ? start : points_[i];
    const double t = circleExit(a, b, c, lookahead, 0.0);
    if (t >= 0.0)
      return Point2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    return b;
  }
  // The rest of the path is inside the circle: intersect it with the ray beyond the goal.
  const Point2& g = points_.back();
  const Point2 far{g.x + final_dir_.x * 2.0 * lookahead, g.y + final_dir_.y * 2.0 * lookahead};
  const double t = circleExit(g, far, c, lookahead, 0.0);
  return t >= 0.0 ? Point2{g.x + t * (far.x - g.x), g.y + t * (far.y - g.y)} : g;
}

}  // namespace explorer_controller
