#include "explorer_ros/conversions.h"

#include <cmath>
#include <sstream>

namespace explorer_ros
{
double yawOf(const geometry_msgs::Quaternion& q)
{
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!std::isfinite(n) || n < 1e-12)
    return std::nan("");
  // ZYX yaw; both arguments scale with |q|^2, so a non-unit quaternion gives the same angle.
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z);
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

explorer_core::Pose2D fromRos(const geometry_msgs::Pose& pose)
{
  return explorer_core::Pose2D{pose.position.x, pose.position.y, yawOf(pose.orientation)};
}

explorer_core::Pose2D fromRos(const geometry_msgs::Pose2D& pose)
{
  return explorer_core::Pose2D{pose.x, pose.y, pose.theta};
}

geometry_msgs::Pose toRos(const explorer_core::Pose2D& pose)
{
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.orientation = quaternionFromYaw(pose.yaw);
  return p;
}

geometry_msgs::Pose2D toRos2D(const explorer_core::Pose2D& pose)
{
  geometry_msgs::Pose2D p;
  p.x = pose.x;
  p.y = pose.y;
  p.theta = pose.yaw;
  return p;
}

explorer_core::GridGeometry geometryFromRos(const nav_msgs::MapMetaData& info)
{
  explorer_core::GridGeometry g;
  g.width = static_cast<int>(info.width);
  g.height = static_cast<int>(info.height);
  g.resolution = info.resolution;
  g.origin_x = info.origin.position.x;
  g.origin_y = info.origin.position.y;
  return g;
}

bool fromRos(const nav_msgs::OccupancyGrid& msg, explorer_core::OccupancyGrid& grid, std::string& error)
{
  std::ostringstream s;
  const double yaw = yawOf(msg.info.origin.orientation);
  const std::size_t expected = static_cast<std::size_t>(msg.info.width) * msg.info.height;
  if (msg.info.width == 0 || msg.info.height == 0)
    s << "map is empty (" << msg.info.width << "x" << msg.info.height << ")";
  else if (msg.data.size() != expected)
    s << "map data holds " << msg.data.size() << " cells, but " << msg.info.width << "x" << msg.info.height << " = "
      << expected << " are needed";
  else if (!(msg.info.resolution > 0.0f) || !std::isfinite(msg.info.resolution))
    s << "map resolution " << msg.info.resolution << " is not a positive number";
  else if (!std::isfinite(msg.info.origin.position.x) || !std::isfinite(msg.info.origin.position.y))
    s << "map origin (" << msg.info.origin.position.x << ", " << msg.info.origin.position.y << ") is not finite";
  else if (!(std::abs(yaw) < 1e-6))
    s << "map origin is rotated (yaw " << yaw << " rad); only axis-aligned maps are supported";
  error = s.str();
  if (!error.empty())
    return false;
  grid.geometry = geometryFromRos(msg.info);
  grid.data.assign(msg.data.begin(), msg.data.end());
  return true;
}

void toRos(const explorer_core::OccupancyGrid& grid, nav_msgs::OccupancyGrid& msg)
{
  const auto& g = grid.geometry;
  msg.info.width = static_cast<uint32_t>(g.width);
  msg.info.height = static_cast<uint32_t>(g.height);
  msg.info.resolution = static_cast<float>(g.resolution);
  msg.info.origin.position.x = g.origin_x;
  msg.info.origin.position.y = g.origin_y;
  msg.info.origin.position.z = 0.0;
  msg.info.origin.orientation = quaternionFromYaw(0.0);
  msg.data.assign(grid.data.begin(), grid.data.end());
}

std::vector<explorer_core::Pose2D> fromRos(const nav_msgs::Path& path)
{
  std::vector<explorer_core::Pose2D> poses;
  poses.reserve(path.poses.size());
  for (const auto& p : path.poses)
    poses.push_back(fromRos(p.pose));
  return poses;
}

nav_msgs::Path toRos(const std::vector<explorer_core::Pose2D>& poses, const std::string& frame_id,
                     const ros::Time& stamp)
{
  nav_msgs::Path path;
  path.header.frame_id = frame_id;
  path.header.stamp = stamp;
  path.poses.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    path.poses[i].header = path.header;
    path.poses[i].pose = toRos(poses[i]);
  }
  return path;
}

}  // namespace explorer_ros
