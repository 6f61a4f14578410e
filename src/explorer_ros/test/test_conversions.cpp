#include <gtest/gtest.h>

#include <cmath>

#include "explorer_ros/conversions.h"

TEST(Conversions, YawRoundTrip)
{
  for (double yaw : {0.0, 0.5, -1.2, 3.0, -3.1})
  {
    EXPECT_NEAR(explorer_ros::yawOf(explorer_ros::quaternionFromYaw(yaw)), yaw, 1e-12);
    const explorer_core::Pose2D p{1.5, -2.0, yaw};
    const explorer_core::Pose2D q = explorer_ros::fromRos(explorer_ros::toRos(p));
    EXPECT_NEAR(q.x, 1.5, 1e-12);
    EXPECT_NEAR(q.y, -2.0, 1e-12);
    EXPECT_NEAR(q.yaw, yaw, 1e-12);
  }
  geometry_msgs::Quaternion scaled = explorer_ros::quaternionFromYaw(0.7);
  scaled.z *= 3.0;
  scaled.w *= 3.0;
  EXPECT_NEAR(explorer_ros::yawOf(scaled), 0.7, 1e-12);
  geometry_msgs::Quaternion zero;
  zero.w = 0.0;
  EXPECT_TRUE(std::isnan(explorer_ros::yawOf(zero)));
}

TEST(Conversions, OccupancyGridRoundTripKeepsOriginAndRowOrder)
{
  explorer_core::GridGeometry g;
  g.width = 3;
  g.height = 2;
  g.resolution = 0.05;
  g.origin_x = -1.0;
  g.origin_y = 4.0;
  explorer_core::OccupancyGrid grid(g, explorer_core::kUnknown);
  grid.at(2, 1) = 100;
  grid.at(0, 0) = 12;
  nav_msgs::OccupancyGrid msg;
  explorer_ros::toRos(grid, msg);
  EXPECT_EQ(msg.data[5], 100);  // row 1, column 2 -> index 1*3+2
  EXPECT_EQ(msg.data[0], 12);
  explorer_core::OccupancyGrid back;
  std::string error;
  ASSERT_TRUE(explorer_ros::fromRos(msg, back, error)) << error;
  EXPECT_EQ(back.geometry.width, 3);
  EXPECT_EQ(back.geometry.height, 2);
  EXPECT_NEAR(back.geometry.resolution, 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(back.geometry.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(back.geometry.origin_y, 4.0);
  EXPECT_EQ(back.data, grid.data);
}

TEST(Conversions, MalformedGridsAreRefusedWithTheValue)
{
  nav_msgs::OccupancyGrid msg;
  explorer_core::OccupancyGrid grid;
  std::string error;
  EXPECT_FALSE(explorer_ros::fromRos(msg, grid, error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  msg.info.width = 4;
  msg.info.height = 4;
  msg.info.resolution = 0.1f;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(15);
  EXPECT_FALSE(explorer_ros::fromRos(msg, grid, error));
  EXPECT_NE(error.find("15"), std::string::npos) << error;
  msg.data.resize(16);
  msg.info.resolution = std::nanf("");
  EXPECT_FALSE(explorer_ros::fromRos(msg, grid, error));
  EXPECT_NE(error.find("resolution"), std::string::npos) << error;
  msg.info.resolution = 0.1f;
  msg.info.origin.orientation = explorer_ros::quaternionFromYaw(0.3);
  EXPECT_FALSE(explorer_ros::fromRos(msg, grid, error));
  EXPECT_NE(error.find("rotated"), std::string::npos) << error;
  msg.info.origin.orientation = explorer_ros::quaternionFromYaw(0.0);
  EXPECT_TRUE(explorer_ros::fromRos(msg, grid, error)) << error;
}

TEST(Conversions, PathRoundTrip)
{
  const std::vector<explorer_core::Pose2D> poses{{0, 0, 0}, {1, 0, 0.5}, {2, 1, 1.0}};
  const nav_msgs::Path path = explorer_ros::toRos(poses, "map", ros::Time(12.5));
  EXPECT_EQ(path.header.frame_id, "map");
  ASSERT_EQ(path.poses.size(), 3u);
  EXPECT_EQ(path.poses[2].header.frame_id, "map");
  const auto back = explorer_ros::fromRos(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_NEAR(back[2].x, 2.0, 1e-12);
  EXPECT_NEAR(back[2].yaw, 1.0, 1e-12);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
