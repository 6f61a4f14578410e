// rostest: a bag generated from a known room (make_room_bag.py) is played with `rosbag play --clock`
// into the mapping nodelet (use_sim_time). The published /map and the map saved by ~save_map must
// agree with the room, map -> odom must be published, and the malformed scan in the bag must not
// stop the mapper. With the private parameter ~scan_matching (bag_mapping_matching.test) the mapper
// matches scans and map -> odom must come on /tf (not /tf_static), near identity (the bag's odometry
// is exact); without it, a static identity on /tf_static and nothing on /tf.
#include <explorer_msgs/SaveMap.h>
#include <gtest/gtest.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "explorer_core/map_io.h"
#include "explorer_ros/conversions.h"
#include "map_agreement.h"

namespace
{
constexpr double kMinAgreement = 0.98;  // of the cells both the map and the room know
constexpr double kMinFreeSeen = 0.90;   // of the room's free cells, known free in the map
constexpr double kBagStart = 1000.0;    // [s], make_room_bag.START
constexpr double kBagDuration = 30.0;   // [s], make_room_bag.DURATION

std::string shell(const std::string& cmd)
{
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? std::string() : "'" + cmd + "' exited with " + std::to_string(rc);
}

// Map cells known where the room has nothing (outside its walls): the mapper must not invent them.
long knownOutside(const explorer_core::OccupancyGrid& map, const explorer_core::OccupancyGrid& truth)
{
  long n = 0;
  for (int cy = 0; cy < map.geometry.height; ++cy)
    for (int cx = 0; cx < map.geometry.width; ++cx)
    {
      const auto c = truth.geometry.worldToCell(map.geometry.cellCenterX(cx), map.geometry.cellCenterY(cy));
      const bool truth_known = truth.geometry.contains(c) && truth.at(c.x, c.y) != explorer_core::kUnknown;
      n += !truth_known && map.at(cx, cy) != explorer_core::kUnknown;
    }
  return n;
}

void expectAgrees(const explorer_core::OccupancyGrid& map, const explorer_core::OccupancyGrid& truth,
                  const char* what)
{
  const auto a = explorer_mapping_test::compareWithWorld(map, truth);
  const long outside = knownOutside(map, truth);
  ROS_INFO("%s: %ld of %ld known cells agree (%.4f), %ld of %ld free cells seen, %ld known outside the room", what,
           a.agree, a.known, a.ratio(), a.free_seen, a.free_truth, outside);
  ASSERT_GT(a.known, 0) << what;
  EXPECT_GE(a.ratio(), kMinAgreement) << what;
  EXPECT_GE(a.freeSeen(), kMinFreeSeen) << what;
  EXPECT_LE(outside, a.known / 200) << what;
}
}  // namespace

TEST(BagMapping, RosbagPlayClockMapsTheRoom)
{
  ros::NodeHandle nh;
  char tmpl[] = "/tmp/explorer_mapping_bag_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  const std::string bag = dir + "/room.bag";
  const std::string truth_base = dir + "/room_truth";
  ASSERT_EQ(shell(std::string("/usr/bin/python3 ") + TEST_DIR + "/make_room_bag.py " + bag + " --seed 7 --truth " +
                  truth_base + " > /dev/null"),
            "");
  explorer_core::LoadedMap truth;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(truth_base + ".yaml", truth, error)) << error;

  std::mutex mutex;
  nav_msgs::OccupancyGrid::ConstPtr map;
  nav_msgs::MapMetaData::ConstPtr metadata;
  double earliest_stamp = std::numeric_limits<double>::infinity();  // of the maps since the last reset
  ros::Subscriber map_sub = nh.subscribe<nav_msgs::OccupancyGrid>("/map", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    map = m;
    earliest_stamp = std::min(earliest_stamp, m->header.stamp.toSec());
  });
  ros::Subscriber meta_sub = nh.subscribe<nav_msgs::MapMetaData>("/map_metadata", 1, [&](const nav_msgs::MapMetaData::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    metadata = m;
  });
  bool scan_matching = false;
  ros::NodeHandle("~").param("scan_matching", scan_matching, scan_matching);
  int map_odom_dynamic = 0, map_odom_static = 0;
  auto countMapOdom = [&](const tf2_msgs::TFMessage::ConstPtr& m, int& n) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& t : m->transforms)
      n += t.header.frame_id == "map" && t.child_frame_id == "odom";
  };
  ros::Subscriber tf_sub = nh.subscribe<tf2_msgs::TFMessage>(
      "/tf", 100, [&](const tf2_msgs::TFMessage::ConstPtr& m) { countMapOdom(m, map_odom_dynamic); });
  ros::Subscriber tf_static_sub = nh.subscribe<tf2_msgs::TFMessage>(
      "/tf_static", 10, [&](const tf2_msgs::TFMessage::ConstPtr& m) { countMapOdom(m, map_odom_static); });
  // What the mapper says about the hostile scans of the bag (a size mismatch, 0 beams, a frame
  // without a transform): each is dropped with a warning that names it.
  std::vector<std::string> warnings;
  ros::Subscriber rosout_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m->level >= rosgraph_msgs::Log::WARN && m->msg.rfind("mapping:", 0) == 0)
      warnings.push_back(m->msg);
  });
  auto warned = [&](const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& w : warnings)
      if (w.find(text) != std::string::npos)
        return true;
    return false;
  };
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ASSERT_TRUE(ros::service::waitForService("/mapping/save_map", ros::Duration(30.0)));
  ros::WallDuration(1.0).sleep();  // let the nodelet's scan subscription connect

  ASSERT_EQ(shell("rosbag play --clock -q -r 5 " + bag + " > /dev/null"), "");

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < deadline)
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (map && metadata && map->header.stamp.toSec() > kBagStart + 0.8 * kBagDuration)
        break;
    }
    ros::WallDuration(0.1).sleep();
  }
  nav_msgs::OccupancyGrid::ConstPtr last;
  {
    std::lock_guard<std::mutex> lock(mutex);
    last = map;
    ASSERT_TRUE(metadata) << "no /map_metadata";
  }
  ASSERT_TRUE(last) << "no /map";
  EXPECT_EQ(last->header.frame_id, "map");
  // A map from the last part of the bag: the malformed scans did not stop the mapper.
  EXPECT_GT(last->header.stamp.toSec(), kBagStart + 0.8 * kBagDuration);
  EXPECT_TRUE(warned("100 ranges do not match")) << "no warning about the scan of 100 ranges";
  EXPECT_TRUE(warned("no ranges")) << "no warning about the scan of 0 beams";
  EXPECT_TRUE(warned("'nonexistent_laser'")) << "no warning about the scan in an unknown frame";
  explorer_core::OccupancyGrid grid;
  ASSERT_TRUE(explorer_ros::fromRos(*last, grid, error)) << error;
  for (int8_t v : grid.data)
    ASSERT_TRUE(v == -1 || v == 0 || v == 100) << static_cast<int>(v);
  // The lattice of the map is the configured one (origin -10 m, 0.05 m cells), as the room's.
  const double kx = (grid.geometry.origin_x + 10.0) / 0.05;
  EXPECT_NEAR(kx, std::round(kx), 1e-6);
  expectAgrees(grid, truth.grid, "/map");

  // map -> odom, as the map source. (Waits in wall time: the bag's clock has stopped.)
  const ros::WallTime tf_deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  while (!tf.canTransform("map", "odom", ros::Time(0)) && ros::WallTime::now() < tf_deadline)
    ros::WallDuration(0.05).sleep();
  geometry_msgs::TransformStamped t;
  ASSERT_NO_THROW(t = tf.lookupTransform("map", "odom", ros::Time(0)));
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (scan_matching)
    {
      // The correction, on /tf, many times over the 30 s bag (timer at map_to_odom_rate + one per scan).
      EXPECT_GT(map_odom_dynamic, 100);
      EXPECT_EQ(map_odom_static, 0);
      EXPECT_GT(t.header.stamp.toSec(), kBagStart + 0.8 * kBagDuration);
      EXPECT_LT(std::hypot(t.transform.translation.x, t.transform.translation.y), 0.05);
      EXPECT_LT(std::abs(2.0 * std::asin(t.transform.rotation.z)), 0.02);
    }
    else
    {
      // Exactly as before scan matching existed: a static identity.
      EXPECT_EQ(map_odom_dynamic, 0);
      EXPECT_GE(map_odom_static, 1);
      EXPECT_NEAR(t.transform.translation.x, 0.0, 1e-9);
      EXPECT_NEAR(t.transform.rotation.w, 1.0, 1e-9);
    }
  }

  // ~save_map: map_server files holding everything integrated, up to the last scan.
  explorer_msgs::SaveMap srv;
  srv.request.path = dir + "/saved";
  ASSERT_TRUE(ros::service::call("/mapping/save_map", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  explorer_core::LoadedMap saved;
  ASSERT_TRUE(explorer_core::loadMap(dir + "/saved.yaml", saved, error)) << error;
  EXPECT_EQ(saved.grid.geometry.width, grid.geometry.width);
  EXPECT_NEAR(saved.grid.geometry.origin_x, grid.geometry.origin_x, 1e-6);
  expectAgrees(saved.grid, truth.grid, "saved map");

  // A path that cannot be written is reported, not fatal.
  srv.request.path = "/nonexistent/dir/map";
  ASSERT_TRUE(ros::service::call("/mapping/save_map", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("/nonexistent/dir/map"), std::string::npos) << srv.response.message;

  // The bag once more, as `rosbag play -l` loops it: time jumps back 30 s. tf2_ros's listener
  // clears the buffer ("Detected jump back in time"), and the mapper integrates the second pass,
  // scans older than the last one included, onto the map it has: maps stamped in the first half of
  // the second pass come, and the map still agrees with the room.
  {
    std::lock_guard<std::mutex> lock(mutex);
    map.reset();
    earliest_stamp = std::numeric_limits<double>::infinity();
  }
  ASSERT_EQ(shell("rosbag play --clock -q -r 5 " + bag + " > /dev/null"), "");
  const ros::WallTime loop_deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < loop_deadline)
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (map && map->header.stamp.toSec() > kBagStart + 0.8 * kBagDuration)
        break;
    }
    ros::WallDuration(0.1).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_TRUE(map) << "no /map after the time jump";
    EXPECT_LT(earliest_stamp, kBagStart + 0.5 * kBagDuration) << "the first half of the second pass was not mapped";
    EXPECT_GT(map->header.stamp.toSec(), kBagStart + 0.8 * kBagDuration);
    last = map;
  }
  ASSERT_TRUE(explorer_ros::fromRos(*last, grid, error)) << error;
  expectAgrees(grid, truth.grid, "/map after the time jump");

  spinner.stop();
  shell("rm -rf " + dir);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bag_mapping");
  return RUN_ALL_TESTS();
}
