// Robot pose lookups through tf2, with failures turned into an error text (never an exception).
#pragma once

#include <tf2_ros/buffer.h>

#include <string>

#include "explorer_core/types.h"

namespace explorer_ros
{
/**
 * Pose of `child_frame` in `parent_frame` at `stamp` (ros::Time(0): the latest), as a planar pose.
 * @return false with `error` naming the frames and tf's reason when the transform is not available.
 */
bool lookupPose2D(const tf2_ros::Buffer& tf, const std::string& parent_frame, const std::string& child_frame,
                  const ros::Time& stamp, explorer_core::Pose2D& pose, std::string& error,
                  const ros::Duration& timeout = ros::Duration(0.0));

}  // namespace explorer_ros
