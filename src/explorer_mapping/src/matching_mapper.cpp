#include "explorer_mapping/matching_mapper.h"

#include <cmath>
#include <sstream>

namespace explorer_mapping
{
MatchingMapper::MatchingMapper(const MapperParams& map, const ScanMatcherParams& matcher,
                               const MotionFilterParams& motion)
  : mapper_(map), matcher_(matcher), motion_(motion)
{
}

void MatchingMapper::reset()
{
  mapper_.reset();
  motion_.reset();
  correction_ = explorer_core::Pose2D{};
}

ScanUpdate MatchingMapper::addScan(double time, const explorer_core::Pose2D& odom_sensor_pose, const RangeScan& scan)
{
  ScanUpdate u;
  if (!checkScan(scan, &u.why))
  {
    u.why = "scan: " + u.why;
    return u;
  }
  if (!explorer_core::isFinite(odom_sensor_pose) || !std::isfinite(time))
  {
    std::ostringstream s;
    s << "odometry pose (" << odom_sensor_pose.x << ", " << odom_sensor_pose.y << ", " << odom_sensor_pose.yaw
      << ") at time " << time << " is not finite";
    u.why = s.str();
    return u;
  }
  if (motion_.similar(time, odom_sensor_pose))
  {
    u.outcome = ScanUpdate::Outcome::kFiltered;
    return u;
  }
  const explorer_core::Pose2D predicted = explorer_core::compose(correction_, odom_sensor_pose);
  u.match = matcher_.match(mapper_, predicted, scan);
  u.pose = u.match.pose;  // the prediction unless matched
  if (u.match.status == MatchStatus::kMatched)
    correction_ = explorer_core::compose(u.pose, explorer_core::inverse(odom_sensor_pose));
  u.stats = mapper_.integrate(u.pose, scan);
  u.outcome = ScanUpdate::Outcome::kIntegrated;
  // A scan with no usable beam leaves the filter as it was, so the next good scan at this pose counts.
  if (u.stats.hits + u.stats.truncated + u.stats.no_return_cleared > 0)
    motion_.accept(time, odom_sensor_pose);
  return u;
}

}  // namespace explorer_mapping
