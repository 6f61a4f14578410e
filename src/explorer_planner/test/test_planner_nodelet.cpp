// rostest of PlannerNodelet: synthetic latched map + static tf; ~plan, ~path, the move_base action.
#include <actionlib/client/simple_action_client.h>
#include <explorer_msgs/ControllerStatus.h>
#include <explorer_msgs/PlanPath.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <thread>

namespace
{
/// 6 x 4 m, 5 cm cells, free inside a border wall, with a wall at x = 3 m from y = 0 to 3 m.
/// `origin_x` moves the whole map (the wall is then at origin_x + 3 m); `extra_width` cells widen
/// it on the right.
nav_msgs::OccupancyGrid syntheticMap(double origin_x = 0.0, unsigned extra_width = 0)
{
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = 0.05f;
  m.info.width = 120 + extra_width;
  m.info.height = 80;
  m.info.origin.position.x = origin_x;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(m.info.width * m.info.height, 0);
  for (unsigned y = 0; y < m.info.height; ++y)
    for (unsigned x = 0; x < m.info.width; ++x)
    {
      const bool border = x == 0 || y == 0 || x == m.info.width - 1 || y == m.info.height - 1;
      const bool wall = x >= 59 && x <= 61 && y < 60;
      if (border || wall)
        m.data[y * m.info.width + x] = 100;
    }
  return m;
}

geometry_msgs::PoseStamped pose(double x, double y, double yaw, const std::string& frame = "map")
{
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.orientation.z = std::sin(yaw / 2);
  p.pose.orientation.w = std::cos(yaw / 2);
  return p;
}

class PlannerNodeletTest : public testing::Test
{
protected:
  void SetUp() override
  {
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    map_pub_.publish(syntheticMap());
    path_sub_ = nh_.subscribe<nav_msgs::Path>("planner/path", 10, [this](const nav_msgs::Path::ConstPtr& p) {
      last_path_ = *p;
    });
    status_pub_ = nh_.advertise<explorer_msgs::ControllerStatus>("controller/status", 10);
    ASSERT_TRUE(ros::service::waitForService("planner/plan", ros::Duration(30.0)));
    client_ = nh_.serviceClient<explorer_msgs::PlanPath>("planner/plan");
  }

  /// Calls ~plan until the nodelet has the map (NO_MAP while the latched map is in flight).
  explorer_msgs::PlanPath callPlan(const explorer_msgs::PlanPath::Request& req)
  {
    explorer_msgs::PlanPath srv;
    srv.request = req;
    for (int i = 0; i < 100; ++i)
    {
      EXPECT_TRUE(client_.call(srv));
      if (srv.response.status != explorer_msgs::PlanPath::Request::NO_MAP)
        break;
      ros::Duration(0.1).sleep();
    }
    return srv;
  }

  ros::NodeHandle nh_;
  ros::Publisher map_pub_, status_pub_;
  ros::Subscriber path_sub_;
  ros::ServiceClient client_;
  nav_msgs::Path last_path_;
};

TEST_F(PlannerNodeletTest, PlanServiceAroundTheWall)
{
  explorer_msgs::PlanPath::Request req;
  req.start = pose(1.0, 1.0, 0.0);
  req.goal = pose(5.0, 1.0, 0.0);
  req.use_goal_heading = false;
  req.time_budget = 2.0;
  const auto srv = callPlan(req);
  ASSERT_EQ(srv.response.status, explorer_msgs::PlanPath::Request::SUCCESS) << srv.response.message;
  ASSERT_GT(srv.response.path.poses.size(), 10u);
  EXPECT_EQ(srv.response.path.header.frame_id, "map");
  const auto& last = srv.response.path.poses.back().pose.position;
  EXPECT_LT(std::hypot(last.x - 5.0, last.y - 1.0), 0.11);
  double max_y = 0.0;
  for (const auto& p : srv.response.path.poses)
    max_y = std::max(max_y, p.pose.position.y);
  EXPECT_GT(max_y, 3.0);  // around the wall's end
  EXPECT_GT(srv.response.stats.iterations, 0u);
  EXPECT_GT(srv.response.stats.final_length, 5.5);  // two legs of hypot(2, 2.2) at least
  EXPECT_EQ(srv.response.stats.status, explorer_msgs::PlanPath::Request::SUCCESS);
}

TEST_F(PlannerNodeletTest, TypedFailures)
{
  explorer_msgs::PlanPath::Request req;
  req.start = pose(1.0, 1.0, 0.0);
  req.goal = pose(3.0, 1.0, 0.0);  // inside the wall
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID);
  req.goal = pose(20.0, 1.0, 0.0);  // outside the map
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID);
  req.goal = pose(5.0, 1.0, 0.0);
  req.start = pose(3.0, 2.0, 0.0);  // start in the wall
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::START_INVALID);
  req.start = pose(1.0, 1.0, 0.0);
  req.start.pose.orientation.w = NAN;
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::START_INVALID);
  req.start = pose(1.0, 1.0, 0.0);
  req.time_budget = -1.0;
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::INVALID_REQUEST);
  // Empty start frame: the robot's pose from tf (1, 1).
  req.time_budget = 0.0;
  req.start = geometry_msgs::PoseStamped();
  const auto srv = callPlan(req);
  ASSERT_EQ(srv.response.status, explorer_msgs::PlanPath::Request::SUCCESS) << srv.response.message;
  EXPECT_NEAR(srv.response.path.poses.front().pose.position.x, 1.0, 1e-6);
  EXPECT_NEAR(srv.response.path.poses.front().pose.position.y, 1.0, 1e-6);
}

TEST_F(PlannerNodeletTest, MoveBaseActionPublishesPathAndFollowsControllerStatus)
{
  // Make sure the nodelet has the map.
  explorer_msgs::PlanPath::Request probe;
  probe.goal = pose(2.0, 1.0, 0.0);
  ASSERT_EQ(callPlan(probe).response.status, explorer_msgs::PlanPath::Request::SUCCESS);

  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> ac(nh_, "move_base", true);
  ASSERT_TRUE(ac.waitForServer(ros::Duration(30.0)));

  // A goal in the wall is aborted with a typed text.
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose = pose(3.0, 1.0, 0.0);
  ac.sendGoal(goal);
  ASSERT_TRUE(ac.waitForResult(ros::Duration(20.0)));
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(ac.getState().getText().find("GOAL_INVALID"), std::string::npos) << ac.getState().getText();

  // A valid goal: a path is published; the goal succeeds once the controller reports REACHED.
  ros::Duration(0.3).sleep();  // the empty path of the abort arrives first
  goal.target_pose = pose(5.0, 1.0, -M_PI / 2);
  ac.sendGoal(goal);
  ros::Time deadline = ros::Time::now() + ros::Duration(20.0);
  while (last_path_.poses.empty() && ros::Time::now() < deadline)
    ros::Duration(0.05).sleep();
  ASSERT_GT(last_path_.poses.size(), 10u);
  EXPECT_EQ(last_path_.header.frame_id, "map");
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ACTIVE);
  explorer_msgs::ControllerStatus status;
  status.header.stamp = ros::Time::now();
  // A status names the path it is about; one about another path (here: none) is ignored.
  status.state = explorer_msgs::ControllerStatus::REACHED;
  status_pub_.publish(status);
  ros::Duration(0.3).sleep();
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ACTIVE) << "a REACHED about another path counted";
  status.path_stamp = last_path_.header.stamp;
  status.state = explorer_msgs::ControllerStatus::TRACKING;
  status_pub_.publish(status);
  ros::Duration(0.3).sleep();
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ACTIVE);
  status.header.stamp = ros::Time::now();
  status.state = explorer_msgs::ControllerStatus::REACHED;
  deadline = ros::Time::now() + ros::Duration(10.0);
  while (!ac.getState().isDone() && ros::Time::now() < deadline)
  {
    status_pub_.publish(status);
    ros::Duration(0.1).sleep();
  }
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << ac.getState().getText();

  // BLOCKED from the controller aborts with a typed text and stops the robot (empty path).
  ac.sendGoal(goal);
  deadline = ros::Time::now() + ros::Duration(10.0);
  while (ac.getState() != actionlib::SimpleClientGoalState::ACTIVE && ros::Time::now() < deadline)
    ros::Duration(0.05).sleep();
  ros::Duration(0.2).sleep();
  while (last_path_.header.stamp <= status.path_stamp && ros::Time::now() < deadline)
    ros::Duration(0.05).sleep();
  status.path_stamp = last_path_.header.stamp;
  status.state = explorer_msgs::ControllerStatus::BLOCKED;
  status.message = "obstacle ahead";
  deadline = ros::Time::now() + ros::Duration(10.0);
  while (!ac.getState().isDone() && ros::Time::now() < deadline)
  {
    status.header.stamp = ros::Time::now();
    status_pub_.publish(status);
    ros::Duration(0.1).sleep();
  }
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(ac.getState().getText().find("BLOCKED"), std::string::npos) << ac.getState().getText();
  ros::Duration(0.3).sleep();
  EXPECT_TRUE(last_path_.poses.empty());
}
TEST_F(PlannerNodeletTest, MapsThatMoveGrowOrAreMalformed)
{
  explorer_msgs::PlanPath::Request req;  // from the robot's tf pose (1, 1)
  req.goal = pose(3.0, 1.0, 0.0);        // inside the wall of the first map
  ASSERT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID);

  // A grid whose data length is not width x height is dropped; the last good map is kept.
  nav_msgs::OccupancyGrid broken = syntheticMap();
  broken.data.resize(broken.data.size() / 2);
  map_pub_.publish(broken);
  ros::Duration(0.5).sleep();
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID)
      << "the malformed map was used, or the nodelet lost its map";

  // The map moves 0.5 m to the left and grows by 1 m on its right: its wall is now at x = 2.5 m,
  // and the goal at x = 3 m is free and reachable.
  map_pub_.publish(syntheticMap(-0.5, 20));
  explorer_msgs::PlanPath srv;
  for (int i = 0; i < 50; ++i)
  {
    srv = callPlan(req);
    if (srv.response.status == explorer_msgs::PlanPath::Request::SUCCESS)
      break;
    ros::Duration(0.1).sleep();
  }
  ASSERT_EQ(srv.response.status, explorer_msgs::PlanPath::Request::SUCCESS) << srv.response.message;
  EXPECT_NEAR(srv.response.path.poses.back().pose.position.x, 3.0, 1e-6);
  req.goal = pose(2.55, 1.0, 0.0);  // the moved wall
  EXPECT_EQ(callPlan(req).response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID);
  req.goal = pose(6.2, 1.0, 0.0);  // beyond the old map's right edge, inside the grown one
  srv = callPlan(req);
  EXPECT_EQ(srv.response.status, explorer_msgs::PlanPath::Request::SUCCESS) << srv.response.message;

  // Goals the action server cannot drive to are aborted with a typed text, not planned.
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> ac(nh_, "move_base", true);
  ASSERT_TRUE(ac.waitForServer(ros::Duration(30.0)));
  move_base_msgs::MoveBaseGoal goal;
  const auto expectAborted = [&](const geometry_msgs::PoseStamped& target, const std::string& why) {
    goal.target_pose = target;
    ac.sendGoal(goal);
    ASSERT_TRUE(ac.waitForResult(ros::Duration(20.0))) << why;
    EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ABORTED) << why << ": " << ac.getState().getText();
    EXPECT_NE(ac.getState().getText().find("GOAL_INVALID"), std::string::npos) << why << ": " << ac.getState().getText();
  };
  expectAborted(pose(std::nan(""), 1.0, 0.0), "a NaN goal");
  expectAborted(pose(1.0, 1.0, 0.0, "no_such_frame"), "a goal in a frame without a transform");
  expectAborted(pose(40.0, 1.0, 0.0), "a goal off the map");
  expectAborted(pose(2.55, 1.0, 0.0), "a goal in the moved wall");

  // Back to the first map: the planner still plans on it.
  map_pub_.publish(syntheticMap());
  req.goal = pose(3.0, 1.0, 0.0);
  for (int i = 0; i < 50 && srv.response.status != explorer_msgs::PlanPath::Request::GOAL_INVALID; ++i)
  {
    ros::Duration(0.1).sleep();
    srv = callPlan(req);
  }
  EXPECT_EQ(srv.response.status, explorer_msgs::PlanPath::Request::GOAL_INVALID);
}

TEST_F(PlannerNodeletTest, WhenTheClockGoesBackGoalsStillEndAndNewOnesAreTaken)
{
  // planner_time_jump.test: under /use_sim_time, this node's clock runs with wall time from 100 s
  // and goes back 90 s in the middle of a goal, as `rosbag play -l` or a restarted simulator does.
  // The controller's REACHED, stamped with the new time, still ends the goal: a status names its
  // path by the path's stamp, not by the clock.
  ASSERT_TRUE(ros::Time::isSimTime()) << "run by planner_time_jump.test, with /use_sim_time true";
  ros::Publisher clock_pub = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  std::atomic<double> base{100.0};
  std::atomic<double> since{ros::WallTime::now().toSec()};
  std::atomic<bool> ticking{true};
  std::thread ticker([&] {
    while (ticking && ros::ok())
    {
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(base + (ros::WallTime::now().toSec() - since));
      clock_pub.publish(c);
      ros::WallDuration(0.01).sleep();
    }
  });
  struct Stop
  {
    std::atomic<bool>& ticking;
    std::thread& ticker;
    ~Stop()
    {
      ticking = false;
      ticker.join();
    }
  } stop{ticking, ticker};
  auto waitWall = [](double seconds, const std::function<bool()>& done) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!done() && ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    return done();
  };
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> ac(nh_, "move_base", true);
  ASSERT_TRUE(waitWall(30.0, [&] { return ac.isServerConnected(); }));
  explorer_msgs::PlanPath::Request probe;
  probe.goal = pose(2.0, 1.0, 0.0);
  ASSERT_EQ(callPlan(probe).response.status, explorer_msgs::PlanPath::Request::SUCCESS);

  // A goal around the wall; its path is stamped near 100 s.
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose = pose(5.0, 1.0, 0.0);
  ac.sendGoal(goal);
  ASSERT_TRUE(waitWall(20.0, [&] { return !last_path_.poses.empty(); })) << "no path for the first goal";
  const ros::Time first = last_path_.header.stamp;
  EXPECT_GT(first.toSec(), 99.0);

  // The clock goes back to 10 s while the goal is active.
  base = 10.0;
  since = ros::WallTime::now().toSec();
  ros::WallDuration(0.5).sleep();
  explorer_msgs::ControllerStatus status;
  status.path_stamp = first;
  status.state = explorer_msgs::ControllerStatus::REACHED;
  EXPECT_TRUE(waitWall(10.0, [&] {
    status.header.stamp = ros::Time::now();
    status_pub_.publish(status);
    return ac.getState().isDone();
  }));
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << ac.getState().getText();
  EXPECT_LT(ros::Time::now().toSec(), 50.0) << "the clock did not go back";
  EXPECT_EQ(callPlan(probe).response.status, explorer_msgs::PlanPath::Request::SUCCESS) << "~plan after the jump";

  // A goal after the jump: its stamp (about 11 s) is older than the first goal's (100 s).
  // actionlib's SimpleActionServer recalled such a goal ("canceled because another goal was
  // received") until the clock passed 100 s again; the planner takes the last goal received. The
  // new path is stamped after the first one's (the controller tells paths apart by their stamps).
  goal.target_pose = pose(2.0, 3.5, 0.0);
  ac.sendGoal(goal);
  ASSERT_TRUE(waitWall(20.0, [&] { return !last_path_.poses.empty() && last_path_.header.stamp != first; }))
      << "no path for the goal after the jump; action state " << ac.getState().toString() << ": "
      << ac.getState().getText();
  const ros::Time second = last_path_.header.stamp;
  EXPECT_GT(second, first);
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::ACTIVE);
  status.path_stamp = second;
  EXPECT_TRUE(waitWall(10.0, [&] {
    status.header.stamp = ros::Time::now();
    status_pub_.publish(status);
    return ac.getState().isDone();
  }));
  EXPECT_EQ(ac.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << ac.getState().getText();
  EXPECT_LT(ros::Time::now().toSec(), 50.0) << "the clock passed the first goal's stamp again";
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_nodelet");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
