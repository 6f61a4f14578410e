#include "explorer_mapping/motion_filter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace explorer_mapping
{
bool MotionFilterParams::validate(std::string* why) const
{
  std::ostringstream s;
  if (!std::isfinite(min_translation) || min_translation < 0.0)
    s << "motion_min_translation " << min_translation << " must be >= 0 [m]";
  else if (!std::isfinite(min_rotation) || min_rotation < 0.0 || min_rotation > M_PI)
    s << "motion_min_rotation " << min_rotation << " must be in [0, pi] [rad]";
  else if (!std::isfinite(max_interval) || !(max_interval > 0.0))
    s << "motion_max_interval " << max_interval << " must be positive [s]";
  if (why)
    *why = s.str();
  return s.str().empty();
}

MotionFilter::MotionFilter(const MotionFilterParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("MotionFilter: " + why);
}

bool MotionFilter::similar(double time, const explorer_core::Pose2D& pose) const
{
  if (!have_last_)
    return false;
  // A clock that jumps back (bag loop, restarted simulator) counts as a long interval.
  const double dt = time - last_time_;
  if (dt < 0.0 || dt > params_.max_interval)
    return false;
  if (std::hypot(pose.x - last_pose_.x, pose.y - last_pose_.y) > params_.min_translation)
    return false;
  return std::abs(explorer_core::normalizeAngle(pose.yaw - last_pose_.yaw)) <= params_.min_rotation;
}

void MotionFilter::accept(double time, const explorer_core::Pose2D& pose)
{
  have_last_ = true;
  last_time_ = time;
  last_pose_ = pose;
}

}  // namespace explorer_mapping
