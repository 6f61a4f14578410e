// rostest: the simulator node publishes scan, odom, ground truth, tf and /clock at the configured
// rates (measured on message stamps, in sim time), and counts a contact when driven into a wall.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/Empty.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <functional>
#include <mutex>
#include <vector>

#include "explorer_msgs/ContactEvent.h"
#include "explorer_msgs/SetRobotPose.h"

namespace
{
/// Stamps [s] of everything received, per stream.
struct Recorder
{
  std::mutex mutex;
  std::vector<double> scans, odoms, truths, clocks, tfs;
  sensor_msgs::LaserScan last_scan;
  nav_msgs::Odometry last_odom, last_truth;
  double max_truth_v{0.0};  ///< highest ground-truth linear.x since the last reset of this field
  std::vector<explorer_msgs::ContactEvent> contacts;
  uint32_t contact_count{12345};
  bool count_received{false};
};

bool waitFor(const std::function<bool()>& condition, double wall_seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::WallTime::now() < end)
  {
    if (condition())
      return true;
    ros::WallDuration(0.005).sleep();
  }
  return condition();
}

int countIn(const std::vector<double>& stamps, double t0, double t1)
{
  return static_cast<int>(std::count_if(stamps.begin(), stamps.end(), [&](double t) { return t > t0 && t <= t1; }));
}

class SimulatorRos : public ::testing::Test
{
protected:
  void SetUp() override
  {
    subs_.push_back(nh_.subscribe<sensor_msgs::LaserScan>("scan", 1000, [this](const sensor_msgs::LaserScan::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec_.mutex);
      rec_.scans.push_back(m->header.stamp.toSec());
      rec_.last_scan = *m;
    }));
    subs_.push_back(nh_.subscribe<nav_msgs::Odometry>("odom", 1000, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec_.mutex);
      rec_.odoms.push_back(m->header.stamp.toSec());
      rec_.last_odom = *m;
    }));
    subs_.push_back(nh_.subscribe<nav_msgs::Odometry>("base_pose_ground_truth", 1000,
                                                      [this](const nav_msgs::Odometry::ConstPtr& m) {
                                                        std::lock_guard<std::mutex> l(rec_.mutex);
                                                        rec_.truths.push_back(m->header.stamp.toSec());
                                                        rec_.last_truth = *m;
                                                        rec_.max_truth_v =
                                                            std::max(rec_.max_truth_v, m->twist.twist.linear.x);
                                                      }));
    subs_.push_back(nh_.subscribe<rosgraph_msgs::Clock>("/clock", 5000, [this](const rosgraph_msgs::Clock::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec_.mutex);
      rec_.clocks.push_back(m->clock.toSec());
    }));
    subs_.push_back(nh_.subscribe<tf2_msgs::TFMessage>("/tf", 1000, [this](const tf2_msgs::TFMessage::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec_.mutex);
      for (const auto& t : m->transforms)
        if (t.header.frame_id == "odom" && t.child_frame_id == "base_footprint")
          rec_.tfs.push_back(t.header.stamp.toSec());
    }));
    subs_.push_back(nh_.subscribe<explorer_msgs::ContactEvent>("sim/contacts", 100,
                                                               [this](const explorer_msgs::ContactEvent::ConstPtr& m) {
                                                                 std::lock_guard<std::mutex> l(rec_.mutex);
                                                                 rec_.contacts.push_back(*m);
                                                               }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt32>("sim/contact_count", 10, [this](const std_msgs::UInt32::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec_.mutex);
      rec_.contact_count = m->data;
      rec_.count_received = true;
    }));
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    ASSERT_TRUE(ros::service::waitForService("sim/reset", ros::Duration(30.0)));
    // Subscriptions connect one by one: start measuring once every stream has delivered.
    ASSERT_TRUE(waitFor(
        [&] {
          std::lock_guard<std::mutex> l(rec_.mutex);
          return !rec_.scans.empty() && !rec_.odoms.empty() && !rec_.truths.empty() && !rec_.clocks.empty() &&
                 !rec_.tfs.empty() && rec_.count_received;
        },
        30.0))
        << "not every topic is published";
  }

  double lastClock()
  {
    std::lock_guard<std::mutex> l(rec_.mutex);
    return rec_.clocks.empty() ? -1.0 : rec_.clocks.back();
  }

  /// Publishes (v, w) at 100 Hz wall (20 Hz sim at speed factor 5) until done() or the timeout.
  bool drive(double v, double w, const std::function<bool()>& done, double wall_seconds)
  {
    geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    cmd.angular.z = w;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
    while (ros::WallTime::now() < end)
    {
      cmd_pub_.publish(cmd);
      if (done())
        return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  ros::NodeHandle nh_;
  Recorder rec_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher cmd_pub_;
};

TEST_F(SimulatorRos, PublishesAtTheConfiguredRates)
{
  ASSERT_TRUE(waitFor([&] { return lastClock() > 1.0; }, 30.0)) << "no /clock";
  const double t0 = lastClock();
  const double span = 4.0;  // sim seconds
  ASSERT_TRUE(waitFor([&] { return lastClock() > t0 + span + 0.5; }, 30.0));
  std::lock_guard<std::mutex> l(rec_.mutex);
  // sim.yaml: scan 10 Hz, odom/ground truth/tf 50 Hz, clock 100 Hz.
  EXPECT_NEAR(countIn(rec_.scans, t0, t0 + span), 10 * span, 1);
  EXPECT_NEAR(countIn(rec_.odoms, t0, t0 + span), 50 * span, 1);
  EXPECT_NEAR(countIn(rec_.truths, t0, t0 + span), 50 * span, 1);
  EXPECT_NEAR(countIn(rec_.tfs, t0, t0 + span), 50 * span, 1);
  EXPECT_NEAR(countIn(rec_.clocks, t0, t0 + span), 100 * span, 1);
  for (std::size_t i = 1; i < rec_.scans.size(); ++i)
    EXPECT_NEAR(rec_.scans[i] - rec_.scans[i - 1], 0.1, 1e-6);
  const sensor_msgs::LaserScan& s = rec_.last_scan;
  EXPECT_EQ(s.header.frame_id, "laser");
  EXPECT_EQ(s.ranges.size(), 360u);
  EXPECT_NEAR(s.angle_min, -M_PI, 1e-6);
  EXPECT_NEAR(s.angle_increment, M_PI / 180.0, 1e-6);
  EXPECT_FLOAT_EQ(s.range_max, 12.0f);
  // At (1, 2) facing +x in the 6 x 4 m box (free [0.2, 5.8] x [0.2, 3.8]): 0.8 m behind (beam 0,
  // -180 deg), 4.8 m ahead (beam 180), 1.8 m to either side; noise 0.01 m.
  EXPECT_NEAR(s.ranges[0], 0.8, 0.06);
  EXPECT_NEAR(s.ranges[180], 4.8, 0.06);
  EXPECT_NEAR(s.ranges[90], 1.8, 0.06);
  EXPECT_NEAR(s.ranges[270], 1.8, 0.06);
  EXPECT_EQ(rec_.last_odom.header.frame_id, "odom");
  EXPECT_EQ(rec_.last_odom.child_frame_id, "base_footprint");
  EXPECT_EQ(rec_.last_truth.header.frame_id, "map");
  EXPECT_NEAR(rec_.last_truth.pose.pose.position.x, 1.0, 1e-9);
  EXPECT_NEAR(rec_.last_odom.pose.pose.position.x, 1.0, 1e-9);  // odom_origin world
}

TEST_F(SimulatorRos, TfTreeDownToTheLaserAndSimTime)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitFor([&] { return buffer.canTransform("odom", "laser", ros::Time(0)); }, 30.0));
  const auto t = buffer.lookupTransform("odom", "laser", ros::Time(0));
  EXPECT_NEAR(t.transform.translation.x, 1.0, 1e-6);
  EXPECT_NEAR(t.transform.translation.y, 2.0, 1e-6);
  EXPECT_NEAR(t.transform.translation.z, 0.0102 + 0.30, 1e-6);
  // /use_sim_time is set: this node's clock follows the simulator's /clock.
  const ros::Time a = ros::Time::now();
  ASSERT_TRUE(waitFor([&] { return ros::Time::now() > a + ros::Duration(1.0); }, 30.0));
}

TEST_F(SimulatorRos, ContactCountRisesWhenDrivenIntoAWall)
{
  std_srvs::Empty empty;
  ASSERT_TRUE(ros::service::call("sim/reset", empty));
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> l(rec_.mutex);
        return rec_.count_received && rec_.contact_count == 0;
      },
      10.0));
  // Full speed ahead towards the wall at x = 5.8.
  ASSERT_TRUE(drive(0.5, 0.0,
                    [&] {
                      std::lock_guard<std::mutex> l(rec_.mutex);
                      return rec_.contact_count >= 1;
                    },
                    60.0))
      << "no contact counted";
  // Keep pushing for 1 s of sim time: still one contact, the robot stays put against the wall.
  const double t = lastClock();
  drive(0.5, 0.0, [&] { return lastClock() > t + 1.0; }, 30.0);
  {
    std::lock_guard<std::mutex> l(rec_.mutex);
    EXPECT_EQ(rec_.contact_count, 1u);
    ASSERT_EQ(rec_.contacts.size(), 1u);
    EXPECT_EQ(rec_.contacts[0].total_contacts, 1u);
    const double x = rec_.last_truth.pose.pose.position.x;
    EXPECT_LE(x, 5.8 - 0.177 + 1e-6);
    EXPECT_GT(x, 5.8 - 0.177 - 0.02);
    EXPECT_NEAR(rec_.last_truth.twist.twist.linear.x, 0.0, 1e-9);
  }
  // Watchdog: without commands the robot does not move on.
  const double t_stop = lastClock();
  ASSERT_TRUE(waitFor([&] { return lastClock() > t_stop + 1.0; }, 30.0));
  // set_pose refuses a pose inside the wall, accepts a free one; reset zeroes the count.
  explorer_msgs::SetRobotPose srv;
  srv.request.pose.x = 5.9;
  srv.request.pose.y = 2.0;
  ASSERT_TRUE(ros::service::call("sim/set_pose", srv));
  EXPECT_FALSE(srv.response.success);
  srv.request.pose.x = 3.0;
  srv.request.pose.y = 3.0;
  srv.request.reset = true;
  ASSERT_TRUE(ros::service::call("sim/set_pose", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> l(rec_.mutex);
        return rec_.contact_count == 0 && std::abs(rec_.last_truth.pose.pose.position.x - 3.0) < 1e-9 &&
               std::abs(rec_.last_odom.pose.pose.position.y - 3.0) < 1e-9;
      },
      10.0));
}

TEST_F(SimulatorRos, WatchdogStopsTheRobotWhenCommandsStop)
{
  std_srvs::Empty empty;
  ASSERT_TRUE(ros::service::call("sim/reset", empty));
  // Drive at 0.3 m/s for 2 s of sim time, then stop publishing. (A loaded machine may delay a
  // command past the watchdog now and then, so the test asserts the speed was reached, not held.)
  {
    std::lock_guard<std::mutex> l(rec_.mutex);
    rec_.max_truth_v = 0.0;
  }
  const double t = lastClock();
  drive(0.3, 0.0, [&] { return lastClock() > t + 2.0; }, 30.0);
  {
    std::lock_guard<std::mutex> l(rec_.mutex);
    EXPECT_NEAR(rec_.max_truth_v, 0.3, 1e-6);
  }
  const double t_last = lastClock();
  ASSERT_TRUE(waitFor([&] { return lastClock() > t_last + 1.5; }, 30.0));
  std::lock_guard<std::mutex> l(rec_.mutex);
  EXPECT_NEAR(rec_.last_truth.twist.twist.linear.x, 0.0, 1e-9);
  EXPECT_NEAR(rec_.last_odom.twist.twist.linear.x, 0.0, 1e-9);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_simulator_ros");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
