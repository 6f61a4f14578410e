#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "explorer_core/grid.h"

using explorer_core::Cell;
using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::OccupancyThresholds;

namespace
{
GridGeometry makeGeometry()
{
  GridGeometry g;
  g.width = 10;
  g.height = 5;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  return g;
}
}  // namespace

TEST(Pose2D, ComposeAndInverse)
{
  using explorer_core::Pose2D;
  const Pose2D a{1.0, 2.0, M_PI / 2};
  const Pose2D b{0.5, 0.0, 0.25};
  const Pose2D ab = explorer_core::compose(a, b);
  EXPECT_NEAR(ab.x, 1.0, 1e-12);  // 0.5 m ahead of a, which faces +y
  EXPECT_NEAR(ab.y, 2.5, 1e-12);
  EXPECT_NEAR(ab.yaw, M_PI / 2 + 0.25, 1e-12);
  const Pose2D id = explorer_core::compose(explorer_core::inverse(a), a);
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
  const Pose2D back = explorer_core::compose(explorer_core::inverse(a), ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
}

TEST(GridGeometry, WorldToCellAndBack)
{
  const GridGeometry g = makeGeometry();
  const Cell c = g.worldToCell(-1.0, 2.0);
  EXPECT_EQ(c, (Cell{0, 0}));
  EXPECT_EQ(g.worldToCell(-0.51, 2.49), (Cell{0, 0}));
  EXPECT_EQ(g.worldToCell(-0.5, 2.5), (Cell{1, 1}));
  EXPECT_EQ(g.worldToCell(-1.01, 2.0), (Cell{-1, 0}));
  EXPECT_NEAR(g.cellCenterX(3), 0.75, 1e-12);
  EXPECT_NEAR(g.cellCenterY(4), 4.25, 1e-12);
  for (int x = 0; x < g.width; ++x)
    for (int y = 0; y < g.height; ++y)
      EXPECT_EQ(g.worldToCell(g.cellCenterX(x), g.cellCenterY(y)), (Cell{x, y}));
}

// Found by fuzz_grid_conversion, fuzz_frontiers and fuzz_planner: a point too far for an int cell
// index (a robot pose of 1e20 m, or any point on an OccupancyGrid whose resolution is a float
// denormal, which fromRos accepts as positive) was cast from double to int: undefined behaviour,
// and on x86 INT_MIN, i.e. a cell on the wrong side of the grid.
TEST(GridGeometry, FarAndNonFinitePointsSaturate)
{
  const GridGeometry g = makeGeometry();
  constexpr int kMax = std::numeric_limits<int>::max();
  constexpr int kMin = std::numeric_limits<int>::min();
  EXPECT_EQ(g.worldToCell(1e20, 3.0).x, kMax);
  EXPECT_EQ(g.worldToCell(1e20, 3.0).y, 2);
  EXPECT_EQ(g.worldToCell(3.0, -1e20).y, kMin);
  EXPECT_EQ(g.worldToCell(std::nan(""), 3.0).x, kMin);
  EXPECT_FALSE(g.containsWorld(1e20, 3.0));
  EXPECT_FALSE(g.containsWorld(-1e300, 3.0));
  GridGeometry tiny = g;
  tiny.resolution = 1e-45;
  EXPECT_EQ(tiny.worldToCell(0.0, 2.0).x, kMax);
  EXPECT_EQ(tiny.worldToCell(0.0, 2.0).y, 0);
  EXPECT_FALSE(tiny.containsWorld(0.0, 3.0));
}

TEST(GridGeometry, BoundsAndIndex)
{
  const GridGeometry g = makeGeometry();
  EXPECT_TRUE(g.contains(0, 0));
  EXPECT_TRUE(g.contains(9, 4));
  EXPECT_FALSE(g.contains(10, 0));
  EXPECT_FALSE(g.contains(0, 5));
  EXPECT_FALSE(g.contains(-1, 0));
  EXPECT_FALSE(g.containsWorld(std::nan(""), 2.0));
  EXPECT_TRUE(g.containsWorld(3.99, 4.49));
  EXPECT_FALSE(g.containsWorld(4.0, 4.49));
  EXPECT_EQ(g.index(3, 2), 23u);
  EXPECT_EQ(g.cellOf(23), (Cell{3, 2}));
  EXPECT_EQ(g.size(), 50u);
}

TEST(OccupancyGrid, ValidityNamesTheProblem)
{
  OccupancyGrid grid(makeGeometry(), explorer_core::kUnknown);
  std::string why;
  EXPECT_TRUE(grid.valid(&why)) << why;
  grid.data.pop_back();
  EXPECT_FALSE(grid.valid(&why));
  EXPECT_NE(why.find("49"), std::string::npos) << why;
  grid = OccupancyGrid(makeGeometry(), 0);
  grid.geometry.resolution = 0.0;
  EXPECT_FALSE(grid.valid(&why));
  EXPECT_NE(why.find("resolution"), std::string::npos) << why;
}

TEST(OccupancyThresholds, ClassifiesProbabilisticValues)
{
  OccupancyThresholds t;  // free <= 25, occupied >= 65
  EXPECT_TRUE(t.isFree(0));
  EXPECT_TRUE(t.isFree(12));
  EXPECT_FALSE(t.isFree(-1));
  EXPECT_TRUE(t.isUnknown(-1));
  EXPECT_TRUE(t.isUnknown(50));
  EXPECT_TRUE(t.isOccupied(80));
  EXPECT_TRUE(t.isOccupied(100));
  EXPECT_TRUE(t.valid());
  t.free_max = 70;
  std::string why;
  EXPECT_FALSE(t.valid(&why));
  EXPECT_NE(why.find("70"), std::string::npos);
}

TEST(Types, NormalizeAngle)
{
  EXPECT_NEAR(explorer_core::normalizeAngle(0.0), 0.0, 1e-12);
  EXPECT_NEAR(explorer_core::normalizeAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(explorer_core::normalizeAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(explorer_core::normalizeAngle(7.0), 7.0 - 2 * M_PI, 1e-12);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
