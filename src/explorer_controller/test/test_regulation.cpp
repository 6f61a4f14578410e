// Table tests of the controller's pure maths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "explorer_controller/regulation.h"

using namespace explorer_controller;

TEST(Regulation, AdaptiveLookahead)
{
  struct Row
  {
    double v, t, lo, hi, expected;
  };
  const Row rows[] = {{0.0, 1.2, 0.25, 0.9, 0.25}, {0.3, 1.2, 0.25, 0.9, 0.36}, {-0.3, 1.2, 0.25, 0.9, 0.36},
                      {1.0, 1.2, 0.25, 0.9, 0.9},  {0.5, 0.0, 0.25, 0.9, 0.25}};
  for (const Row& r : rows)
    EXPECT_NEAR(adaptiveLookahead(r.v, r.t, r.lo, r.hi), r.expected, 1e-12) << r.v;
}

TEST(Regulation, CurvatureToPoint)
{
  struct Row
  {
    double x, y, expected;
  };
  // Straight ahead: 0; on the unit circle to the left: a point at (1, 1) gives kappa = 1.
  const Row rows[] = {{1.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {1.0, -1.0, -1.0}, {0.0, 2.0, 1.0},
                      {0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {0.3, 0.4, 2.0 * 0.4 / 0.25}};
  for (const Row& r : rows)
    EXPECT_NEAR(curvatureToPoint(r.x, r.y), r.expected, 1e-12) << r.x << "," << r.y;
  // The arc through the point really is a circle of that curvature through the origin, tangent to +x.
  const double k = curvatureToPoint(0.5, 0.2);
  const double R = 1.0 / k;
  EXPECT_NEAR(std::hypot(0.5, 0.2 - R), R, 1e-12);
}

TEST(Regulation, CurvatureSpeedScale)
{
  EXPECT_DOUBLE_EQ(curvatureSpeedScale(0.0, 0.9), 1.0);
  EXPECT_DOUBLE_EQ(curvatureSpeedScale(1.0, 0.9), 1.0);      // radius 1 >= 0.9
  EXPECT_NEAR(curvatureSpeedScale(2.0, 0.9), 0.5 / 0.9, 1e-12);  // radius 0.5
  EXPECT_NEAR(curvatureSpeedScale(-2.0, 0.9), 0.5 / 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(curvatureSpeedScale(10.0, 0.0), 1.0);  // regulation off
}

TEST(Regulation, HeadingAndProximityScales)
{
  EXPECT_DOUBLE_EQ(headingSpeedScale(0.0, 1.2), 1.0);
  EXPECT_NEAR(headingSpeedScale(0.6, 1.2), 0.5, 1e-12);
  EXPECT_NEAR(headingSpeedScale(-0.6, 1.2), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(headingSpeedScale(2.0, 1.2), 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  // The arc closes in on an obstacle by >= approach: clearance ahead / slowdown clearance.
  EXPECT_NEAR(proximitySpeedScale(0.3, 0.1, 0.25, 0.02), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(proximitySpeedScale(0.3, -0.1, 0.25, 0.02), 0.0);
  EXPECT_DOUBLE_EQ(proximitySpeedScale(1.2, 1.0, 0.25, 0.02), 1.0);  // closing in, but far
  EXPECT_NEAR(proximitySpeedScale(inf, 0.1, 0.25, 0.02), 0.4, 1e-12);  // only reached by the sweep
  // A wall the robot drives along (ahead == now) or leaves behind (ahead > now): no slowdown.
  EXPECT_DOUBLE_EQ(proximitySpeedScale(0.03, 0.03, 0.25, 0.02), 1.0);
  EXPECT_DOUBLE_EQ(proximitySpeedScale(0.03, 0.2, 0.25, 0.02), 1.0);
  EXPECT_DOUBLE_EQ(proximitySpeedScale(inf, inf, 0.25, 0.02), 1.0);
  // Closing in by half the approach: half-way between 1 and the full slowdown (noise does not jump).
  EXPECT_NEAR(proximitySpeedScale(0.11, 0.1, 0.25, 0.02), 1.0 - 0.5 * 0.6, 1e-12);
  EXPECT_NEAR(proximitySpeedScale(0.11, 0.1, 0.25, 0.0), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(proximitySpeedScale(0.3, 0.1, 0.0, 0.02), 1.0);  // slowdown off
}

TEST(Regulation, BrakingAndApproach)
{
  EXPECT_DOUBLE_EQ(brakingSpeed(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(brakingSpeed(-1.0, 1.0), 0.0);
  EXPECT_NEAR(brakingSpeed(0.045, 1.0), 0.3, 1e-12);
  // Far from the goal: cruise; half-way through the approach: half cruise; at the goal: the floor.
  EXPECT_DOUBLE_EQ(approachSpeedLimit(5.0, 0.4, 0.3, 0.05, 1.0), 0.3);
  EXPECT_NEAR(approachSpeedLimit(0.2, 0.4, 0.3, 0.05, 1.0), 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(approachSpeedLimit(0.0, 0.4, 0.3, 0.05, 1.0), 0.05);
  // A weak brake limits it further: sqrt(2 * 0.1 * 0.2) = 0.2 > 0.15, sqrt(2 * 0.01 * 0.2) = 0.063.
  EXPECT_NEAR(approachSpeedLimit(0.2, 0.4, 0.3, 0.05, 0.01), std::sqrt(0.004), 1e-12);
}

TEST(Regulation, RateLimitAndRotate)
{
  EXPECT_DOUBLE_EQ(rateLimit(1.0, 0.0, 1.0, 0.05), 0.05);
  EXPECT_DOUBLE_EQ(rateLimit(-1.0, 0.0, 1.0, 0.05), -0.05);
  EXPECT_DOUBLE_EQ(rateLimit(0.02, 0.0, 1.0, 0.05), 0.02);
  // Large error: max rate with the sign of the error; small error: the floor; in between: gain * error.
  EXPECT_DOUBLE_EQ(rotateCommand(3.0, 2.0, 0.25, 1.5, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(rotateCommand(-3.0, 2.0, 0.25, 1.5, 3.0), -1.5);
  EXPECT_NEAR(rotateCommand(0.5, 2.0, 0.25, 1.5, 3.0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(rotateCommand(0.05, 2.0, 0.25, 1.5, 3.0), 0.25);
  // Very close to the target the stopping limit sqrt(2 * 3 * 0.01) wins over the floor.
  EXPECT_NEAR(rotateCommand(0.01, 2.0, 0.25, 1.5, 3.0), std::sqrt(0.06), 1e-12);
  // Limited so the turn can stop within the remaining angle: sqrt(2 * 0.5 * 0.5) = 0.707 < 1.0.
  EXPECT_NEAR(rotateCommand(0.5, 2.0, 0.25, 1.5, 0.5), std::sqrt(0.5), 1e-12);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
