#include "explorer_sim/odometry_model.h"

#include <cmath>

namespace explorer_sim
{
using explorer_core::Pose2D;

OdometryModel::OdometryModel(const OdometryNoise& noise, uint32_t seed) : noise_(noise), rng_(seed) {}

void OdometryModel::reset(const Pose2D& truth, const Pose2D& odom_pose)
{
  pose_ = odom_pose;
  offset_ = compose(odom_pose, inverse(truth));
}

void OdometryModel::update(const Pose2D& before, const Pose2D& after)
{
  if (noise_.perfect())
  {
    pose_ = compose(offset_, after);
    return;
  }
  // True motion in the robot frame at `before`, then the encoders' view of it.
  Pose2D delta = compose(inverse(before), after);
  const double dist = std::hypot(delta.x, delta.y);
  const double scale = 1.0 + noise_.linear_scale_error;
  const double trans_sigma = noise_.linear_noise * std::sqrt(dist);
  const double rot_sigma = noise_.angular_noise * std::sqrt(std::abs(delta.yaw));
  const double ds = trans_sigma > 0.0 ? trans_sigma * gauss_(rng_) : 0.0;
  delta.x = delta.x * scale + (dist > 0.0 ? ds * delta.x / dist : 0.0);
  delta.y = delta.y * scale + (dist > 0.0 ? ds * delta.y / dist : 0.0);
  delta.yaw += noise_.yaw_drift * dist + (rot_sigma > 0.0 ? rot_sigma * gauss_(rng_) : 0.0);
  pose_ = compose(pose_, delta);
}

}  // namespace explorer_sim
