#include "explorer_sim/laser_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace explorer_sim
{
LaserModel::LaserModel(const LaserConfig& config, uint32_t seed)
  : config_(config), rng_(seed), noise_(0.0f, config.noise_stddev > 0.0 ? static_cast<float>(config.noise_stddev) : 1.0f)
{
  const bool full_circle = config.fov >= 2.0 * M_PI - 1e-9;
  if (full_circle)
  {
    increment_ = 2.0 * M_PI / config.beams;
    angle_min_ = -M_PI;
  }
  else
  {
    increment_ = config.beams > 1 ? config.fov / (config.beams - 1) : 0.0;
    angle_min_ = -0.5 * config.fov;
  }
  cos_.resize(static_cast<std::size_t>(config.beams));
  sin_.resize(static_cast<std::size_t>(config.beams));
  for (int i = 0; i < config.beams; ++i)
  {
    cos_[static_cast<std::size_t>(i)] = std::cos(angle_min_ + i * increment_);
    sin_[static_cast<std::size_t>(i)] = std::sin(angle_min_ + i * increment_);
  }
}

void LaserModel::scan(const World& world, const explorer_core::Pose2D& laser_pose, std::vector<float>& ranges)
{
  ranges.resize(static_cast<std::size_t>(config_.beams));
  const float no_return =
      config_.no_return_as_range_max ? static_cast<float>(config_.range_max) : std::numeric_limits<float>::infinity();
  const bool noisy = config_.noise_stddev > 0.0;
  const double c = std::cos(laser_pose.yaw), s = std::sin(laser_pose.yaw);
  for (int i = 0; i < config_.beams; ++i)
  {
    // Beam direction rotated into the world frame.
    const std::size_t k = static_cast<std::size_t>(i);
    const double ux = c * cos_[k] - s * sin_[k];
    const double uy = s * cos_[k] + c * sin_[k];
    const explorer_core::RayHit hit = world.cast(laser_pose.x, laser_pose.y, ux, uy, config_.range_max);
    float r;
    if (!hit.hit)
      r = no_return;
    else if (hit.range < config_.range_min)
      r = -std::numeric_limits<float>::infinity();
    else
    {
      double d = hit.range;
      if (noisy)
        d = std::clamp(d + noise_(rng_), config_.range_min, config_.range_max);
      r = static_cast<float>(d);
    }
    ranges[static_cast<std::size_t>(i)] = r;
  }
}

}  // namespace explorer_sim
