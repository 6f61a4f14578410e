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

TEST(RetracePath, DrivesBackTheWayItCameOutOfABentDeadEnd)
{
  // A room (x < 2 m), a corridor 0.45 m wide from it to x = 3.2 m, then up a corridor as wide to a
  // dead end at y = 3 m. Half-way up no straight move gains clearance (each one stays in the
  // corridor or runs into its walls); the way the robot came in does, round the bend.
  GridGeometry g;
  g.width = 80;
  g.height = 80;
  g.resolution = 0.05;
  OccupancyGrid grid(g, explorer_core::kOccupied);
  auto free_rect = [&](double x0, double y0, double x1, double y1) {
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (g.cellCenterX(x) > x0 && g.cellCenterX(x) < x1 && g.cellCenterY(y) > y0 && g.cellCenterY(y) < y1)
          grid.at(x, y) = explorer_core::kFree;
  };
  free_rect(0.1, 0.1, 2.0, 3.9);    // the room
  free_rect(1.9, 1.3, 3.2, 1.75);   // the corridor
  free_rect(2.75, 1.3, 3.2, 3.0);   // up to the dead end
  const cv::Mat field =
      explorer_core::distanceField(explorer_core::obstacleMask(grid, explorer_core::OccupancyThresholds()), 0.05);
  std::vector<Pose2D> trail;  // the way in, every 5 cm
  for (double x = 1.0; x < 2.975 - 1e-9; x += 0.05)
    trail.push_back(Pose2D{x, 1.525, 0.0});
  for (double y = 1.525; y <= 2.5 + 1e-9; y += 0.05)
    trail.push_back(Pose2D{2.975, y, M_PI / 2});
  const Pose2D robot{2.975, 2.5, M_PI / 2};
  ASSERT_FALSE(explorer::planEscape(field, g, robot, 0.177, 0.3));
  ASSERT_FALSE(explorer::planEscape(field, g, robot, 0.177, 0.6));
  const auto c = [&](const Pose2D& p) {
    const auto cell = g.worldToCell(p.x, p.y);
    return static_cast<double>(field.at<float>(cell.y, cell.x));
  };
  const auto path = explorer::retracePath(trail, field, g, robot, 0.277, 2.5);
  ASSERT_GE(path.size(), 3u);
  EXPECT_DOUBLE_EQ(path.front().x, robot.x);
  EXPECT_DOUBLE_EQ(path.front().y, robot.y);
  EXPECT_NEAR(path.front().yaw, -M_PI / 2, 1e-9);  // facing down the corridor, the way back
  // Round the bend into the room, to the first pose with the clearance asked for.
  EXPECT_GE(c(path.back()), 0.277);
  EXPECT_LT(c(path[path.size() - 2]), 0.277);
  EXPECT_LT(path.back().x, 2.2);
  EXPECT_NEAR(path.back().y, 1.525, 1e-9);
  EXPECT_NEAR(std::abs(path.back().yaw), M_PI, 1e-9);
  // Every pose is one the robot stood at: nothing on the way is closer to a wall than the corridor.
  for (const Pose2D& p : path)
    EXPECT_GE(c(p), 0.2) << "(" << p.x << ", " << p.y << ")";

  // More clearance than the way has: up to its pose with the most, when that gains enough.
  const auto best_way = explorer::retracePath(trail, field, g, robot, 10.0, 2.5);
  ASSERT_GE(best_way.size(), path.size());
  EXPECT_GE(c(best_way.back()), c(path.back()));
  // Too short to get out of the corridors (1.2 m, the nodelet's): nothing gains clearance.
  EXPECT_TRUE(explorer::retracePath(trail, field, g, robot, 0.277, 1.2).empty());
  // A trajectory that ends elsewhere says nothing about how the robot got here; nor does none.
  EXPECT_TRUE(explorer::retracePath(trail, field, g, Pose2D{1.0, 3.0, 0.0}, 0.277).empty());
  EXPECT_TRUE(explorer::retracePath({}, field, g, robot, 0.277).empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
