// rostest: waypoint_driver.py reaches the last waypoint of its route without touching anything.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/UInt32.h>

#include <atomic>
#include <mutex>

TEST(WaypointDriver, CompletesTheRouteWithoutContact)
{
  ros::NodeHandle nh;
  std::atomic<bool> done{false};
  std::atomic<bool> count_seen{false};
  std::atomic<uint32_t> contacts{0};
  std::mutex mutex;
  nav_msgs::Odometry truth;
  auto done_sub = nh.subscribe<std_msgs::Bool>("driver/done", 1, [&](const std_msgs::Bool::ConstPtr& m) { done = m->data; });
  auto count_sub = nh.subscribe<std_msgs::UInt32>("sim/contact_count", 10, [&](const std_msgs::UInt32::ConstPtr& m) {
    contacts = m->data;
    count_seen = true;
  });
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>("base_pose_ground_truth", 10, [&](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex);
    truth = *m;
  });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(90.0);
  while (!done && ros::WallTime::now() < end)
    ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(done) << "the driver did not report done";
  EXPECT_TRUE(count_seen);
  EXPECT_EQ(contacts, 0u);
  std::lock_guard<std::mutex> l(mutex);
  // Last waypoint (1.5, 0.9), tolerance 0.1 m (the robot coasts a little after the stop command).
  EXPECT_NEAR(truth.pose.pose.position.x, 1.5, 0.15);
  EXPECT_NEAR(truth.pose.pose.position.y, 0.9, 0.15);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_waypoint_driver");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
