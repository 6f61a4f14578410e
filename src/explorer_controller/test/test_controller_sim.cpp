// rostest: ControllerNodelet drives explorer_sim's robot through a door of the office world and
// stops before a wall, without a single contact.
#include <gtest/gtest.h>

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>

#include <array>
#include <cmath>
#include <functional>

#include <explorer_msgs/ControllerStatus.h>

namespace
{
using Status = explorer_msgs::ControllerStatus;

struct Fixture
{
  Fixture()
  {
    path_pub = nh.advertise<nav_msgs::Path>("test_path", 1, true);
    status_sub = nh.subscribe<Status>("controller/status", 10, [this](const Status::ConstPtr& m) {
      status = m;
      seen_blocked = seen_blocked || m->state == Status::BLOCKED;
      if (m->state == Status::TRACKING)
        max_xtrack = std::max(max_xtrack, std::fabs(m->cross_track_error));
    });
    truth_sub = nh.subscribe<nav_msgs::Odometry>("base_pose_ground_truth", 10,
                                                 [this](const nav_msgs::Odometry::ConstPtr& m) { truth = m; });
    contact_sub = nh.subscribe<std_msgs::UInt32>("sim/contact_count", 10,
                                                 [this](const std_msgs::UInt32::ConstPtr& m) { contacts = m->data; });
  }

  bool waitFor(const std::function<bool()>& pred, double wall_timeout)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      ros::spinOnce();
      if (pred())
        return true;
      ros::WallDuration(0.01).sleep();
    }
    return pred();
  }

  void sendPath(const std::vector<std::array<double, 3>>& poses)
  {
    nav_msgs::Path p;
    p.header.frame_id = "map";
    p.header.stamp = ros::Time::now();
    for (const auto& q : poses)
    {
      geometry_msgs::PoseStamped ps;
      ps.header = p.header;
      ps.pose.position.x = q[0];
      ps.pose.position.y = q[1];
      ps.pose.orientation.z = std::sin(0.5 * q[2]);
      ps.pose.orientation.w = std::cos(0.5 * q[2]);
      p.poses.push_back(ps);
    }
    status.reset();
    seen_blocked = false;
    max_xtrack = 0.0;
    path_pub.publish(p);
  }
  bool inState(uint8_t s) const { return status && status->state == s; }

  ros::NodeHandle nh;
  ros::Publisher path_pub;
  ros::Subscriber status_sub, truth_sub, contact_sub;
  Status::ConstPtr status;
  nav_msgs::Odometry::ConstPtr truth;
  long contacts{-1};
  bool seen_blocked{false};
  double max_xtrack{0.0};
};

Fixture* f = nullptr;
}  // namespace

TEST(ControllerSim, ThroughTheDoorIntoTheRoom)
{
  ASSERT_TRUE(f->waitFor([] { return f->status && f->truth && f->contacts >= 0; }, 30.0))
      << "no status, ground truth or contact count from the simulator";
  // East 0.5 m, a quarter circle of radius 0.5 to the left, north through the 1 m door (x in
  // [2, 3] at y = 9) to the middle of the room.
  std::vector<std::array<double, 3>> path;
  for (double x = 1.5; x < 2.0; x += 0.05)
    path.push_back({x, 8.0, 0.0});
  for (double a = 0.0; a < M_PI / 2; a += 0.1)
    path.push_back({2.0 + 0.5 * std::sin(a), 8.5 - 0.5 * std::cos(a), a});
  for (double y = 8.5; y <= 10.8 + 1e-9; y += 0.05)
    path.push_back({2.5, y, M_PI / 2});
  f->sendPath(path);
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::REACHED); }, 90.0))
      << "state " << (f->status ? int(f->status->state) : -1) << " " << (f->status ? f->status->message : "");
  EXPECT_FALSE(f->seen_blocked) << "false stop in the doorway";
  EXPECT_LT(f->max_xtrack, 0.1);
  f->waitFor([] { return false; }, 0.5);
  EXPECT_NEAR(f->truth->pose.pose.position.x, 2.5, 0.1);
  EXPECT_NEAR(f->truth->pose.pose.position.y, 10.8, 0.1);
  EXPECT_EQ(f->contacts, 0);
}

TEST(ControllerSim, StopsBeforeTheWall)
{
  // West through the furniture block at x in [0.5, 0.8]: blocked before it, no contact.
  f->sendPath({{2.3, 10.0, M_PI}, {-0.5, 10.0, M_PI}});
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::BLOCKED); }, 90.0))
      << "state " << (f->status ? int(f->status->state) : -1) << " " << (f->status ? f->status->message : "");
  f->waitFor([] { return false; }, 1.0);
  EXPECT_TRUE(f->inState(Status::BLOCKED));
  EXPECT_GT(f->truth->pose.pose.position.x, 0.8 + 0.177);
  EXPECT_EQ(f->contacts, 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_controller_sim");
  Fixture fixture;
  f = &fixture;
  return RUN_ALL_TESTS();
}
