// rostest: the simulator drives the robot along maps/office_route.yaml (waypoint_driver.py) while
// the mapping nodelet maps; once the driver is done, the known cells of /map must agree with the
// office world (loaded with explorer_core::loadMap) in at least 98% of the cells both know.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/UInt32.h>

#include <mutex>
#include <string>

#include "explorer_core/map_io.h"
#include "explorer_ros/conversions.h"
#include "map_agreement.h"

namespace
{
constexpr double kMinAgreement = 0.98;  // the threshold
constexpr double kMinFreeSeen = 0.70;   // the route passes every room: most of the office is seen
}  // namespace

TEST(OfficeDrive, ScriptedDriveMapAgreesWithTheWorld)
{
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string world_yaml;
  ASSERT_TRUE(pnh.getParam("world", world_yaml)) << "~world not set";
  double timeout = 600.0;
  pnh.param("timeout", timeout, timeout);
  explorer_core::LoadedMap world;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(world_yaml, world, error)) << error;

  std::mutex mutex;
  nav_msgs::OccupancyGrid::ConstPtr map;
  bool done = false;
  ros::Time done_time;
  uint32_t contacts = 0;
  ros::Subscriber map_sub = nh.subscribe<nav_msgs::OccupancyGrid>("/map", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    map = m;
  });
  ros::Subscriber done_sub = nh.subscribe<std_msgs::Bool>("/driver/done", 1, [&](const std_msgs::Bool::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m->data && !done)
    {
      done = true;
      done_time = ros::Time::now();
    }
  });
  ros::Subscriber contact_sub = nh.subscribe<std_msgs::UInt32>("/sim/contact_count", 1, [&](const std_msgs::UInt32::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    contacts = m->data;
  });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // Wall-time deadlines: the test must end even if the simulated clock stalls.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  nav_msgs::OccupancyGrid::ConstPtr last;
  while (ros::WallTime::now() < deadline)
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      // A map published after the driver finished holds the whole drive.
      if (done && map && map->header.stamp > done_time)
      {
        last = map;
        break;
      }
    }
    ros::WallDuration(0.2).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_TRUE(done) << "the waypoint driver did not finish within " << timeout << " s (wall)";
    ASSERT_TRUE(last) << "no /map after the driver finished";
    ROS_INFO("office drive: done at %.1f s of sim time, %u contacts", done_time.toSec(), contacts);
  }
  EXPECT_EQ(last->header.frame_id, "map");
  explorer_core::OccupancyGrid grid;
  ASSERT_TRUE(explorer_ros::fromRos(*last, grid, error)) << error;
  const auto a = explorer_mapping_test::compareWithWorld(grid, world.grid);
  ROS_INFO("office drive: %ld of %ld known cells agree (%.4f); %ld of %ld free cells seen (%.3f); %ld of %ld "
           "occupied cells known are occupied",
           a.agree, a.known, a.ratio(), a.free_seen, a.free_truth, a.freeSeen(), a.occ_agree, a.occ_known);
  ASSERT_GT(a.known, 0);
  EXPECT_GE(a.ratio(), kMinAgreement);
  EXPECT_GE(a.freeSeen(), kMinFreeSeen);
  spinner.stop();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_office_drive");
  return RUN_ALL_TESTS();
}
