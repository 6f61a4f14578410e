// Path projection, monotone progress and lookahead interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "explorer_controller/path_tracker.h"

using explorer_controller::PathTracker;
using explorer_controller::Point2;
using explorer_core::Pose2D;

namespace
{
std::vector<Pose2D> lShape()
{
  // (0,0) -> (2,0) -> (2,2), coarse waypoints: interpolation must not snap to them.
  return {Pose2D{0, 0, 0}, Pose2D{2, 0, 0}, Pose2D{2, 2, M_PI / 2}};
}
}  // namespace

TEST(PathTracker, RefusesEmptyAndNonFinite)
{
  PathTracker t;
  std::string why;
  EXPECT_FALSE(t.setPath({}, Pose2D{}, &why));
  EXPECT_NE(why.find("empty"), std::string::npos);
  EXPECT_FALSE(t.setPath({Pose2D{0, 0, 0}, Pose2D{NAN, 1, 0}}, Pose2D{}, &why));
  EXPECT_NE(why.find("pose 1"), std::string::npos) << why;
  EXPECT_TRUE(t.empty());
}

TEST(PathTracker, OnePosePathStartsAtTheRobot)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath({Pose2D{3, 4, 0}}, Pose2D{0, 0, 0}, nullptr));
  EXPECT_NEAR(t.length(), 5.0, 1e-12);
  EXPECT_NEAR(t.finalDirection().x, 0.6, 1e-12);
  // Already at the pose: a path of 1 mm ending there along the goal heading.
  ASSERT_TRUE(t.setPath({Pose2D{3, 4, M_PI / 2}}, Pose2D{3, 4, 0}, nullptr));
  EXPECT_NEAR(t.length(), 1e-3, 1e-9);
  EXPECT_NEAR(t.finalDirection().y, 1.0, 1e-9);
}

TEST(PathTracker, ProjectionAndSignedCrossTrack)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  EXPECT_NEAR(t.length(), 4.0, 1e-12);
  auto p = t.update(1.0, 0.3, 1.5);
  EXPECT_NEAR(p.s, 1.0, 1e-12);
  EXPECT_NEAR(p.cross_track, 0.3, 1e-12);  // left of the path
  p = t.update(1.5, -0.2, 1.5);
  EXPECT_NEAR(p.s, 1.5, 1e-12);
  EXPECT_NEAR(p.cross_track, -0.2, 1e-12);
  EXPECT_NEAR(p.tangent_yaw, 0.0, 1e-12);
}

TEST(PathTracker, ProgressNeverGoesBack)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  t.update(1.5, 0.0, 2.0);
  const auto p = t.update(0.5, 0.0, 2.0);  // the robot was pushed back
  EXPECT_NEAR(p.s, 1.5, 1e-12);
  EXPECT_NEAR(t.progress(), 1.5, 1e-12);
}

TEST(PathTracker, ProgressAdvancesAtMostTheSearchWindowPerUpdate)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  EXPECT_NEAR(t.update(1.5, 0.0, 1.0).s, 1.0, 1e-12);
  EXPECT_NEAR(t.update(1.5, 0.0, 1.0).s, 1.5, 1e-12);
}

TEST(PathTracker, SearchWindowStopsShortCutsOfLoops)
{
  // A U-turn: the return leg passes 0.4 m from the start; a robot at the start must project there.
  PathTracker t;
  ASSERT_TRUE(t.setPath({Pose2D{0, 0, 0}, Pose2D{3, 0, 0}, Pose2D{3, 0.4, 0}, Pose2D{0, 0.4, M_PI}}, Pose2D{}, nullptr));
  const auto p = t.update(0.0, 0.35, 1.0);  // closer to the return leg, but that is 6 m ahead
  EXPECT_NEAR(p.s, 0.0, 1e-12);
}

TEST(PathTracker, CarrotIsInterpolatedOnTheCircle)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  t.update(0.5, 0.0, 1.0);
  Point2 c = t.carrot(0.5, 0.0, 0.7);
  EXPECT_NEAR(c.x, 1.2, 1e-12);  // between waypoints, on the path, at exactly 0.7 m
  EXPECT_NEAR(c.y, 0.0, 1e-12);
  // Around the corner: on the second segment, at distance 1 from (1.5, 0).
  t.update(1.5, 0.0, 1.0);
  c = t.carrot(1.5, 0.0, 1.0);
  EXPECT_NEAR(c.x, 2.0, 1e-12);
  EXPECT_NEAR(std::hypot(c.x - 1.5, c.y), 1.0, 1e-12);
  EXPECT_GT(c.y, 0.0);
}

TEST(PathTracker, CarrotBeyondTheGoalOnTheExtension)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  t.update(2.0, 1.8, 5.0);
  const Point2 c = t.carrot(2.0, 1.8, 0.5);
  EXPECT_NEAR(c.x, 2.0, 1e-12);
  EXPECT_NEAR(c.y, 2.3, 1e-12);
}

TEST(PathTracker, FarFromThePathTheCarrotIsTheProjection)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  t.update(1.0, 2.0, 1.0);
  const Point2 c = t.carrot(1.0, 2.0, 0.5);
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
}

TEST(PathTracker, PointAtExtrapolates)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  EXPECT_NEAR(t.pointAt(3.0).y, 1.0, 1e-12);
  EXPECT_NEAR(t.pointAt(5.0).y, 3.0, 1e-12);
  EXPECT_NEAR(t.pointAt(-1.0).x, -1.0, 1e-12);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// Found by fuzz_path_tracker: upper_bound of a NaN arc length is end(), so pointAt(NaN) read one
// element past both vectors (ASan: heap-buffer-overflow) and returned NaN.
TEST(PathTracker, PointAtNaNIsTheFirstPoint)
{
  PathTracker t;
  ASSERT_TRUE(t.setPath(lShape(), Pose2D{}, nullptr));
  const Point2 p = t.pointAt(std::nan(""));
  EXPECT_EQ(p.x, 0.0);
  EXPECT_EQ(p.y, 0.0);
  // The ends still extrapolate.
  EXPECT_NEAR(t.pointAt(-1.0).x, -1.0, 1e-12);
  EXPECT_NEAR(t.pointAt(5.0).y, 3.0, 1e-12);
}

// Found by fuzz_path_tracker: finite but absurd coordinates (1e300 m) were accepted, and squared
// distances overflowed, so that a finite robot position got a NaN projection.
TEST(PathTracker, RefusesPosesFarFromTheOrigin)
{
  PathTracker t;
  std::string why;
  EXPECT_FALSE(t.setPath({Pose2D{0, 0, 0}, Pose2D{1e300, 0, 0}}, Pose2D{}, &why));
  EXPECT_NE(why.find("pose 1"), std::string::npos) << why;
  EXPECT_TRUE(t.empty());
  EXPECT_TRUE(t.setPath({Pose2D{0, 0, 0}, Pose2D{9e5, 0, 0}}, Pose2D{}, &why)) << why;
}
