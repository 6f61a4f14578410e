// Motion filter: lets a scan through only when the sensor has moved or enough time has passed, so
// that a standing robot does not integrate the same scan over and over. No ROS here.
#pragma once

#include <string>

#include "explorer_core/types.h"

namespace explorer_mapping
{
/// Thresholds of MotionFilter (as Cartographer's MotionFilterOptions). A scan passes when any is exceeded.
struct MotionFilterParams
{
  double min_translation{0.1};   ///< [m] since the last scan let through
  double min_rotation{0.1};      ///< [rad]
  double max_interval{5.0};      ///< [s] a standing robot still integrates one scan this often

  bool validate(std::string* why = nullptr) const;
};

/// Reads every MotionFilterParams field through `get(key, value&)` (untouched when absent).
template <class Get>
void readParams(Get&& get, MotionFilterParams& p)
{
  get("motion_min_translation", p.min_translation);
  get("motion_min_rotation", p.min_rotation);
  get("motion_max_interval", p.max_interval);
}

/**
 * Compares a pose (any fixed frame, e.g. the sensor in odom) and a time with the last ones let
 * through (Hess et al. 2016, Cartographer's motion_filter.h). The first call always passes.
 */
class MotionFilter
{
public:
  /// @throws std::invalid_argument when params.validate() fails (the message names the value).
  explicit MotionFilter(const MotionFilterParams& params);

  /// True when (time [s], pose) is too close to the last one accepted; does not change the state.
  bool similar(double time, const explorer_core::Pose2D& pose) const;
  /// Records (time, pose) as the last one let through.
  void accept(double time, const explorer_core::Pose2D& pose);
  /// Forgets the last pose: the next call passes.
  void reset() { have_last_ = false; }

  const MotionFilterParams& params() const { return params_; }

private:
  MotionFilterParams params_;
  bool have_last_{false};
  double last_time_{0.0};
  explorer_core::Pose2D last_pose_;
};

}  // namespace explorer_mapping
