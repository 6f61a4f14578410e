#include "explorer_ros/tf_pose.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/exceptions.h>

#include "explorer_ros/conversions.h"

namespace explorer_ros
{
bool lookupPose2D(const tf2_ros::Buffer& tf, const std::string& parent_frame, const std::string& child_frame,
                  const ros::Time& stamp, explorer_core::Pose2D& pose, std::string& error,
                  const ros::Duration& timeout)
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf.lookupTransform(parent_frame, child_frame, stamp, timeout);
  }
  catch (const tf2::TransformException& e)
  {
    error = "no transform " + parent_frame + " -> " + child_frame + ": " + e.what();
    return false;
  }
  pose.x = t.transform.translation.x;
  pose.y = t.transform.translation.y;
  pose.yaw = yawOf(t.transform.rotation);
  if (!explorer_core::isFinite(pose))
  {
    error = "transform " + parent_frame + " -> " + child_frame + " is not finite";
    return false;
  }
  return true;
}

}  // namespace explorer_ros
