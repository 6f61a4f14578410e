#include <gtest/gtest.h>

#include <cmath>

#include "explorer/escape.h"
#include "explorer_core/inflation.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;

namespace
{
/// A 4 x 4 m room (0.05 m cells) with a wall along its right side at x in [3, 3.1].
struct Room
{
  OccupancyGrid grid;
  cv::Mat field;
  Room()
  {
    GridGeometry g;
    g.width = 80;
    g.height = 80;
    g.resolution = 0.05;
    grid = OccupancyGrid(g, explorer_core::kFree);
    for (int y = 0; y < 80; ++y)
      for (int x = 60; x < 62; ++x)
        grid.at(x, y) = explorer_core::kOccupied;
    field = explorer_core::distanceField(explorer_core::obstacleMask(grid, explorer_core::OccupancyThresholds()), 0.05);
  }
};
}  // namespace

TEST(PlanEscape, BacksAwayFromAWallItFaces)
{
  const Room room;
  // Facing the wall, the robot's edge 2 cm from it.
  const auto m = explorer::planEscape(room.field, room.grid.geometry, Pose2D{2.8, 2.0, 0.0}, 0.177);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->reverse);
  EXPECT_NEAR(std::abs(explorer_core::normalizeAngle(m->direction)), M_PI, 1e-9);
  EXPECT_NEAR(m->heading, 0.0, 1e-9);  // no turn needed
  EXPECT_NEAR(m->clearance_gain, 0.3, 0.06);  // straight back 0.3 m, to within a cell
}

TEST(PlanEscape, MovesSidewaysAwayWhenTheWallIsBehindItsSide)
{
  const Room room;
  // Heading along the wall (+y), the wall on its right: the escape leads away from it (-x).
  const auto m = explorer::planEscape(room.field, room.grid.geometry, Pose2D{2.8, 2.0, M_PI / 2}, 0.177);
  ASSERT_TRUE(m);
  EXPECT_LT(std::cos(m->direction), -0.5) << "direction " << m->direction;  // away from the wall at +x
  EXPECT_GT(m->clearance_gain, 0.1);
}

TEST(PlanEscape, NothingToGainInTheOpen)
{
  const Room room;
  EXPECT_FALSE(explorer::planEscape(room.field, room.grid.geometry, Pose2D{1.0, 2.0, 0.0}, 0.177, 0.3, 0.5));
  EXPECT_FALSE(explorer::planEscape(cv::Mat(), room.grid.geometry, Pose2D{1.0, 2.0, 0.0}, 0.177));
  EXPECT_FALSE(explorer::planEscape(room.field, room.grid.geometry, Pose2D{std::nan(""), 2.0, 0.0}, 0.177));
}

TEST(EscapePath, StraightFromTheRobotAlongTheMoveFacingIt)
{
  explorer::EscapeMove m;
  m.direction = M_PI;  // behind a robot facing +x
  m.distance = 0.3;
  m.reverse = true;
  const auto path = explorer::escapePath(explorer_core::Pose2D{1.0, 2.0, 0.0}, m, 0.05);
  ASSERT_EQ(path.size(), 7u);
  EXPECT_NEAR(path.front().x, 1.0, 1e-9);
  EXPECT_NEAR(path.back().x, 0.7, 1e-9);
  EXPECT_NEAR(path.back().y, 2.0, 1e-9);
  for (const auto& p : path)
    EXPECT_NEAR(std::abs(p.yaw), M_PI, 1e-9) << "driven facing the move, not backwards";
  m.distance = 0.0;
  EXPECT_TRUE(explorer::escapePath(explorer_core::Pose2D{}, m).empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
