// rostest: ControllerNodelet follows paths on a fake unicycle robot, stops before a wall, refuses a
// path in an unknown frame, yields to another cmd_vel publisher and stops on an empty path.
#include <gtest/gtest.h>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <cmath>
#include <functional>

#include <explorer_msgs/ControllerStatus.h>

namespace
{
class Fixture
{
public:
  Fixture()
  {
    path_pub = nh.advertise<nav_msgs::Path>("test_path", 1, true);
    mode_pub = nh.advertise<std_msgs::String>("robot/odom_mode", 1, true);
    status_sub = nh.subscribe("controller/status", 10, &Fixture::onStatus, this);
    odom_sub = nh.subscribe("odom", 10, &Fixture::onOdom, this);
    cmd_sub = nh.subscribe("cmd_vel", 50, &Fixture::onCmd, this);
    teleop_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  }

  /// Spins until pred() holds or `timeout` [s] of ROS time passed.
  bool waitFor(const std::function<bool()>& pred, double timeout)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      ros::spinOnce();
      if (pred())
        return true;
      ros::WallDuration(0.01).sleep();
    }
    return pred();
  }

  void sendPath(const std::vector<std::array<double, 3>>& poses, const std::string& frame)
  {
    nav_msgs::Path p;
    p.header.frame_id = frame;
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
    path_pub.publish(p);
  }

  void onStatus(const explorer_msgs::ControllerStatus::ConstPtr& m)
  {
    status = m;
    if (m->state == explorer_msgs::ControllerStatus::TRACKING)
      max_xtrack = std::max(max_xtrack, std::fabs(m->cross_track_error));
  }
  void onOdom(const nav_msgs::Odometry::ConstPtr& m) { odom = m; }
  /// The controller's commands; the test's own (a teleop stand-in) are left out.
  void onCmd(const ros::MessageEvent<geometry_msgs::Twist const>& event)
  {
    if (event.getPublisherName() == ros::this_node::getName())
      return;
    const auto m = event.getConstMessage();
    cmd = m;
    ++cmd_count;
    finite_cmds = finite_cmds && std::isfinite(m->linear.x) && std::isfinite(m->angular.z);
  }
  bool inState(uint8_t s) const { return status && status->state == s; }

  ros::NodeHandle nh;
  ros::Publisher path_pub, mode_pub, teleop_pub;
  void odomMode(const std::string& m)
  {
    std_msgs::String s;
    s.data = m;
    mode_pub.publish(s);
  }
  ros::Subscriber status_sub, odom_sub, cmd_sub;
  explorer_msgs::ControllerStatus::ConstPtr status;
  nav_msgs::Odometry::ConstPtr odom;
  geometry_msgs::Twist::ConstPtr cmd;
  int cmd_count{0};
  bool finite_cmds{true};
  double max_xtrack{0.0};
};

Fixture* f = nullptr;
using Status = explorer_msgs::ControllerStatus;
}  // namespace

TEST(ControllerFollow, IdleAtStart)
{
  ASSERT_TRUE(f->waitFor([] { return f->status && f->odom; }, 20.0)) << "no status or odometry";
  EXPECT_EQ(f->status->state, Status::IDLE);
}

TEST(ControllerFollow, FollowsAPathToTheGoalPose)
{
  // 1 m straight, a quarter circle of radius 0.6 to the left, 0.8 m straight north.
  std::vector<std::array<double, 3>> path;
  for (double x = 0.0; x < 1.0; x += 0.05)
    path.push_back({x, 0.0, 0.0});
  for (double a = 0.0; a < M_PI / 2; a += 0.05 / 0.6)
    path.push_back({1.0 + 0.6 * std::sin(a), 0.6 - 0.6 * std::cos(a), a});
  for (double y = 0.6; y <= 1.4 + 1e-9; y += 0.05)
    path.push_back({1.6, y, M_PI / 2});
  f->max_xtrack = 0.0;
  const int cmds_before = f->cmd_count;
  f->sendPath(path, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::TRACKING); }, 10.0));
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::REACHED); }, 60.0))
      << "state " << (f->status ? int(f->status->state) : -1);
  f->waitFor([] { return false; }, 0.3);  // let the last odometry arrive
  const auto& p = f->odom->pose.pose;
  EXPECT_NEAR(p.position.x, 1.6, 0.08);
  EXPECT_NEAR(p.position.y, 1.4, 0.08);
  EXPECT_NEAR(2.0 * std::atan2(p.orientation.z, p.orientation.w), M_PI / 2, 0.15);
  EXPECT_LT(f->max_xtrack, 0.1);
  EXPECT_GT(f->cmd_count - cmds_before, 40);  // cmd_vel flowed at the control rate
  EXPECT_TRUE(f->finite_cmds);
  ASSERT_TRUE(f->cmd);
  EXPECT_EQ(f->cmd->linear.x, 0.0);
}

TEST(ControllerFollow, StopsBeforeTheWall)
{
  // A one-pose path through the fake robot's wall at x = 4: it turns, drives and stops short.
  f->sendPath({{5.0, 1.4, 0.0}}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::BLOCKED); }, 60.0))
      << "state " << (f->status ? int(f->status->state) : -1);
  EXPECT_NE(f->status->message.find("obstacle"), std::string::npos) << f->status->message;
  f->waitFor([] { return false; }, 1.0);
  EXPECT_TRUE(f->inState(Status::BLOCKED));
  const double x = f->odom->pose.pose.position.x;
  EXPECT_LT(x, 4.0 - 0.177);
  EXPECT_GT(x, 4.0 - 0.177 - 0.25);  // not absurdly early either
  EXPECT_EQ(f->cmd->linear.x, 0.0);
}

TEST(ControllerFollow, RefusesAPathInAnUnknownFrame)
{
  f->sendPath({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, "nowhere");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::FAILED); }, 10.0));
  EXPECT_NE(f->status->message.find("nowhere"), std::string::npos) << f->status->message;
  EXPECT_EQ(f->cmd->linear.x, 0.0);
}

TEST(ControllerFollow, StaleOrNonFiniteOdometryStops)
{
  f->sendPath({{1.0, 1.4, M_PI}}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::ROTATING) || f->inState(Status::TRACKING); }, 10.0));
  f->odomMode("pause");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::FAILED); }, 10.0));
  EXPECT_NE(f->status->message.find("odometry stale"), std::string::npos) << f->status->message;
  f->waitFor([] { return false; }, 0.2);
  EXPECT_EQ(f->cmd->linear.x, 0.0);
  EXPECT_EQ(f->cmd->angular.z, 0.0);
  f->odomMode("nan");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::FAILED) && f->status->message.find("non-finite") != std::string::npos; }, 10.0))
      << f->status->message;
  EXPECT_EQ(f->cmd->linear.x, 0.0);
  // Good odometry again: the same path goes on.
  f->odomMode("normal");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::ROTATING) || f->inState(Status::TRACKING); }, 10.0));
  EXPECT_TRUE(f->finite_cmds);
}

TEST(ControllerFollow, YieldsToAnotherCmdVelPublisherAndThenDrivesOn)
{
  f->sendPath({{2.0, 0.5, 0.0}}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::ROTATING) || f->inState(Status::TRACKING); }, 10.0));
  // A teleop node turns the robot for 2 s at 20 Hz (config/controller.yaml: override_timeout 2 s).
  geometry_msgs::Twist turn;
  turn.angular.z = 0.4;
  bool overridden = false;
  int controller_cmds_while_overridden = 0;
  std::string message;
  const ros::WallTime teleop_end = ros::WallTime::now() + ros::WallDuration(2.0);
  while (ros::ok() && ros::WallTime::now() < teleop_end)
  {
    f->teleop_pub.publish(turn);
    const int before = f->cmd_count;
    f->waitFor([] { return false; }, 0.05);
    if (overridden)
      controller_cmds_while_overridden += f->cmd_count - before;
    if (f->inState(Status::OVERRIDDEN))
    {
      overridden = true;
      message = f->status->message;
    }
  }
  EXPECT_TRUE(overridden) << "no OVERRIDDEN status while another node published cmd_vel";
  EXPECT_NE(message.find(ros::this_node::getName()), std::string::npos) << message;
  EXPECT_EQ(controller_cmds_while_overridden, 0) << "the controller fought the other publisher";
  // Quiet now: the controller waits out the timeout, then drives the same path on.
  const int before = f->cmd_count;
  f->waitFor([] { return false; }, 1.4);
  EXPECT_TRUE(f->inState(Status::OVERRIDDEN)) << "the override ended before its timeout";
  EXPECT_EQ(f->cmd_count, before) << "commands while the other publisher held the robot";
  ASSERT_TRUE(f->waitFor([] { return f->status && f->status->state != Status::OVERRIDDEN; }, 10.0));
  EXPECT_TRUE(f->inState(Status::ROTATING) || f->inState(Status::TRACKING) || f->inState(Status::REACHED))
      << "state " << int(f->status->state) << ": " << f->status->message;
  ASSERT_TRUE(f->waitFor([&] { return f->cmd_count > before + 10; }, 5.0)) << "the controller did not drive again";
  EXPECT_TRUE(f->finite_cmds);
}

TEST(ControllerFollow, EmptyPathStops)
{
  f->sendPath({{3.0, 1.4, 0.0}}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->status && f->status->state != Status::FAILED && f->status->state != Status::IDLE; }, 10.0));
  f->sendPath({}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::IDLE); }, 10.0));
  f->waitFor([] { return false; }, 0.3);
  EXPECT_EQ(f->cmd->linear.x, 0.0);
  EXPECT_EQ(f->cmd->angular.z, 0.0);
}

TEST(ControllerFollow, FrozenOdometryIsCaughtFromTheScanAndStops)
{
  ASSERT_TRUE(f->waitFor([] { return f->odom != nullptr; }, 5.0));
  // 1 m along x from where the robot stands, away from the wall at x = 4 when it is near it.
  const auto p = f->odom->pose.pose.position;
  const double dir = p.x < 2.4 ? 1.0 : -1.0;
  std::vector<std::array<double, 3>> path;
  for (int i = 0; i <= 20; ++i)
    path.push_back({p.x + dir * 0.05 * i, p.y, dir > 0 ? 0.0 : M_PI});
  f->sendPath(path, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::ROTATING) || f->inState(Status::TRACKING); }, 10.0));
  // The odometry (and its tf) now repeats its pose with fresh stamps; the robot moves on.
  f->odomMode("freeze");
  ASSERT_TRUE(f->waitFor(
      [] { return f->inState(Status::FAILED) && f->status->message.find("odometry frozen") != std::string::npos; },
      10.0))
      << "state " << (f->status ? int(f->status->state) : -1) << ": " << (f->status ? f->status->message : "");
  f->waitFor([] { return false; }, 0.3);
  EXPECT_EQ(f->cmd->linear.x, 0.0);
  EXPECT_EQ(f->cmd->angular.z, 0.0);
  EXPECT_TRUE(f->inState(Status::FAILED)) << "the stop did not hold";
  // Odometry back: after the hold (config/controller.yaml: 5 s) the controller drives on.
  f->odomMode("normal");
  ASSERT_TRUE(f->waitFor([] { return f->status && f->status->state != Status::FAILED; }, 10.0))
      << f->status->message;
  f->sendPath({}, "map");
  ASSERT_TRUE(f->waitFor([] { return f->inState(Status::IDLE); }, 10.0));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_controller_follow");
  Fixture fixture;
  f = &fixture;
  return RUN_ALL_TESTS();
}
