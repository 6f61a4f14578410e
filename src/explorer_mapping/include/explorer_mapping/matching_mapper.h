// Mapping with scan-to-map matching: the log-odds mapper, a correlative scan matcher and a motion
// filter, keeping the map <- odom correction that the matches imply. No ROS here.
#pragma once

#include <string>

#include "explorer_core/types.h"
#include "explorer_mapping/log_odds_mapper.h"
#include "explorer_mapping/motion_filter.h"
#include "explorer_mapping/scan_matcher.h"

namespace explorer_mapping
{
/// What MatchingMapper::addScan() did with one scan.
struct ScanUpdate
{
  enum class Outcome
  {
    kIntegrated,  ///< matched (or kept at the prediction, see match.status) and integrated
    kFiltered,    ///< the sensor has not moved enough since the last scan integrated: nothing done
    kInvalid,     ///< malformed scan or non-finite odometry pose: nothing done; `why` says which
  };
  Outcome outcome{Outcome::kInvalid};
  MatchResult match;            ///< the match (status kLowScore with the prediction before the first scan)
  explorer_core::Pose2D pose;   ///< the sensor pose integrated, map frame
  IntegrationStats stats;       ///< of the integration
  std::string why;              ///< for kInvalid
};

/**
 * Each scan's sensor pose comes from odometry (odom frame); the current correction map <- odom
 * turns it into a prediction in the map frame, the matcher searches around the prediction on the
 * map built so far, and the scan is integrated at the matched pose, which updates the correction:
 * correction = matched * inverse(odom pose). A scan that does not match (low score, too few
 * returns, the first scan) is integrated at the prediction and leaves the correction as it is.
 * The motion filter runs on the odometry pose before any of this. Not thread-safe.
 */
class MatchingMapper
{
public:
  /// @throws std::invalid_argument when a parameter set fails validation (the message names the value).
  MatchingMapper(const MapperParams& map, const ScanMatcherParams& matcher, const MotionFilterParams& motion);

  /**
   * @param time scan time [s] (any monotonic clock; only differences are used)
   * @param odom_sensor_pose the sensor's pose in the odom frame [m, rad]
   */
  ScanUpdate addScan(double time, const explorer_core::Pose2D& odom_sensor_pose, const RangeScan& scan);

  /// The map <- odom transform: identity (or what setCorrection() gave) until the first match.
  const explorer_core::Pose2D& correction() const { return correction_; }
  /// The map <- odom transform to start from: for a resumed run, the robot's pose in the saved map
  /// (its odometry restarted at zero there).
  void setCorrection(const explorer_core::Pose2D& correction) { correction_ = correction; }

  /// Forgets the map, the motion filter's last pose and the correction (back to identity).
  void reset();

  LogOddsMapper& mapper() { return mapper_; }
  const LogOddsMapper& mapper() const { return mapper_; }

private:
  LogOddsMapper mapper_;
  CorrelativeScanMatcher matcher_;
  MotionFilter motion_;
  explorer_core::Pose2D correction_;
};

}  // namespace explorer_mapping
