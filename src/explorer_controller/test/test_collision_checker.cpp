// Swept-disc check against lidar points and a map.
#include <gtest/gtest.h>

#include <cmath>

#include "explorer_controller/collision_checker.h"

using explorer_controller::arcPose;
using explorer_controller::CollisionChecker;
using explorer_controller::Point2;
using explorer_core::Pose2D;

namespace
{
constexpr double kR = 0.177;
constexpr double kDisc = 0.207;  // radius + margin

std::vector<Point2> wallAt(double x, double y0, double y1)
{
  std::vector<Point2> pts;
  for (double y = y0; y <= y1 + 1e-9; y += 0.01)
    pts.push_back(Point2{x, y});
  return pts;
}
}  // namespace

TEST(ArcPose, StraightAndQuarterCircle)
{
  const Pose2D a = arcPose(0.0, 1.0);
  EXPECT_NEAR(a.x, 1.0, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  const Pose2D q = arcPose(2.0, M_PI / 4.0);  // quarter of a circle of radius 0.5
  EXPECT_NEAR(q.x, 0.5, 1e-12);
  EXPECT_NEAR(q.y, 0.5, 1e-12);
  EXPECT_NEAR(q.yaw, M_PI / 2.0, 1e-12);
}

TEST(CollisionChecker, WallAheadIsHitAtTheRightDistance)
{
  CollisionChecker c;
  const auto r = c.check(Pose2D{}, 0.0, 1.0, 0.01, kDisc, kR, wallAt(0.8, -0.5, 0.5), false);
  ASSERT_TRUE(r.collision);
  // The disc front touches x = 0.8 when its centre reaches 0.8 - 0.207.
  EXPECT_NEAR(r.contact_distance, 0.8 - kDisc, 0.011);
  EXPECT_NEAR(r.clearance, 0.8 - kR, 1e-9);
}

TEST(CollisionChecker, WallBeyondTheHorizonOrBesideIsNoCollision)
{
  CollisionChecker c;
  EXPECT_FALSE(c.check(Pose2D{}, 0.0, 0.5, 0.01, kDisc, kR, wallAt(0.8, -0.5, 0.5), false).collision);
  // Corridor walls 0.4 m left and right: parallel driving never collides.
  auto pts = wallAt(0.0, 0, 0);
  pts.clear();
  for (double x = -1.0; x <= 2.0; x += 0.01)
  {
    pts.push_back(Point2{x, 0.4});
    pts.push_back(Point2{x, -0.4});
  }
  const auto r = c.check(Pose2D{}, 0.0, 1.0, 0.01, kDisc, kR, pts, false);
  EXPECT_FALSE(r.collision);
  EXPECT_NEAR(r.clearance, 0.4 - kR, 1e-9);
}

TEST(CollisionChecker, ArcCurvesIntoTheWall)
{
  // Wall along y = 0.5 from x = 0 to 2: straight is free, a left turn of radius 0.5 is not.
  std::vector<Point2> pts;
  for (double x = 0.0; x <= 2.0; x += 0.01)
    pts.push_back(Point2{x, 0.5});
  CollisionChecker c;
  EXPECT_FALSE(c.check(Pose2D{}, 0.0, 1.0, 0.01, kDisc, kR, pts, false).collision);
  EXPECT_TRUE(c.check(Pose2D{}, 2.0, 1.0, 0.01, kDisc, kR, pts, false).collision);
  EXPECT_FALSE(c.check(Pose2D{}, -2.0, 1.0, 0.01, kDisc, kR, pts, false).collision);
}

TEST(CollisionChecker, ARobotAlreadyTooCloseMayMoveAway)
{
  // A point 0.1 m behind the robot centre (inside the disc): driving forward is fine, a point
  // 0.1 m ahead is not.
  CollisionChecker c;
  EXPECT_FALSE(c.check(Pose2D{}, 0.0, 0.5, 0.01, kDisc, kR, {Point2{-0.1, 0.0}}, false).collision);
  EXPECT_TRUE(c.check(Pose2D{}, 0.0, 0.5, 0.01, kDisc, kR, {Point2{0.1, 0.0}}, false).collision);
  EXPECT_FALSE(c.check(Pose2D{}, 0.0, 0.5, 0.01, kDisc, kR, {Point2{NAN, 0.0}}, false).collision);
}

TEST(CollisionChecker, MapObstaclesInTheMapFrame)
{
  explorer_core::GridGeometry g;
  g.width = 60;
  g.height = 60;
  g.resolution = 0.05;
  g.origin_x = -1.5;
  g.origin_y = -1.5;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  // Occupied column x in [0.5, 0.55) for all y.
  for (int cy = 0; cy < g.height; ++cy)
    grid.at(40, cy) = explorer_core::kOccupied;
  CollisionChecker c;
  c.setMap(grid, 65);
  EXPECT_NEAR(c.mapDistance(0.0, 0.0) , 0.5, 0.03);
  EXPECT_TRUE(std::isinf(c.mapDistance(5.0, 0.0)));
  // Facing +x the wall is hit; facing -x (yaw pi) it is behind.
  auto r = c.check(Pose2D{0, 0, 0}, 0.0, 0.6, 0.01, kDisc, kR, {}, true);
  ASSERT_TRUE(r.collision);
  EXPECT_NEAR(r.contact_distance, 0.5 - kDisc, 0.04);
  EXPECT_FALSE(c.check(Pose2D{0, 0, M_PI}, 0.0, 0.6, 0.01, kDisc, kR, {}, true).collision);
  // Without use_map the map is ignored.
  EXPECT_FALSE(c.check(Pose2D{0, 0, 0}, 0.0, 0.6, 0.01, kDisc, kR, {}, false).collision);
  // The checked arc is returned in the map frame.
  r = c.check(Pose2D{1.0, -1.0, M_PI / 2}, 0.0, 0.2, 0.1, kDisc, kR, {}, false);
  ASSERT_EQ(r.arc.size(), 3u);
  EXPECT_NEAR(r.arc.back().x, 1.0, 1e-12);
  EXPECT_NEAR(r.arc.back().y, -0.8, 1e-12);
}

TEST(ClosingClearance, AWallAlongsideKeepsItsClearanceAJambAheadIsClosedInOn)
{
  using explorer_controller::closingClearance;
  // A wall parallel to a straight arc, 10 cm from the robot's edge, and one behind the axle nearer.
  std::vector<Point2> pts;
  for (int i = -100; i <= 200; ++i)
    pts.push_back(Point2{0.01 * i, kR + 0.1});
  pts.push_back(Point2{-0.25, -0.2});  // behind: 0.143 m from the edge now, and farther ahead
  auto c = closingClearance(0.0, 0.45, 0.025, kR, 0.25, pts);
  EXPECT_NEAR(c.now, 0.1, 1e-9);
  EXPECT_NEAR(c.ahead, 0.1, 1e-9);
  // A jamb 0.4 m ahead, 10 cm beside the arc: 0.31 m from the edge now, 0.1 m when passed.
  c = closingClearance(0.0, 0.45, 0.025, kR, 0.25, {Point2{0.4, kR + 0.1}});
  EXPECT_NEAR(c.now, std::hypot(0.4, kR + 0.1) - kR, 1e-9);
  EXPECT_NEAR(c.ahead, 0.1, 1e-9);
  // The arc turning away from it leaves more room; beyond the reach it does not count at all.
  const auto away = closingClearance(-1.0, 0.45, 0.025, kR, 0.25, {Point2{0.4, kR + 0.1}});
  EXPECT_GT(away.ahead, 0.15);
  // A jamb just passed, beside and behind the axle: it is left behind, it does not slow the robot.
  EXPECT_TRUE(std::isinf(closingClearance(0.0, 0.45, 0.025, kR, 0.25, {Point2{-0.05, kR + 0.03}}).ahead));
  // A wall across the arc, 0.3 m ahead: never passed (the braking speed is for it).
  EXPECT_TRUE(std::isinf(closingClearance(0.0, 0.3 - kR, 0.025, kR, 0.25, wallAt(0.3, -0.5, 0.5)).ahead));
  EXPECT_TRUE(std::isinf(closingClearance(0.0, 0.45, 0.025, kR, 0.25, {Point2{0.4, 1.0}}).ahead));
  // Nothing (or only non-finite points): infinite both.
  c = closingClearance(0.0, 0.45, 0.025, kR, 0.25, {Point2{NAN, 0.0}});
  EXPECT_TRUE(std::isinf(c.now));
  EXPECT_TRUE(std::isinf(c.ahead));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
