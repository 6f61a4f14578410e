// rostest of FrontierNodelet: publishes a synthetic map and a static tf, then checks that the
// FrontierArray holds the expected frontiers, that ~get_frontiers and ~blacklist answer, and that a
// changed map of the same geometry (the incremental path) gives the new frontiers.
// frontier_nodelet.test runs it on wall time; frontier_time_jump.test runs the *ClockGoesBack* case
// under /use_sim_time, with this node publishing /clock.
#include <explorer_msgs/BlacklistGoal.h>
#include <explorer_msgs/FrontierArray.h>
#include <explorer_msgs/GetFrontiers.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace
{
constexpr double kRes = 0.05;
constexpr int kW = 120, kH = 60;

/// Two rooms 2.4 m deep, split by a wall at x = 2.95..3.05 m; each opens to unknown space at
/// its top (y = 2.7 m). The robot is at (1.0, 1.0) in the left room.
nav_msgs::OccupancyGrid makeMap();

/// `inner` placed `dx`, `dy` cells into a grid `grow` cells wider and taller, filled with
/// unknown, whose origin is `origin_x`, `origin_y` (the way a growing SLAM map is republished).
nav_msgs::OccupancyGrid embed(const nav_msgs::OccupancyGrid& inner, unsigned grow, unsigned dx, unsigned dy,
                              double origin_x, double origin_y)
{
  nav_msgs::OccupancyGrid m = inner;
  m.info.width = inner.info.width + grow;
  m.info.height = inner.info.height + grow;
  m.info.origin.position.x = origin_x;
  m.info.origin.position.y = origin_y;
  m.data.assign(m.info.width * m.info.height, -1);
  for (unsigned y = 0; y < inner.info.height; ++y)
    for (unsigned x = 0; x < inner.info.width; ++x)
      m.data[(y + dy) * m.info.width + x + dx] = inner.data[y * inner.info.width + x];
  return m;
}

nav_msgs::OccupancyGrid makeMap()
{
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = kRes;
  m.info.width = kW;
  m.info.height = kH;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(kW * kH, -1);
  auto set = [&](int x, int y, int8_t v) { m.data[y * kW + x] = v; };
  for (int y = 0; y < 54; ++y)
    for (int x = 0; x < kW; ++x)
    {
      const bool wall = x == 0 || x == kW - 1 || y == 0 || (x >= 59 && x <= 60);
      set(x, y, wall ? 100 : 12);  // 12: a SLAM map's "probably free"
    }
  return m;
}

class NodeletTest : public testing::Test
{
protected:
  void SetUp() override
  {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now();
    t.header.frame_id = "map";
    t.child_frame_id = "base_footprint";
    t.transform.translation.x = 1.0;
    t.transform.translation.y = 1.0;
    t.transform.rotation.w = 1.0;
    tf_.sendTransform(t);
    sub_ = nh_.subscribe("/frontiers/frontiers", 1, &NodeletTest::onFrontiers, this);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("/test_map", 1, true);
  }

  void onFrontiers(const explorer_msgs::FrontierArray::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = msg;
  }

  /// Waits until a FrontierArray with a selected goal arrives (the tf may come after the map).
  explorer_msgs::FrontierArray::ConstPtr waitForSelected(double timeout)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (last_ && last_->selected >= 0)
          return last_;
        last_.reset();
      }
      map_pub_.publish(makeMap());
      ros::WallDuration(0.3).sleep();
    }
    return nullptr;
  }

  /// Publishes `map` until a FrontierArray that `accept` takes arrives.
  template <typename Accept>
  explorer_msgs::FrontierArray::ConstPtr publishUntil(const nav_msgs::OccupancyGrid& map, Accept accept,
                                                      double timeout)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (last_ && accept(*last_))
          return last_;
        last_.reset();
      }
      map_pub_.publish(map);
      ros::WallDuration(0.3).sleep();
    }
    return nullptr;
  }

  /// The nodelet's ~get_frontiers and ~blacklist, once both exist (false after 10 s without them).
  bool connectServices(ros::ServiceClient& get, ros::ServiceClient& bl)
  {
    get = nh_.serviceClient<explorer_msgs::GetFrontiers>("/frontiers/get_frontiers");
    bl = nh_.serviceClient<explorer_msgs::BlacklistGoal>("/frontiers/blacklist");
    return get.waitForExistence(ros::Duration(10.0)) && bl.waitForExistence(ros::Duration(10.0));
  }

  ros::NodeHandle nh_;
  tf2_ros::StaticTransformBroadcaster tf_;
  ros::Subscriber sub_;
  ros::Publisher map_pub_;
  std::mutex mutex_;
  explorer_msgs::FrontierArray::ConstPtr last_;
};

TEST_F(NodeletTest, FrontiersServicesAndBadInput)
{
  const auto fa = waitForSelected(20.0);
  ASSERT_TRUE(fa) << "no FrontierArray with a selected goal on /frontiers/frontiers";
  EXPECT_EQ(fa->header.frame_id, "map");
  EXPECT_EQ(fa->strategy, "combined");
  // The two top openings (x 0.05..2.95 m and 3.05..5.95 m) give frontiers: split into pieces of
  // at most max_frontier_extent (3 m); the right room's are unreachable.
  ASSERT_GE(fa->frontiers.size(), 2u);
  ASSERT_EQ(fa->selected, 0);
  std::size_t left = 0, right = 0;
  for (const auto& f : fa->frontiers)
  {
    EXPECT_NEAR(f.centroid.y, 53 * kRes + kRes / 2, 1e-6);  // the top free row, y index 53
    EXPECT_EQ(f.cells.size(), f.size);                     // publish_cells is on
    if (f.centroid.x < 3.0)
    {
      ++left;
      EXPECT_TRUE(f.reachable);
      EXPECT_GT(f.path_distance, 1.0);
      EXPECT_NEAR(std::abs(2 * std::atan2(f.viewpoint.orientation.z, f.viewpoint.orientation.w)), M_PI / 2, 1e-6);
    }
    else
    {
      ++right;
      EXPECT_FALSE(f.reachable);
      EXPECT_EQ(f.path_distance, -1.0);
    }
  }
  EXPECT_GE(left, 1u);
  EXPECT_GE(right, 1u);
  EXPECT_LT(fa->frontiers[0].centroid.x, 3.0);
  // Row 53, x 5..54 and 65..114: 4 cells clear of each wall (config/frontiers.yaml: robot_radius
  // 0.177 + inflation_margin 0.04 = 0.217 m = 4.3 cells).
  EXPECT_EQ(fa->frontier_cells, 100u);
  // The left room's clear cells, all the robot can reach (the explorer's cut-off test).
  EXPECT_GT(fa->reachable_area, 1.0);

  ros::ServiceClient get, bl;
  ASSERT_TRUE(connectServices(get, bl)) << "no ~get_frontiers or ~blacklist service";
  explorer_msgs::GetFrontiers g;
  ASSERT_TRUE(get.call(g));
  EXPECT_TRUE(g.response.success) << g.response.message;
  ASSERT_EQ(g.response.frontiers.selected, 0);
  const auto best = g.response.frontiers.frontiers[0];

  // Blacklist every reachable viewpoint (the left room): no goal is left.
  for (const auto& f : g.response.frontiers.frontiers)
    if (f.reachable)
    {
      explorer_msgs::BlacklistGoal b;
      b.request.position = f.viewpoint.position;
      b.request.radius = 0.2;
      b.request.duration = 0.0;
      ASSERT_TRUE(bl.call(b));
      EXPECT_TRUE(b.response.success) << b.response.message;
    }
  ASSERT_TRUE(get.call(g));
  EXPECT_EQ(g.response.frontiers.selected, -1);
  for (const auto& f : g.response.frontiers.frontiers)
    EXPECT_TRUE(!f.reachable || f.blacklisted);

  // Clearing near the best goal makes it selectable again.
  explorer_msgs::BlacklistGoal clear;
  clear.request.clear = true;
  clear.request.position = best.viewpoint.position;
  clear.request.radius = 0.1;
  ASSERT_TRUE(bl.call(clear));
  ASSERT_TRUE(get.call(g));
  ASSERT_EQ(g.response.frontiers.selected, 0);
  EXPECT_NEAR(g.response.frontiers.frontiers[0].viewpoint.position.x, best.viewpoint.position.x, 1e-9);
  clear.request.radius = 0.0;  // everything
  ASSERT_TRUE(bl.call(clear));

  // A bad blacklist request is refused with a message, not a crash.
  explorer_msgs::BlacklistGoal bad;
  bad.request.position.x = std::numeric_limits<double>::quiet_NaN();
  bad.request.radius = 0.5;
  ASSERT_TRUE(bl.call(bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_FALSE(bad.response.message.empty());

  // A malformed map (data length other than width x height) is dropped; the nodelet keeps the
  // last good map and keeps answering.
  nav_msgs::OccupancyGrid broken = makeMap();
  broken.data.resize(100);
  map_pub_.publish(broken);
  ros::WallDuration(0.5).sleep();
  ASSERT_TRUE(get.call(g));
  EXPECT_TRUE(g.response.success) << g.response.message;
  EXPECT_EQ(g.response.frontiers.selected, 0);

  // The same map with the middle wall opened (same geometry: updated where it changed): one
  // frontier row across both rooms, x 6..113, and every frontier now reachable.
  nav_msgs::OccupancyGrid opened = makeMap();
  for (int y = 1; y < 54; ++y)
    for (int x = 59; x <= 60; ++x)
      opened.data[y * kW + x] = 12;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_.reset();
  }
  map_pub_.publish(opened);
  explorer_msgs::FrontierArray::ConstPtr after;
  for (int i = 0; i < 100 && !after; ++i)
  {
    ros::WallDuration(0.1).sleep();
    std::lock_guard<std::mutex> lock(mutex_);
    if (last_ && last_->frontier_cells != 100u)
      after = last_;
  }
  ASSERT_TRUE(after) << "no FrontierArray for the changed map";
  EXPECT_EQ(after->frontier_cells, 110u);  // x 5..114
  ASSERT_FALSE(after->frontiers.empty());
  for (const auto& f : after->frontiers)
    EXPECT_TRUE(f.reachable) << "frontier at x " << f.centroid.x;
  EXPECT_GT(after->reachable_area, 1.8 * fa->reachable_area);  // both rooms now
}
TEST_F(NodeletTest, AMapThatGrowsOrMovesKeepsItsFrontiersInTheWorld)
{
  ASSERT_TRUE(waitForSelected(20.0)) << "no FrontierArray with a selected goal on /frontiers/frontiers";
  const double top_row_y = 53 * kRes + kRes / 2;
  const auto centroidsAt = [](double y) {
    return [y](const explorer_msgs::FrontierArray& fa) {
      if (fa.frontiers.empty() || fa.selected < 0)
        return false;
      for (const auto& f : fa.frontiers)
        if (std::abs(f.centroid.y - y) > 1e-6)
          return false;
      return true;
    };
  };

  // The same rooms in a grid 40 cells wider and taller whose origin moved to (-1, -0.5): the
  // nodelet redoes the detection on the new geometry, and the frontiers stay where they are in
  // the world (the added margin is unknown and bounded by the rooms' walls: no new frontier).
  const auto grown = publishUntil(embed(makeMap(), 40, 20, 10, -1.0, -0.5), centroidsAt(top_row_y), 20.0);
  ASSERT_TRUE(grown) << "no FrontierArray for the grown map, or its frontiers moved in the world";
  EXPECT_EQ(grown->frontier_cells, 100u);
  EXPECT_EQ(grown->selected, 0);
  EXPECT_LT(grown->frontiers[0].centroid.x, 3.0);
  EXPECT_TRUE(grown->frontiers[0].reachable);

  // The first grid with its origin moved 0.5 m up: the rooms moved, and so do their frontiers
  // (the robot, still at (1, 1), is now 0.5 m from the bottom wall instead of 1 m).
  nav_msgs::OccupancyGrid moved = makeMap();
  moved.info.origin.position.y = 0.5;
  const auto shifted = publishUntil(moved, centroidsAt(0.5 + top_row_y), 20.0);
  ASSERT_TRUE(shifted) << "no FrontierArray for the moved map, or its frontiers did not move with it";
  EXPECT_EQ(shifted->frontier_cells, 100u);
  EXPECT_EQ(shifted->selected, 0);

  // And back: a map whose size and origin change from one message to the next is never mixed up.
  const auto back = publishUntil(makeMap(), centroidsAt(top_row_y), 20.0);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->frontier_cells, 100u);
}

// `rosbag play -l` (or a simulator reset) sends the clock back. The nodelet keeps answering, says
// that the time jumped, and a blacklisted goal stays blacklisted for the time it had left: not
// until the old expiry, which after a jump back of 90 s would be 90 s too long.
TEST_F(NodeletTest, WhenTheClockGoesBackABlacklistEntryKeepsTheTimeItHadLeft)
{
  ASSERT_TRUE(ros::Time::isSimTime()) << "run by frontier_time_jump.test, with /use_sim_time true";
  ros::Publisher clock_pub = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  std::atomic<double> clock{100.0};
  std::atomic<bool> ticking{true};
  std::thread ticker([&] {
    while (ticking && ros::ok())
    {
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(clock.load());
      clock_pub.publish(c);
      ros::WallDuration(0.02).sleep();
    }
  });
  std::mutex log_mutex;
  std::string jump_message;
  ros::Subscriber log_sub = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(log_mutex);
    if (m->msg.find("time jumped back") != std::string::npos)
      jump_message = m->msg;
  });
  auto setClock = [&](double t) {
    clock = t;
    ros::WallDuration(0.5).sleep();  // delivered to the nodelet
  };

  ASSERT_TRUE(waitForSelected(20.0)) << "no FrontierArray with a selected goal on /frontiers/frontiers";
  ros::ServiceClient get, bl;
  ASSERT_TRUE(connectServices(get, bl)) << "no ~get_frontiers or ~blacklist service";
  explorer_msgs::GetFrontiers g;
  ASSERT_TRUE(get.call(g));
  ASSERT_GE(g.response.frontiers.selected, 0);
  const auto best = g.response.frontiers.frontiers[g.response.frontiers.selected].viewpoint.position;
  // Whether the frontier whose viewpoint is `best` is blacklisted now; false when it is gone.
  auto bestBlacklisted = [&](bool* found) {
    *found = false;
    explorer_msgs::GetFrontiers q;
    if (!get.call(q))
      return false;
    for (const auto& f : q.response.frontiers.frontiers)
      if (std::hypot(f.viewpoint.position.x - best.x, f.viewpoint.position.y - best.y) < 1e-6)
      {
        *found = true;
        return static_cast<bool>(f.blacklisted);
      }
    return false;
  };

  explorer_msgs::BlacklistGoal b;  // at t = 100, for 30 s
  b.request.position = best;
  b.request.radius = 0.2;
  b.request.duration = 30.0;
  ASSERT_TRUE(bl.call(b));
  ASSERT_TRUE(b.response.success) << b.response.message;
  bool found = false;
  EXPECT_TRUE(bestBlacklisted(&found));
  ASSERT_TRUE(found);

  setClock(10.0);  // back 90 s: 30 s left, until t = 40
  EXPECT_TRUE(bestBlacklisted(&found)) << "at t = 10";
  EXPECT_TRUE(found);
  setClock(38.0);
  EXPECT_TRUE(bestBlacklisted(&found)) << "at t = 38";
  setClock(42.0);
  EXPECT_FALSE(bestBlacklisted(&found)) << "at t = 42 the entry had expired (it lasted until the old expiry, 130)";
  EXPECT_TRUE(found);
  ASSERT_TRUE(get.call(g));
  EXPECT_TRUE(g.response.success) << g.response.message;
  EXPECT_GE(g.response.frontiers.selected, 0);
  // The topic still runs on the maps that come after the jump.
  EXPECT_TRUE(waitForSelected(10.0)) << "no FrontierArray after the jump";
  {
    std::lock_guard<std::mutex> lock(log_mutex);
    EXPECT_NE(jump_message.find("back 90.0 s"), std::string::npos) << "no warning, or another: " << jump_message;
  }
  ticking = false;
  ticker.join();
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_frontier_nodelet");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
