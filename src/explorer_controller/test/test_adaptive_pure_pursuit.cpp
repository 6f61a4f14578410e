// The controller's state machine and command limits, one cycle at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "explorer_controller/adaptive_pure_pursuit.h"

using namespace explorer_controller;
using explorer_core::Pose2D;

namespace
{
std::vector<Pose2D> line(double length)
{
  std::vector<Pose2D> p;
  for (double x = 0.0; x <= length + 1e-9; x += 0.1)
    p.push_back(Pose2D{x, 0.0, 0.0});
  return p;
}
}  // namespace

TEST(AdaptivePurePursuit, RefusesBadParams)
{
  ControllerParams p;
  p.min_lookahead = 2.0;
  try
  {
    AdaptivePurePursuit c(p);
    FAIL() << "accepted min_lookahead > max_lookahead";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("min_lookahead"), std::string::npos) << e.what();
  }
  p = ControllerParams{};
  p.desired_linear_velocity = 0.8;  // above max_linear_velocity 0.5
  EXPECT_NE(p.validate().find("desired_linear_velocity"), std::string::npos);
  p = ControllerParams{};
  p.robot_radius = NAN;
  EXPECT_NE(p.validate().find("robot_radius"), std::string::npos);
  EXPECT_TRUE(ControllerParams{}.validate().empty()) << ControllerParams{}.validate();
}

TEST(AdaptivePurePursuit, IdleWithoutPathAndAfterAnEmptyOne)
{
  AdaptivePurePursuit c{ControllerParams{}};
  auto out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::IDLE);
  EXPECT_EQ(out.linear, 0.0);
  std::string why;
  ASSERT_TRUE(c.setPath(line(2.0), Pose2D{}, &why));
  EXPECT_FALSE(c.setPath({}, Pose2D{}, &why));
  out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::IDLE);
  EXPECT_EQ(out.linear, 0.0);
  EXPECT_EQ(out.angular, 0.0);
}

TEST(AdaptivePurePursuit, NonFinitePoseStopsButKeepsThePath)
{
  AdaptivePurePursuit c{ControllerParams{}};
  ASSERT_TRUE(c.setPath(line(2.0), Pose2D{}, nullptr));
  for (int i = 0; i < 20; ++i)
    c.compute(Pose2D{0.0, 0.0, 0.0}, {}, 0.05);
  auto out = c.compute(Pose2D{NAN, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::FAILED);
  EXPECT_EQ(out.linear, 0.0);
  EXPECT_EQ(out.angular, 0.0);
  EXPECT_NE(out.message.find("not finite"), std::string::npos);
  // Recovers with the next finite pose, ramping up from zero.
  out = c.compute(Pose2D{0.0, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING);
  EXPECT_NEAR(out.linear, 0.05, 1e-9);  // one acceleration step
  // NaN dt and NaN scan points never produce a wild command.
  out = c.compute(Pose2D{0.0, 0.0, 0.0}, {Point2{NAN, NAN}}, NAN);
  EXPECT_TRUE(std::isfinite(out.linear) && std::isfinite(out.angular));
  EXPECT_LE(out.linear, c.params().max_linear_velocity);
}

// Finding 8 of docs/RELIABILITY.md (fuzz_path_tracker): a finite robot pose of absurd size (a
// broken transform) made the squared distances overflow and the angular command NaN.
TEST(AdaptivePurePursuit, AbsurdlyFarPoseStopsButKeepsThePath)
{
  AdaptivePurePursuit c{ControllerParams{}};
  ASSERT_TRUE(c.setPath(line(2.0), Pose2D{}, nullptr));
  const std::vector<Point2> scan{{1e140, 2.0}, {-4.9e38, -2.6}, {0.9, 2.5}};
  for (int i = 0; i < 5; ++i)
    c.compute(Pose2D{0.0, 0.0, 0.0}, scan, 0.03);
  auto out = c.compute(Pose2D{1.4154294906925409e+65, 1.699924044503126e+308, -3.3305413092482073e+102}, scan, 0.03);
  EXPECT_EQ(out.state, ControllerState::FAILED);
  EXPECT_EQ(out.linear, 0.0);
  EXPECT_EQ(out.angular, 0.0);
  EXPECT_NE(out.message.find("1000 km"), std::string::npos) << out.message;
  out = c.compute(Pose2D{2e6, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::FAILED) << "2000 km from the origin";
  out = c.compute(Pose2D{0.0, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING);
  EXPECT_TRUE(std::isfinite(out.linear) && std::isfinite(out.angular));
}

TEST(AdaptivePurePursuit, CommandsRespectTheLimits)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  // A tight zig-zag from a bad start; check every command against the limits.
  std::vector<Pose2D> path;
  for (int i = 0; i <= 40; ++i)
    path.push_back(Pose2D{0.1 * i, (i / 5) % 2 ? 0.3 : -0.3, 0.0});
  ASSERT_TRUE(c.setPath(path, Pose2D{}, nullptr));
  Pose2D pose{0.0, 0.2, 0.5};
  double v_prev = 0.0, w_prev = 0.0;
  for (int k = 0; k < 400; ++k)
  {
    const auto out = c.compute(pose, {}, 0.05);
    ASSERT_LE(out.linear, p.max_linear_velocity + 1e-12);
    ASSERT_GE(out.linear, 0.0);
    ASSERT_LE(std::fabs(out.angular), p.max_angular_velocity + 1e-12);
    ASSERT_LE(out.linear - v_prev, p.max_linear_acceleration * 0.05 + 1e-12);
    if (out.state == ControllerState::TRACKING || out.state == ControllerState::ROTATING)
    {
      ASSERT_LE(std::fabs(out.angular - w_prev), p.max_angular_acceleration * 0.05 + 1e-12);
    }
    v_prev = out.linear;
    w_prev = out.angular;
    pose.x += out.linear * 0.05 * std::cos(pose.yaw);
    pose.y += out.linear * 0.05 * std::sin(pose.yaw);
    pose.yaw += out.angular * 0.05;
  }
}

TEST(AdaptivePurePursuit, OnePosePathIsDrivenTo)
{
  ControllerParams p;
  p.use_goal_yaw = false;
  AdaptivePurePursuit c(p);
  ASSERT_TRUE(c.setPath({Pose2D{1.0, 0.0, 0.0}}, Pose2D{}, nullptr));
  Pose2D pose;
  ControlOutput out;
  for (int k = 0; k < 200 && out.state != ControllerState::REACHED; ++k)
  {
    out = c.compute(pose, {}, 0.05);
    pose.x += out.linear * 0.05;
  }
  EXPECT_EQ(out.state, ControllerState::REACHED);
  EXPECT_NEAR(pose.x, 1.0, p.xy_goal_tolerance);
  EXPECT_EQ(out.linear, 0.0);
  // REACHED holds: zero until a new path.
  out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::REACHED);
  EXPECT_EQ(out.linear, 0.0);
}

TEST(AdaptivePurePursuit, BlockedThenResumesWhenClearOrWithANewPath)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  ASSERT_TRUE(c.setPath(line(3.0), Pose2D{}, nullptr));
  // A point right in front of the robot's edge.
  const std::vector<Point2> obstacle{Point2{p.robot_radius + 0.05, 0.0}};
  auto out = c.compute(Pose2D{}, obstacle, 0.05);
  EXPECT_EQ(out.state, ControllerState::BLOCKED);
  EXPECT_EQ(out.linear, 0.0);
  EXPECT_NE(out.message.find("obstacle"), std::string::npos);
  out = c.compute(Pose2D{}, obstacle, 0.05);
  EXPECT_EQ(out.state, ControllerState::BLOCKED);
  out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING);
  EXPECT_GT(out.linear, 0.0);
  // A new path always restarts tracking.
  c.compute(Pose2D{}, obstacle, 0.05);
  ASSERT_EQ(c.state(), ControllerState::BLOCKED);
  ASSERT_TRUE(c.setPath(line(3.0), Pose2D{}, nullptr));
  EXPECT_EQ(c.state(), ControllerState::TRACKING);
}

TEST(AdaptivePurePursuit, StandingRobotTurnsToAPathLeavingAskewBeforeDriving)
{
  // An escape move: a wall runs along the robot's left side, 2 cm from its edge, and the path
  // leaves it at 0.6 rad to the right. Pure pursuit alone would start on an arc tangent to the
  // wall (below the turn-in-place threshold), approach it and block; the robot turns in place to
  // the path's heading first (a disc sweeps nothing new when it turns).
  ControllerParams p;
  AdaptivePurePursuit c(p);
  const double wall_y = p.robot_radius + 0.02;
  std::vector<Point2> wall;  // world points (the robot starts at the origin facing +x)
  for (double x = -1.0; x <= 1.0; x += 0.02)
    wall.push_back(Point2{x, wall_y});
  const double dir = -0.6;
  std::vector<Pose2D> away;
  for (double d = 0.0; d <= 0.3 + 1e-9; d += 0.05)
    away.push_back(Pose2D{d * std::cos(dir), d * std::sin(dir), dir});
  ASSERT_TRUE(c.setPath(away, Pose2D{}, nullptr));
  Pose2D robot;
  ControlOutput out;
  bool blocked = false, rotated_first = false;
  for (int k = 0; k < 400 && out.state != ControllerState::REACHED; ++k)
  {
    std::vector<Point2> seen;  // the wall in the robot frame
    const double cy = std::cos(robot.yaw), sy = std::sin(robot.yaw);
    for (const auto& w : wall)
      seen.push_back(Point2{cy * (w.x - robot.x) + sy * (w.y - robot.y), -sy * (w.x - robot.x) + cy * (w.y - robot.y)});
    out = c.compute(robot, seen, 0.05);
    if (k == 0)
      rotated_first = out.state == ControllerState::ROTATING && out.linear == 0.0;
    blocked = blocked || out.state == ControllerState::BLOCKED;
    robot.x += out.linear * std::cos(robot.yaw) * 0.05;
    robot.y += out.linear * std::sin(robot.yaw) * 0.05;
    robot.yaw = explorer_core::normalizeAngle(robot.yaw + out.angular * 0.05);
  }
  EXPECT_TRUE(rotated_first);
  EXPECT_FALSE(blocked);
  EXPECT_EQ(out.state, ControllerState::REACHED);
  EXPECT_NEAR(robot.x, 0.3 * std::cos(dir), 0.06);
  EXPECT_NEAR(robot.y, 0.3 * std::sin(dir), 0.06);
}

TEST(AdaptivePurePursuit, AMovingRobotDoesNotStopToAlignWithANewPath)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  ASSERT_TRUE(c.setPath(line(5.0), Pose2D{}, nullptr));
  ControlOutput out;
  for (int k = 0; k < 40; ++k)
    out = c.compute(Pose2D{}, {}, 0.05);
  ASSERT_GT(out.linear, 0.2);
  // A new path from here, rooted at a heading 0.6 rad off: the robot keeps driving.
  std::vector<Pose2D> turn;
  for (double d = 0.0; d <= 3.0; d += 0.1)
    turn.push_back(Pose2D{d * std::cos(0.6), d * std::sin(0.6), 0.6});
  ASSERT_TRUE(c.setPath(turn, Pose2D{}, nullptr));
  out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING) << "no turn in place";
  EXPECT_GT(out.linear, 0.0);
}

namespace
{
/// The obstacle points (map frame) as the lidar gives them, in the robot's frame; `least` is
/// lowered to the nearest one's distance from the robot's centre.
std::vector<Point2> seenFrom(const Pose2D& robot, const std::vector<Point2>& points, double& least)
{
  std::vector<Point2> seen;
  const double cy = std::cos(robot.yaw), sy = std::sin(robot.yaw);
  for (const auto& j : points)
  {
    seen.push_back(Point2{cy * (j.x - robot.x) + sy * (j.y - robot.y), -sy * (j.x - robot.x) + cy * (j.y - robot.y)});
    least = std::min(least, std::hypot(j.x - robot.x, j.y - robot.y));
  }
  return seen;
}

/// A robot standing 0.5 m before a door 0.44 m wide (jambs 4.3 cm beyond its radius, 0.4 m deep)
/// follows a path through its middle that turns left with a 0.2 m radius 0.1 m before the door's
/// end. Returns whether it reached the path's end without BLOCKED, and the least distance of its
/// centre to a jamb point.
bool driveThroughADoorIntoALeftTurn(const ControllerParams& p, double& least_distance, double jamb_y = 0.22)
{
  AdaptivePurePursuit c(p);
  std::vector<Pose2D> path;
  const double r = 0.2;
  for (double x = -0.5; x < 0.1; x += 0.05)
    path.push_back(Pose2D{x, 0.0, 0.0});
  for (double a = 0.0; a < M_PI / 2; a += 0.05 / r)
    path.push_back(Pose2D{0.1 + r * std::sin(a), r - r * std::cos(a), a});
  for (double y = r; y <= 1.5 + 1e-9; y += 0.05)
    path.push_back(Pose2D{0.1 + r, y, M_PI / 2});
  std::vector<Point2> jambs;
  for (double x = -0.3; x <= 0.1 + 1e-9; x += 0.01)
  {
    jambs.push_back(Point2{x, jamb_y});
    jambs.push_back(Point2{x, -jamb_y});
  }
  Pose2D robot{-0.5, 0.0, 0.0};
  EXPECT_TRUE(c.setPath(path, robot, nullptr));
  ControlOutput out;
  least_distance = 1e9;
  for (int k = 0; k < 1200 && out.state != ControllerState::REACHED; ++k)
  {
    out = c.compute(robot, seenFrom(robot, jambs, least_distance), 0.05);
    if (out.state == ControllerState::BLOCKED)
      return false;
    robot.x += out.linear * std::cos(robot.yaw) * 0.05;
    robot.y += out.linear * std::sin(robot.yaw) * 0.05;
    robot.yaw = explorer_core::normalizeAngle(robot.yaw + out.angular * 0.05);
  }
  return out.state == ControllerState::REACHED;
}
}  // namespace

TEST(AdaptivePurePursuit, ALeftTurnRightAfterADoorIsDrivenByFollowingThePathCloser)
{
  // Pure pursuit's arc to a carrot on the turn cuts the corner into the left jamb; a nearer carrot
  // follows the path, which clears the jambs.
  ControllerParams p;
  double least = 0.0;
  EXPECT_TRUE(driveThroughADoorIntoALeftTurn(p, least));
  EXPECT_GE(least, p.robot_radius + p.collision_margin - 0.005);
  // Without the nearer carrots (and without creeping) the robot stops in the door.
  p.blocked_min_lookahead = p.max_lookahead;
  p.recovery_collision_margin = p.collision_margin;
  EXPECT_FALSE(driveThroughADoorIntoALeftTurn(p, least));
}

TEST(AdaptivePurePursuit, ADoorNarrowerThanTheMarginIsCreptThroughWithTheRecoveryMargin)
{
  // Jambs 2.3 cm beyond the robot's radius: inside collision_margin even on the path's centre
  // line (a 0.5 m door that the planner passes with its narrow margin). The robot creeps through
  // at the recovery speed, keeping recovery_collision_margin.
  ControllerParams p;
  double least = 0.0;
  const double jamb = p.robot_radius + 0.023;
  EXPECT_TRUE(driveThroughADoorIntoALeftTurn(p, least, jamb));
  EXPECT_GE(least, p.robot_radius + p.recovery_collision_margin - 0.005);
  p.recovery_collision_margin = p.collision_margin;
  EXPECT_FALSE(driveThroughADoorIntoALeftTurn(p, least, jamb));
}

TEST(AdaptivePurePursuit, OffCentreInANarrowDoorTheArcIsStraightenedPastTheJamb)
{
  // doors_a: a 0.5 m door in a one-cell wall (jambs 7.3 cm beyond the Kobuki's radius). The
  // planner's path keeps its narrow margin to the jamb cells' centres, not their surfaces, so it may
  // run 5 cm right of the door's middle, and it turns right at the door. The arc to a carrot on the
  // turn, or to a nearer one, swings the disc into the right jamb; the straight arc clears it. The
  // robot used to stop there BLOCKED, every time, until the goals beyond the door were given up.
  ControllerParams p;
  const double py = -0.05;  // the path, 5 cm right of the middle
  std::vector<Pose2D> path;
  const double r = 0.2;
  for (double x = -0.6; x < 0.0; x += 0.05)
    path.push_back(Pose2D{x, py, 0.0});
  for (double a = 0.0; a < M_PI / 2; a += 0.05 / r)
    path.push_back(Pose2D{r * std::sin(a), py - (r - r * std::cos(a)), -a});
  for (double y = py - r; y >= -1.5 - 1e-9; y -= 0.05)
    path.push_back(Pose2D{r, y, -M_PI / 2});
  std::vector<Point2> jambs;  // the wall's cells beside the door, y = +-0.25 m, x = -0.025..0.025 m
  for (double x = -0.025; x <= 0.025 + 1e-9; x += 0.01)
    for (double y = 0.25; y <= 1.0; y += 0.05)
    {
      jambs.push_back(Point2{x, y});
      jambs.push_back(Point2{x, -y});
    }
  Pose2D robot{-0.15, py, 0.0};
  AdaptivePurePursuit c(p);
  ASSERT_TRUE(c.setPath(path, Pose2D{-0.6, py, 0.0}, nullptr));
  ControlOutput out;
  double least = 1e9;
  bool passed = false;
  for (int k = 0; k < 600 && !passed; ++k)
  {
    out = c.compute(robot, seenFrom(robot, jambs, least), 0.05);
    ASSERT_NE(out.state, ControllerState::BLOCKED) << out.message << " at (" << robot.x << ", " << robot.y << ")";
    robot.x += out.linear * std::cos(robot.yaw) * 0.05;
    robot.y += out.linear * std::sin(robot.yaw) * 0.05;
    robot.yaw = explorer_core::normalizeAngle(robot.yaw + out.angular * 0.05);
    passed = robot.x > 0.025 + p.robot_radius;  // the disc is past the jambs
  }
  EXPECT_TRUE(passed) << "stopped at (" << robot.x << ", " << robot.y << ")";
  // Within the recovery margin by at most the few millimetres that the angular rate limit lets
  // the turn run on into the straightened arc; never into the jamb.
  EXPECT_GE(least, p.robot_radius + p.recovery_collision_margin - 0.002);
}

TEST(AdaptivePurePursuit, AWallAlongsideDoesNotSlowItButAnObstacleTheArcClosesInOnDoes)
{
  ControllerParams p;
  const auto settle = [&](const std::vector<Point2>& seen) {
    AdaptivePurePursuit c(p);
    EXPECT_TRUE(c.setPath(line(5.0), Pose2D{}, nullptr));
    ControlOutput out;
    for (int k = 0; k < 40; ++k)
      out = c.compute(Pose2D{}, seen, 0.05);
    EXPECT_EQ(out.state, ControllerState::TRACKING);
    return out;
  };
  // A parallel wall 4 cm from the robot's edge (a passage driven at the planner's narrow margin).
  std::vector<Point2> wall;
  for (int i = -50; i < 150; ++i)
    wall.push_back(Point2{0.02 * i, p.robot_radius + 0.04});
  ControlOutput out = settle(wall);
  EXPECT_NEAR(out.clearance, 0.04, 1e-9);
  EXPECT_NEAR(out.linear, p.desired_linear_velocity, 1e-9);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kCruise);
  // A jamb 0.4 m ahead that the robot will pass at half the slowdown clearance: half the speed.
  const double pass = 0.5 * p.obstacle_slowdown_clearance;
  out = settle({Point2{0.4, p.robot_radius + pass}});
  EXPECT_NEAR(out.linear, 0.5 * p.desired_linear_velocity, 1e-9);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kProximity);
  // The same jamb behind the robot: no slowdown.
  out = settle({Point2{-0.4, p.robot_radius + pass}});
  EXPECT_NEAR(out.linear, p.desired_linear_velocity, 1e-9);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kCruise);
}

TEST(AdaptivePurePursuit, TheStatusNamesWhatSetTheSpeed)
{
  ControllerParams p;
  // From rest: the acceleration limit; then cruise on a straight line.
  AdaptivePurePursuit c(p);
  ASSERT_TRUE(c.setPath(line(5.0), Pose2D{}, nullptr));
  ControlOutput out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kAcceleration);
  EXPECT_NEAR(out.linear, p.max_linear_acceleration * 0.05, 1e-9);
  for (int k = 0; k < 40; ++k)
    out = c.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kCruise);
  EXPECT_STREQ(toString(out.speed_limit), "cruise");
  // The last stretch before the goal.
  for (int k = 0; k < 40; ++k)
    out = c.compute(Pose2D{4.85, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kApproach);
  EXPECT_LT(out.linear, p.desired_linear_velocity);
  // A circle tighter than regulated_min_radius, driven on it.
  const double r = 0.5 * p.regulated_min_radius;
  std::vector<Pose2D> circle;
  for (double a = 0.0; a < 3.0; a += 0.02)
    circle.push_back(Pose2D{r * std::sin(a), r * (1.0 - std::cos(a)), a});
  AdaptivePurePursuit turn(p);
  ASSERT_TRUE(turn.setPath(circle, Pose2D{}, nullptr));
  for (int k = 0; k < 40; ++k)
    out = turn.compute(Pose2D{}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::TRACKING);
  EXPECT_EQ(out.speed_limit, SpeedLimit::kCurvature);
  EXPECT_LT(out.linear, p.desired_linear_velocity);
  // Not tracking: none.
  AdaptivePurePursuit idle(p);
  EXPECT_EQ(idle.compute(Pose2D{}, {}, 0.05).speed_limit, SpeedLimit::kNone);
}

TEST(AdaptivePurePursuit, FinalTurnDoesNotFlipBackToDriving)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  auto path = line(1.0);
  path.back().yaw = M_PI / 2;
  ASSERT_TRUE(c.setPath(path, Pose2D{}, nullptr));
  // At the goal position (within tolerance): final turn.
  auto out = c.compute(Pose2D{0.97, 0.0, 0.0}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::FINAL_TURN);
  EXPECT_EQ(out.linear, 0.0);
  EXPECT_GT(out.angular, 0.0);
  // Even if the robot is then pushed outside the position tolerance, it keeps turning.
  out = c.compute(Pose2D{0.9, 0.02, 0.5}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::FINAL_TURN);
  EXPECT_EQ(out.linear, 0.0);
  out = c.compute(Pose2D{0.9, 0.02, M_PI / 2 - 0.05}, {}, 0.05);
  EXPECT_EQ(out.state, ControllerState::REACHED);
  EXPECT_EQ(out.angular, 0.0);
}

TEST(AdaptivePurePursuit, StatesMatchTheStatusMessageValues)
{
  // explorer_msgs/ControllerStatus: IDLE 0, TRACKING 1, ROTATING 2, FINAL_TURN 3, REACHED 4, BLOCKED 5, FAILED 6.
  EXPECT_EQ(static_cast<int>(ControllerState::IDLE), 0);
  EXPECT_EQ(static_cast<int>(ControllerState::TRACKING), 1);
  EXPECT_EQ(static_cast<int>(ControllerState::ROTATING), 2);
  EXPECT_EQ(static_cast<int>(ControllerState::FINAL_TURN), 3);
  EXPECT_EQ(static_cast<int>(ControllerState::REACHED), 4);
  EXPECT_EQ(static_cast<int>(ControllerState::BLOCKED), 5);
  EXPECT_EQ(static_cast<int>(ControllerState::FAILED), 6);
  EXPECT_STREQ(toString(ControllerState::FINAL_TURN), "FINAL_TURN");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
