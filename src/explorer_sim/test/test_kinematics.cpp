#include <gtest/gtest.h>

#include "explorer_sim/diff_drive.h"

using explorer_core::Pose2D;
using explorer_sim::DiffDriveLimits;
using explorer_sim::DiffDriveRobot;
using explorer_sim::integrateArc;

TEST(Kinematics, StraightLine)
{
  const Pose2D q = integrateArc(Pose2D{1.0, 2.0, M_PI / 2}, 0.5, 0.0, 2.0);
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 3.0, 1e-12);
  EXPECT_NEAR(q.yaw, M_PI / 2, 1e-12);
}

TEST(Kinematics, HalfCircleIsExact)
{
  // v = 1 m/s, w = 1 rad/s: a circle of radius 1 centred at (0, 1); after pi s the robot is at (0, 2).
  const Pose2D q = integrateArc(Pose2D{0.0, 0.0, 0.0}, 1.0, 1.0, M_PI);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(q.yaw), M_PI, 1e-12);
}

TEST(Kinematics, ManySmallStepsEqualOneArc)
{
  const Pose2D start{0.3, -0.2, 0.7};
  Pose2D p = start;
  for (int i = 0; i < 1000; ++i)
    p = integrateArc(p, 0.4, -0.9, 0.001);
  const Pose2D q = integrateArc(start, 0.4, -0.9, 1.0);
  EXPECT_NEAR(p.x, q.x, 1e-12);
  EXPECT_NEAR(p.y, q.y, 1e-12);
  EXPECT_NEAR(p.yaw, q.yaw, 1e-12);
  // And the arc's analytic centre is kept at radius v / w.
  const double r = 0.4 / 0.9;
  const double cx = start.x + r * std::sin(start.yaw), cy = start.y - r * std::cos(start.yaw);
  EXPECT_NEAR(std::hypot(q.x - cx, q.y - cy), r, 1e-12);
}

TEST(Kinematics, TinyTurnRateMatchesTheArcLimit)
{
  const Pose2D a = integrateArc(Pose2D{0, 0, 0.2}, 0.5, 1e-12, 1.0);
  const Pose2D b = integrateArc(Pose2D{0, 0, 0.2}, 0.5, 1e-6, 1.0);
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
}

TEST(Kinematics, AccelerationAndSpeedLimits)
{
  DiffDriveLimits limits;
  limits.max_linear_velocity = 0.5;
  limits.max_angular_velocity = 2.0;
  limits.max_linear_acceleration = 1.0;
  limits.max_angular_acceleration = 3.0;
  DiffDriveRobot robot(limits);
  for (int i = 0; i < 10; ++i)
    robot.accelerate(10.0, -10.0, 0.01);
  EXPECT_NEAR(robot.linearVelocity(), 0.1, 1e-12);   // 1 m/s^2 for 0.1 s
  EXPECT_NEAR(robot.angularVelocity(), -0.3, 1e-12); // 3 rad/s^2 for 0.1 s
  for (int i = 0; i < 200; ++i)
    robot.accelerate(10.0, -10.0, 0.01);
  EXPECT_NEAR(robot.linearVelocity(), 0.5, 1e-12);
  EXPECT_NEAR(robot.angularVelocity(), -2.0, 1e-12);
  // Braking to a reverse command passes through zero at the same rate.
  for (int i = 0; i < 50; ++i)
    robot.accelerate(-0.2, 0.0, 0.01);
  EXPECT_NEAR(robot.linearVelocity(), 0.0, 1e-12);
  for (int i = 0; i < 100; ++i)
    robot.accelerate(-0.2, 0.0, 0.01);
  EXPECT_NEAR(robot.linearVelocity(), -0.2, 1e-12);
  EXPECT_NEAR(robot.angularVelocity(), 0.0, 1e-12);
  robot.stop();
  EXPECT_EQ(robot.linearVelocity(), 0.0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
