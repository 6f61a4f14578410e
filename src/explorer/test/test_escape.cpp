#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "explorer/escape.h"
#include "explorer_core/inflation.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;

namespace
{
/// A 4 x 4 m block of rock (0.05 m cells) to carve rooms and corridors out of.
struct Carved
{
  GridGeometry g{80, 80, 0.05};
  OccupancyGrid grid{g, explorer_core::kOccupied};
  /// Frees the cells whose centres lie inside the rectangle [m].
  void free(double x0, double y0, double x1, double y1)
  {
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (g.cellCenterX(x) > x0 && g.cellCenterX(x) < x1 && g.cellCenterY(y) > y0 && g.cellCenterY(y) < y1)
          grid.at(x, y) = explorer_core::kFree;
  }
};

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
  Carved carved;
  const GridGeometry& g = carved.g;
  OccupancyGrid& grid = carved.grid;
  carved.free(0.1, 0.1, 2.0, 3.9);    // the room
  carved.free(1.9, 1.3, 3.2, 1.75);   // the corridor
  carved.free(2.75, 1.3, 3.2, 3.0);   // up to the dead end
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

TEST(RetracePath, OutOfARoomyPocketGoesBackWhereItCameFrom)
{
  // A room (y < 2 m), a neck 0.40 m wide and 0.3 m long (narrower than the frontier dilation of
  // 2 x 0.217 m: nothing beyond it is reachable from the pocket), and a pocket 1 m wide beyond
  // it, where the robot stands with room around it. yujin_rnd_hokuyo ended `complete` at 0.575
  // from such a pocket, the neck having narrowed in the map after the robot drove through: the
  // way back stopped at the first pose with clearance, 1 mm from the robot.
  Carved carved;
  const GridGeometry& g = carved.g;
  OccupancyGrid& grid = carved.grid;
  carved.free(0.1, 0.1, 3.9, 2.0);   // the room
  carved.free(1.8, 1.9, 2.2, 2.35);  // the neck, x 1.8-2.2 m, y 2.0-2.3 m
  carved.free(1.5, 2.3, 2.5, 3.6);   // the pocket
  const cv::Mat field =
      explorer_core::distanceField(explorer_core::obstacleMask(grid, explorer_core::OccupancyThresholds()), 0.05);
  const auto c = [&](const Pose2D& p) {
    const auto cell = g.worldToCell(p.x, p.y);
    return static_cast<double>(field.at<float>(cell.y, cell.x));
  };
  std::vector<Pose2D> trail;  // up from the room through the neck, every 5 cm, then standing still
  for (double y = 1.0; y <= 2.85 + 1e-9; y += 0.05)
    trail.push_back(Pose2D{2.025, y, M_PI / 2});
  for (int i = 0; i < 20; ++i)
    trail.push_back(trail.back());
  const Pose2D robot{2.025, trail.back().y, M_PI / 2};
  ASSERT_GE(c(robot), 0.277);  // room enough: the clearance rule alone goes nowhere
  const auto nowhere = explorer::retracePath(trail, field, g, robot, 0.277);
  ASSERT_FALSE(nowhere.empty());
  EXPECT_LT(std::hypot(nowhere.back().x - robot.x, nowhere.back().y - robot.y), 0.06);

  const auto back = explorer::retracePath(trail, field, g, robot, 0.277, 1.2, 0.3, 0.03, 1.0);
  ASSERT_GE(back.size(), 3u);
  EXPECT_DOUBLE_EQ(back.front().y, robot.y);
  EXPECT_NEAR(back.front().yaw, -M_PI / 2, 1e-9);  // facing down, the way back
  EXPECT_LT(back.back().y, 2.0 + 1e-9);            // through the neck, into the room
  EXPECT_GE(robot.y - back.back().y, 1.0 - 1e-9);
  EXPECT_GE(c(back.back()), 0.277);
  // Without that much room within 1.2 m: the roomiest pose at least 1 m back, gain or not.
  const auto roomiest = explorer::retracePath(trail, field, g, robot, 10.0, 1.2, 0.3, 0.03, 1.0);
  ASSERT_GE(roomiest.size(), 3u);
  EXPECT_LE(roomiest.back().y, robot.y - 1.0 + 1e-9);
  // A way shorter than min_distance: all of it.
  const std::vector<Pose2D> short_trail(trail.end() - 30, trail.end());
  const auto all = explorer::retracePath(short_trail, field, g, robot, 0.277, 1.2, 0.3, 0.03, 1.0);
  ASSERT_FALSE(all.empty());
  EXPECT_NEAR(all.back().y, short_trail.front().y, 1e-9);
}

TEST(WayItCame, LeavesTheEscapeMovesOutAndEndsWhereTheRobotStands)
{
  // Up a dead end every 5 cm (y 0..2 m, one pose per second), then an escape move back down to
  // y 1.5 m (times 50-60 s). The way it came, asked again from there, goes on down the trail: the
  // move itself, driven back, would lead up into the dead end again (willow_2010).
  std::vector<explorer_core::TimedPose> samples;
  double t = 0.0;
  for (double y = 0.0; y <= 2.0 + 1e-9; y += 0.05, t += 1.0)
    samples.push_back({t, Pose2D{0.0, y, M_PI / 2}});
  for (double y = 2.0; y >= 1.5 - 1e-9; y -= 0.05)
    samples.push_back({50.0 + (2.0 - y) * 20.0, Pose2D{0.0, y, -M_PI / 2}});
  samples.push_back({70.0, Pose2D{0.0, 1.5, -M_PI / 2}});  // standing where the move ended
  const Pose2D robot{0.0, 1.5, -M_PI / 2};
  // The nodelet keeps an interval open until the robot leaves the place where the move ended.
  const std::vector<std::pair<double, double>> escapes{{50.0, std::numeric_limits<double>::infinity()}};
  const auto trail = explorer::wayItCame(samples, escapes, robot, 100, 0.3);
  ASSERT_EQ(trail.size(), 31u);  // y 0 .. 1.5 m
  EXPECT_NEAR(trail.back().y, 1.5, 1e-9);
  EXPECT_NEAR(trail.front().y, 0.0, 1e-9);
  // With the move in the trail, its newest pose is the robot's and the way back leads up.
  const auto with_move = explorer::wayItCame(samples, {}, robot, 100, 0.3);
  ASSERT_FALSE(with_move.empty());
  ASSERT_GE(with_move.size(), 3u);
  EXPECT_GT(with_move[with_move.size() - 3].y, 1.5 + 0.01);
  // The newest max_samples poses only (y 1.05 .. 2 m, cut at 1.5 m); none within join: no way.
  EXPECT_EQ(explorer::wayItCame(samples, escapes, robot, 20, 0.3).size(), 10u);
  EXPECT_TRUE(explorer::wayItCame(samples, escapes, Pose2D{3.0, 1.5, 0.0}, 100, 0.3).empty());
  EXPECT_TRUE(explorer::wayItCame({}, escapes, robot, 100, 0.3).empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
