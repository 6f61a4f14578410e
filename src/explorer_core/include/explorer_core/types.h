// Plain geometric types shared by every explorer package. No ROS here.
#pragma once

#include <cmath>
#include <cstdint>

namespace explorer_core
{
/// A planar pose: position [m] and heading [rad] in some frame (usually "map").
struct Pose2D
{
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

/// Integer grid coordinates: column (x) and row (y); row 0 is the map origin's row.
struct Cell
{
  int x{0};
  int y{0};
};

inline bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }

/// Wraps an angle into [-pi, pi).
inline double normalizeAngle(double a)
{
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0.0)
    a += 2.0 * M_PI;
  return a - M_PI;
}

/// a * b: the pose b (given in the frame of a) expressed in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return Pose2D{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.yaw + b.yaw)};
}

/// The inverse transform: compose(inverse(a), a) is the identity.
inline Pose2D inverse(const Pose2D& a)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return Pose2D{-c * a.x - s * a.y, s * a.x - c * a.y, normalizeAngle(-a.yaw)};
}

/// True when every component of the pose is a finite number.
inline bool isFinite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

}  // namespace explorer_core
