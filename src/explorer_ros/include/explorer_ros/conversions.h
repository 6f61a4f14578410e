// The one place where explorer_core types meet ROS messages: free functions, round-trip tested.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>

#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_ros
{
/// Yaw [rad] of a quaternion (rotation about z); NaN for a non-finite or zero quaternion.
double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw);

explorer_core::Pose2D fromRos(const geometry_msgs::Pose& pose);
explorer_core::Pose2D fromRos(const geometry_msgs::Pose2D& pose);
geometry_msgs::Pose toRos(const explorer_core::Pose2D& pose);
geometry_msgs::Pose2D toRos2D(const explorer_core::Pose2D& pose);

/**
 * Converts an OccupancyGrid message. Refuses (false, with `error` naming the value) a grid whose
 * data length is not width x height, whose resolution is not positive, or whose origin is rotated.
 */
bool fromRos(const nav_msgs::OccupancyGrid& msg, explorer_core::OccupancyGrid& grid, std::string& error);
void toRos(const explorer_core::OccupancyGrid& grid, nav_msgs::OccupancyGrid& msg);
/// Only the geometry (info) part, for consumers that keep their own data.
explorer_core::GridGeometry geometryFromRos(const nav_msgs::MapMetaData& info);

std::vector<explorer_core::Pose2D> fromRos(const nav_msgs::Path& path);
nav_msgs::Path toRos(const std::vector<explorer_core::Pose2D>& poses, const std::string& frame_id,
                     const ros::Time& stamp);

}  // namespace explorer_ros
