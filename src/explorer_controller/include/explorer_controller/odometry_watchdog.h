// Frozen odometry: a driver or an encoder that keeps publishing the same pose with fresh stamps
// while the robot moves. Freshness checks cannot see it; the commands and the lidar can. No ROS here.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "explorer_core/types.h"

namespace explorer_controller
{
struct OdometryWatchdogParams
{
  /// [m] commanded travel (or check_distance / 0.5 m rad of commanded turning) over which
  /// odometry that reports (almost) no motion is suspect; 0: no check
  double check_distance{0.3};
  /// odometry whose pose moved less than this [m] and still_angle [rad] stood still: a frozen
  /// driver repeats its pose exactly, while a robot that moves a little (a command it could not
  /// follow, at a jamb) shows that little, and its scan changes by no more than that explains
  double still_distance{0.001};
  double still_angle{0.002};
  /// [m] a beam whose range changed by more than this saw the robot move (8 sigma of the difference
  /// of two ranges with 1 cm noise) ...
  double range_tolerance{0.08};
  /// ... and this share of the beams (both finite) must have changed: in a corridor 2 m wide whose
  /// end is 5 m away, 0.3 m of travel changes the 12 % of the beams that see its ends
  double changed_beams{0.1};
  std::size_t min_beams{20};      ///< usable beam pairs needed for a verdict
  double hold{5.0};               ///< [s] a frozen verdict holds the robot this long before it tries again
};

/**
 * Called once per control cycle with the command of that cycle, the odometry's pose and the
 * latest scan. Commanded motion accumulates from a reference (odometry pose + scan) that moves on
 * whenever odometry shows motion. When the commands would have moved the robot check_distance (or
 * turned it check_distance / 0.5 rad) but odometry stood still while the scan changed, odometry
 * is frozen: frozen() holds for `hold` s, with a message that says what was seen.
 * A scan that changed too little is looked at again up to 3 times that much commanded motion. A
 * robot that truly does not move (motors off, held) changes neither, and is no verdict here.
 */
class OdometryWatchdog
{
public:
  explicit OdometryWatchdog(const OdometryWatchdogParams& p = {}) : p_(p) {}

  /// True when this call finds the odometry frozen (once per verdict; frozen() then holds).
  bool update(double now, double dt, double v_cmd, double w_cmd, const explorer_core::Pose2D& odom,
              const std::vector<float>& ranges)
  {
    if (!(p_.check_distance > 0.0) || !std::isfinite(now) || !explorer_core::isFinite(odom))
      return false;
    if (frozen_until_ > 0.0 && now >= frozen_until_)
    {
      frozen_until_ = -1.0;
      have_ref_ = false;  // a fresh start after the hold
    }
    if (frozen(now))
      return false;
    if (!have_ref_)
      return resetTo(odom, ranges, now), false;
    if (std::isfinite(dt) && dt > 0.0 && dt < 1.0)
    {
      commanded_d_ += std::fabs(v_cmd) * dt;
      commanded_a_ += std::fabs(w_cmd) * dt;
    }
    const double odom_d = std::hypot(odom.x - ref_.x, odom.y - ref_.y);
    const double odom_a = std::fabs(std::remainder(odom.yaw - ref_.yaw, 2.0 * M_PI));
    if (odom_d > p_.still_distance || odom_a > p_.still_angle)
      return resetTo(odom, ranges, now), false;  // odometry moves
    const double turn_limit = p_.check_distance / 0.5;
    if (commanded_d_ < p_.check_distance && commanded_a_ < turn_limit)
      return false;
    // Commanded enough, odometry stood still: did the world move past the lidar?
    std::size_t pairs = 0, changed = 0;
    if (ranges.size() == ref_ranges_.size())
      for (std::size_t i = 0; i < ranges.size(); ++i)
        if (std::isfinite(ranges[i]) && std::isfinite(ref_ranges_[i]) && ranges[i] > 0.0f && ref_ranges_[i] > 0.0f)
        {
          ++pairs;
          changed += std::fabs(ranges[i] - ref_ranges_[i]) > p_.range_tolerance;
        }
    const double share = pairs ? static_cast<double>(changed) / static_cast<double>(pairs) : 0.0;
    if (pairs < p_.min_beams || share < p_.changed_beams)
    {
      // Nothing moved at all, or no usable scan: no verdict (yet).
      if (commanded_d_ >= 3.0 * p_.check_distance || commanded_a_ >= 3.0 * turn_limit)
        resetTo(odom, ranges, now);
      return false;
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "odometry frozen: commanded %.2f m and %.2f rad over %.2f s, odometry moved %.3f m and %.3f rad, "
                  "but %.0f %% of %zu beams changed by more than %.2f m; stopped for %.0f s",
                  commanded_d_, commanded_a_, now - ref_time_, odom_d, odom_a, 100.0 * share, pairs, p_.range_tolerance,
                  p_.hold);
    message_ = text;
    frozen_until_ = now + p_.hold;
    ++verdicts_;
    return true;
  }

  bool frozen(double now) const { return frozen_until_ > 0.0 && now < frozen_until_; }
  const std::string& message() const { return message_; }
  unsigned verdicts() const { return verdicts_; }

private:
  void resetTo(const explorer_core::Pose2D& odom, const std::vector<float>& ranges, double now)
  {
    ref_time_ = now;
    ref_ = odom;
    ref_ranges_ = ranges;
    commanded_d_ = commanded_a_ = 0.0;
    have_ref_ = true;
  }

  OdometryWatchdogParams p_;
  bool have_ref_{false};
  explorer_core::Pose2D ref_;
  std::vector<float> ref_ranges_;
  double commanded_d_{0.0}, commanded_a_{0.0};
  double ref_time_{0.0};
  double frozen_until_{-1.0};
  unsigned verdicts_{0};
  std::string message_;
};

}  // namespace explorer_controller
