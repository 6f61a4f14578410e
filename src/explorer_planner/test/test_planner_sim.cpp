// End-to-end rostest: move_base goal -> planner -> controller -> simulated robot at the goal.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>

#include <cmath>
#include <string>

#include "explorer_core/map_io.h"
#include "explorer_ros/conversions.h"

TEST(PlannerSim, MoveBaseBringsTheRobotThroughADoorIntoARoom)
{
  ros::NodeHandle nh, pnh("~");
  std::string world;
  ASSERT_TRUE(pnh.getParam("world", world));
  explorer_core::LoadedMap loaded;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(world, loaded, error)) << error;
  nav_msgs::OccupancyGrid map;
  explorer_ros::toRos(loaded.grid, map);
  map.header.frame_id = "map";
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  map_pub.publish(map);

  nav_msgs::Odometry::ConstPtr truth;
  long contacts = -1;
  ros::Subscriber truth_sub = nh.subscribe<nav_msgs::Odometry>(
      "base_pose_ground_truth", 10, [&](const nav_msgs::Odometry::ConstPtr& m) { truth = m; });
  ros::Subscriber contact_sub = nh.subscribe<std_msgs::UInt32>(
      "sim/contact_count", 10, [&](const std_msgs::UInt32::ConstPtr& m) { contacts = m->data; });

  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> ac(nh, "move_base", true);
  ASSERT_TRUE(ac.waitForServer(ros::Duration(60.0)));
  ros::WallDuration(1.0).sleep();  // the latched map reaches the planner

  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.pose.position.x = 7.5;
  goal.target_pose.pose.position.y = 5.0;
  goal.target_pose.pose.orientation.z = std::sin(-M_PI / 4);
  goal.target_pose.pose.orientation.w = std::cos(-M_PI / 4);
  ac.sendGoal(goal);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(120.0);
  while (ros::ok() && !ac.getState().isDone() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ros::spinOnce();
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << ac.getState().getText();
  ASSERT_TRUE(truth != nullptr);
  const double dx = truth->pose.pose.position.x - 7.5;
  const double dy = truth->pose.pose.position.y - 5.0;
  EXPECT_LT(std::hypot(dx, dy), 0.3) << "robot at (" << truth->pose.pose.position.x << ", "
                                     << truth->pose.pose.position.y << ")";
  EXPECT_EQ(contacts, 0) << "the robot touched an obstacle";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_sim");
  return RUN_ALL_TESTS();
}
