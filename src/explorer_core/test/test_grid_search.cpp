#include <gtest/gtest.h>

#include <cmath>

#include "explorer_core/grid_search.h"

using explorer_core::Cell;
using explorer_core::GridGeometry;

namespace
{
GridGeometry geometry(int w, int h)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.1;
  return g;
}

double length(const std::vector<Cell>& p)
{
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}
}  // namespace

TEST(ShortestGridPath, OctileLengthInFreeSpace)
{
  const GridGeometry g = geometry(20, 10);
  const std::vector<uint8_t> free(g.size(), 1);
  const auto p = explorer_core::shortestGridPath(g, free, Cell{1, 1}, Cell{15, 6});
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front(), (Cell{1, 1}));
  EXPECT_EQ(p.back(), (Cell{15, 6}));
  EXPECT_NEAR(length(p), 5 * std::sqrt(2.0) + 9, 1e-9);
}

TEST(ShortestGridPath, GoesRoundAWallThroughTheGapWithoutCuttingCorners)
{
  const GridGeometry g = geometry(20, 20);
  std::vector<uint8_t> passable(g.size(), 1);
  for (int y = 0; y < 20; ++y)
    if (y != 17)
      passable[g.index(10, y)] = 0;  // a wall at x = 10 with a gap at y = 17
  const auto p = explorer_core::shortestGridPath(g, passable, Cell{2, 2}, Cell{18, 2});
  ASSERT_FALSE(p.empty());
  bool through_gap = false;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    EXPECT_TRUE(passable[g.index(p[i])]);
    through_gap = through_gap || p[i] == Cell{10, 17};
    if (i > 0)
    {
      const int dx = p[i].x - p[i - 1].x, dy = p[i].y - p[i - 1].y;
      EXPECT_LE(std::abs(dx), 1);
      EXPECT_LE(std::abs(dy), 1);
      if (dx != 0 && dy != 0)  // a diagonal step: both side cells passable
      {
        EXPECT_TRUE(passable[g.index(p[i - 1].x + dx, p[i - 1].y)] && passable[g.index(p[i - 1].x, p[i - 1].y + dy)]);
      }
    }
  }
  EXPECT_TRUE(through_gap);
}

TEST(ShortestGridPath, UnreachableOrInvalidEndsGiveNothing)
{
  const GridGeometry g = geometry(10, 10);
  std::vector<uint8_t> passable(g.size(), 1);
  for (int y = 0; y < 10; ++y)
    passable[g.index(5, y)] = 0;
  EXPECT_TRUE(explorer_core::shortestGridPath(g, passable, Cell{1, 1}, Cell{8, 8}).empty());
  EXPECT_TRUE(explorer_core::shortestGridPath(g, passable, Cell{5, 1}, Cell{1, 1}).empty());
  EXPECT_TRUE(explorer_core::shortestGridPath(g, passable, Cell{-1, 1}, Cell{1, 1}).empty());
  EXPECT_TRUE(explorer_core::shortestGridPath(g, std::vector<uint8_t>(3, 1), Cell{1, 1}, Cell{2, 2}).empty());
  const auto same = explorer_core::shortestGridPath(g, passable, Cell{1, 1}, Cell{1, 1});
  ASSERT_EQ(same.size(), 1u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
