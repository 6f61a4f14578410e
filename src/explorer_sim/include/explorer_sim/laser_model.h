// A planar lidar by ray casting on the world, with Gaussian range noise. No ROS here.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "explorer_core/types.h"
#include "explorer_sim/world.h"

namespace explorer_sim
{
struct LaserConfig
{
  int beams{360};
  double fov{2.0 * M_PI};       ///< [rad], centred on the laser's x axis
  double range_min{0.15};       ///< [m]
  double range_max{12.0};       ///< [m]
  double noise_stddev{0.01};    ///< [m]
  bool no_return_as_range_max{false};
};

/**
 * Beam i points at angleMin() + i * angleIncrement() in the laser frame. A full circle spreads the
 * beams over [-pi, pi) (no beam twice); a smaller field over [-fov/2, fov/2] inclusive (as a
 * Hokuyo's 1081 beams over 270 deg). Ranges follow REP-117: a return closer than range_min is
 * -inf, no return within range_max is +inf (or range_max if so configured); noisy returns are
 * kept inside [range_min, range_max]. Ranges are exact to the cell border before noise.
 */
class LaserModel
{
public:
  LaserModel(const LaserConfig& config, uint32_t seed);

  /// Fills `ranges` [m] (size beams) for a laser at `laser_pose` in the world frame.
  void scan(const World& world, const explorer_core::Pose2D& laser_pose, std::vector<float>& ranges);

  double angleMin() const { return angle_min_; }
  double angleIncrement() const { return increment_; }
  double angleMax() const { return angle_min_ + (config_.beams - 1) * increment_; }
  const LaserConfig& config() const { return config_; }
  void reseed(uint32_t seed) { rng_.seed(seed); }

private:
  LaserConfig config_;
  double angle_min_{0.0};
  double increment_{0.0};
  std::vector<double> cos_, sin_;  ///< beam directions in the laser frame
  std::mt19937 rng_;
  std::normal_distribution<float> noise_;
};

}  // namespace explorer_sim
