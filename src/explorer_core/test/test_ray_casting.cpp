#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "explorer_core/ray_casting.h"

using explorer_core::Cell;
using explorer_core::GridGeometry;

namespace
{
GridGeometry unitGrid(int w, int h, double res = 1.0)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  return g;
}
}  // namespace

TEST(TraverseCells, HorizontalVerticalDiagonal)
{
  std::vector<Cell> cells;
  auto collect = [&](int x, int y, double) {
    cells.push_back(Cell{x, y});
    return true;
  };
  explorer_core::traverseCells(0.5, 0.5, 3.5, 0.5, collect);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[3], (Cell{3, 0}));
  cells.clear();
  explorer_core::traverseCells(0.5, 3.5, 0.5, 0.5, collect);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[3], (Cell{0, 0}));
  cells.clear();
  explorer_core::traverseCells(0.2, 0.5, 2.7, 1.5, collect);
  // Every step moves to a 4-neighbour and the last cell holds the end point.
  ASSERT_GE(cells.size(), 2u);
  for (std::size_t i = 1; i < cells.size(); ++i)
    EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
  EXPECT_EQ(cells.back(), (Cell{2, 1}));
}

TEST(TraverseCells, VisitsExactlyTheCellsTheSegmentCrosses)
{
  // Compare with dense sampling of the segment: the traversal must contain every sampled cell,
  // and nothing the segment does not touch.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.01, 19.99);
  for (int trial = 0; trial < 200; ++trial)
  {
    const double x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
    std::vector<Cell> cells;
    explorer_core::traverseCells(x0, y0, x1, y1, [&](int x, int y, double) {
      cells.push_back(Cell{x, y});
      return true;
    });
    EXPECT_EQ(static_cast<int>(cells.size()),
              std::abs(int(x1) - int(x0)) + std::abs(int(y1) - int(y0)) + 1)
        << "seed 42 trial " << trial;
    for (int k = 0; k <= 2000; ++k)
    {
      const double t = k / 2000.0;
      const Cell c{int(x0 + t * (x1 - x0)), int(y0 + t * (y1 - y0))};
      bool found = false;
      for (const Cell& v : cells)
        found = found || v == c;
      EXPECT_TRUE(found) << "seed 42 trial " << trial << " misses cell " << c.x << "," << c.y;
    }
  }
}

TEST(TraverseCells, EntryParameterIsTheBorderCrossing)
{
  std::vector<double> ts;
  explorer_core::traverseCells(0.5, 0.5, 4.5, 0.5, [&](int, int, double t) {
    ts.push_back(t);
    return true;
  });
  ASSERT_EQ(ts.size(), 5u);
  EXPECT_NEAR(ts[0], 0.0, 1e-12);
  EXPECT_NEAR(ts[1], 0.5 / 4.0, 1e-12);
  EXPECT_NEAR(ts[4], 3.5 / 4.0, 1e-12);
}

TEST(CastRay, RangeToAWallMatchesGeometry)
{
  // A wall along column 30 of a 0.05 m grid: x in [1.5, 1.55).
  GridGeometry g = unitGrid(60, 60, 0.05);
  g.origin_x = -0.5;
  g.origin_y = -1.0;
  auto wall = [&](int cx, int) { return cx == 30; };
  const double wall_x = g.origin_x + 30 * g.resolution;
  const double x = 0.013, y = 0.21;
  for (double angle : {0.0, 0.3, -0.6, 1.2})
  {
    const auto hit = explorer_core::castRay(g, x, y, angle, 10.0, wall);
    const double expected = (wall_x - x) / std::cos(angle);
    if (y + std::sin(angle) * expected >= g.origin_y + g.height * g.resolution ||
        y + std::sin(angle) * expected < g.origin_y)
      continue;
    ASSERT_TRUE(hit.hit) << "angle " << angle;
    EXPECT_NEAR(hit.range, expected, 1e-9) << "angle " << angle;
    EXPECT_EQ(hit.cell.x, 30);
  }
}

TEST(CastRay, MaxRangeAndLeavingTheGrid)
{
  const GridGeometry g = unitGrid(10, 10, 0.1);
  auto none = [](int, int) { return false; };
  auto r = explorer_core::castRay(g, 0.05, 0.55, 0.0, 0.5, none);
  EXPECT_FALSE(r.hit);
  EXPECT_NEAR(r.range, 0.5, 1e-12);
  r = explorer_core::castRay(g, 0.05, 0.55, 0.0, 5.0, none);
  EXPECT_FALSE(r.hit);
  EXPECT_NEAR(r.range, 0.95, 1e-9);  // leaves at x = 1.0
  auto all = [](int, int) { return true; };
  r = explorer_core::castRay(g, 0.05, 0.55, 0.0, 5.0, all);
  EXPECT_TRUE(r.hit);
  EXPECT_NEAR(r.range, 0.0, 1e-12);
}

TEST(CastRay, CircleOfObstacleRadiusFromCentre)
{
  // A ring of obstacles at radius 2 m around the centre; every ray hits at 2 m within a cell.
  GridGeometry g = unitGrid(200, 200, 0.05);
  g.origin_x = -5.0;
  g.origin_y = -5.0;
  auto ring = [&](int cx, int cy) { return std::hypot(g.cellCenterX(cx), g.cellCenterY(cy)) >= 2.0; };
  for (int i = 0; i < 360; ++i)
  {
    const auto hit = explorer_core::castRay(g, 0.0, 0.0, i * M_PI / 180.0, 10.0, ring);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.range, 2.0, 0.05 * std::sqrt(2.0));
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
