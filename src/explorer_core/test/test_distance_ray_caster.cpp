#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>
#include <tuple>

#include "explorer_core/distance_ray_caster.h"
#include "explorer_core/ray_casting.h"

using explorer_core::DistanceRayCaster;
using explorer_core::GridGeometry;

namespace
{
GridGeometry makeGrid(int w, int h, double res, double ox, double oy)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  g.origin_x = ox;
  g.origin_y = oy;
  return g;
}

/// Random clutter: discs, boxes and single cells, plus a wall on part of the border.
cv::Mat randomWorld(const GridGeometry& g, std::mt19937& rng)
{
  cv::Mat mask(g.height, g.width, CV_8U, cv::Scalar(0));
  std::uniform_int_distribution<int> ux(0, g.width - 1), uy(0, g.height - 1), us(1, 12);
  for (int i = 0; i < 25; ++i)
    cv::circle(mask, cv::Point(ux(rng), uy(rng)), us(rng), cv::Scalar(255), -1);
  for (int i = 0; i < 25; ++i)
  {
    const int x = ux(rng), y = uy(rng);
    cv::rectangle(mask, cv::Point(x, y), cv::Point(x + us(rng), y + us(rng) / 4), cv::Scalar(255), -1);
  }
  for (int i = 0; i < 200; ++i)
    mask.at<uint8_t>(uy(rng), ux(rng)) = 255;
  cv::line(mask, cv::Point(0, 0), cv::Point(g.width / 2, 0), cv::Scalar(255));
  return mask;
}

void compareOnRandomRays(const GridGeometry& g, const cv::Mat& mask, unsigned seed, int rays)
{
  const DistanceRayCaster caster(g, mask);
  auto blocked = [&](int cx, int cy) { return mask.at<uint8_t>(cy, cx) != 0; };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(g.origin_x, g.origin_x + g.width * g.resolution);
  std::uniform_real_distribution<double> py(g.origin_y, g.origin_y + g.height * g.resolution);
  std::uniform_real_distribution<double> pa(-M_PI, M_PI);
  std::uniform_real_distribution<double> pr(0.01, 1.5 * g.width * g.resolution);
  int hits = 0;
  for (int i = 0; i < rays; ++i)
  {
    const double x = px(rng), y = py(rng), a = pa(rng), r = pr(rng);
    const auto expected = explorer_core::castRay(g, x, y, a, r, blocked);
    const auto got = caster.cast(x, y, a, r);
    ASSERT_EQ(got.hit, expected.hit) << "seed " << seed << " ray " << i << " from (" << x << ", " << y
                                     << ") angle " << a << " range " << r;
    EXPECT_NEAR(got.range, expected.range, 1e-7) << "seed " << seed << " ray " << i;
    if (expected.hit)
    {
      ++hits;
      EXPECT_EQ(got.cell, expected.cell) << "seed " << seed << " ray " << i;
    }
  }
  // The worlds are cluttered enough that both branches are exercised.
  EXPECT_GT(hits, rays / 10) << "seed " << seed;
  EXPECT_LT(hits, rays) << "seed " << seed;
}
}  // namespace

TEST(DistanceRayCaster, AgreesWithCastRayOnRandomRays)
{
  for (unsigned seed : {1u, 2u, 3u, 17u})
  {
    std::mt19937 rng(seed);
    const GridGeometry g = makeGrid(240, 170, 0.05, -3.2, 1.7);
    compareOnRandomRays(g, randomWorld(g, rng), seed, 20000);
  }
}

TEST(DistanceRayCaster, AgreesWithCastRayOnAnEmptyGrid)
{
  const GridGeometry g = makeGrid(120, 80, 0.1, 0.0, 0.0);
  const cv::Mat empty(g.height, g.width, CV_8U, cv::Scalar(0));
  const DistanceRayCaster caster(g, empty);
  auto none = [](int, int) { return false; };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 5000; ++i)
  {
    const double x = 12.0 * u(rng), y = 8.0 * u(rng), a = 2 * M_PI * u(rng), r = 20.0 * u(rng);
    const auto expected = explorer_core::castRay(g, x, y, a, r, none);
    const auto got = caster.cast(x, y, a, r);
    EXPECT_FALSE(got.hit);
    EXPECT_NEAR(got.range, expected.range, 1e-7) << "seed 5 ray " << i;
  }
}

TEST(DistanceRayCaster, AnalyticWallAndStartCases)
{
  // A wall filling column 30 of a 0.05 m grid: x in [1.0, 1.05).
  const GridGeometry g = makeGrid(60, 60, 0.05, -0.5, -1.0);
  cv::Mat mask(g.height, g.width, CV_8U, cv::Scalar(0));
  mask.col(30).setTo(255);
  const DistanceRayCaster caster(g, mask);
  const double wall_x = -0.5 + 30 * 0.05;
  for (double angle : {0.0, 0.3, -0.6})
  {
    const auto hit = caster.cast(0.013, 0.21, angle, 10.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.range, (wall_x - 0.013) / std::cos(angle), 1e-9);
    EXPECT_EQ(hit.cell.x, 30);
  }
  // Out of range: no hit, range = max range.
  auto r = caster.cast(0.013, 0.21, 0.0, 0.5);
  EXPECT_FALSE(r.hit);
  EXPECT_NEAR(r.range, 0.5, 1e-12);
  // Starting on the wall hits at 0; starting outside the grid gives range 0 without a hit.
  r = caster.cast(wall_x + 0.01, 0.0, 1.0, 5.0);
  EXPECT_TRUE(r.hit);
  EXPECT_NEAR(r.range, 0.0, 1e-12);
  r = caster.cast(-10.0, 0.0, 0.0, 50.0);
  EXPECT_FALSE(r.hit);
  EXPECT_NEAR(r.range, 0.0, 1e-12);
  // Leaving the grid: range to its border.
  r = caster.cast(0.0, 0.0, M_PI, 5.0);
  EXPECT_FALSE(r.hit);
  EXPECT_NEAR(r.range, 0.5, 1e-9);
}

namespace
{
/// One-cell-thick walls across the whole grid that split its free cells into two sides: a row, a
/// column, and the two diagonals as 8-connected staircases (cells touching only at corners, which
/// a ray may cross exactly through the corner two blocked cells share).
enum class Wall
{
  kRow,
  kColumn,
  kDiagonal,      ///< cells (i, i)
  kAntiDiagonal,  ///< cells (i, n - 1 - i)
};

/// -1 on the first side, +1 on the second, 0 on the wall, for the cell (cx, cy) of an n x n grid.
int sideOf(Wall wall, int n, int cx, int cy)
{
  const int k = n / 2;
  const int d = wall == Wall::kRow ? cy - k
                : wall == Wall::kColumn ? cx - k
                : wall == Wall::kDiagonal ? cx - cy
                                          : cx + cy - (n - 1);
  return d < 0 ? -1 : (d > 0 ? 1 : 0);
}

cv::Mat thinWallMask(Wall wall, int n)
{
  cv::Mat mask(n, n, CV_8U, cv::Scalar(0));
  for (int cy = 0; cy < n; ++cy)
    for (int cx = 0; cx < n; ++cx)
      if (sideOf(wall, n, cx, cy) == 0)
        mask.at<uint8_t>(cy, cx) = 255;
  return mask;
}
}  // namespace

TEST(DistanceRayCaster, ThinWallsStopEveryRayIncludingThroughSharedCorners)
{
  // A resolution that is a power of two keeps grid coordinates exact, so the rays aimed at cell
  // corners really pass through them (ties tMaxX == tMaxY in the traversal).
  const int n = 64;
  const GridGeometry g = makeGrid(n, n, 0.0625, -1.0, 0.5);
  for (Wall wall : {Wall::kRow, Wall::kColumn, Wall::kDiagonal, Wall::kAntiDiagonal})
  {
    const cv::Mat mask = thinWallMask(wall, n);
    const DistanceRayCaster caster(g, mask);
    auto blocked = [&](int cx, int cy) { return mask.at<uint8_t>(cy, cx) != 0; };
    // Where a ray ends up: the cell just short of its end (hit border or range covered).
    auto endSide = [&](double x, double y, double a, const explorer_core::RayHit& hit) {
      const double r = std::max(0.0, hit.range - 1e-9);
      const explorer_core::Cell c = g.worldToCell(x + std::cos(a) * r, y + std::sin(a) * r);
      return g.contains(c) ? sideOf(wall, n, c.x, c.y) : -2;
    };
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int corner_rays = 0;
    for (int i = 0; i < 20000; ++i)
    {
      double x, y, a;
      if (i % 2 == 0)
      {
        // A random ray from a random point of a free cell.
        x = g.origin_x + u(rng) * n * g.resolution;
        y = g.origin_y + u(rng) * n * g.resolution;
        a = (2.0 * u(rng) - 1.0) * M_PI;
      }
      else
      {
        // From the centre of a random cell through a random cell corner (grid coordinates are exact).
        const int cx = static_cast<int>(u(rng) * n), cy = static_cast<int>(u(rng) * n);
        const int kx = static_cast<int>(u(rng) * (n + 1)), ky = static_cast<int>(u(rng) * (n + 1));
        x = g.cellCenterX(cx);
        y = g.cellCenterY(cy);
        a = std::atan2(g.origin_y + ky * g.resolution - y, g.origin_x + kx * g.resolution - x);
        ++corner_rays;
      }
      const explorer_core::Cell start = g.worldToCell(x, y);
      const int side = sideOf(wall, n, start.x, start.y);
      if (side == 0)
        continue;
      const double range = 2.0 * n * g.resolution;
      const auto exact = explorer_core::castRay(g, x, y, a, range, blocked);
      const auto fast = caster.cast(x, y, a, range);
      for (const auto& hit : {exact, fast})
      {
        const int end = endSide(x, y, a, hit);
        ASSERT_TRUE(end == side || end == -2) << "seed 23 wall " << static_cast<int>(wall) << " ray " << i
                                              << " from (" << x << ", " << y << ") angle " << a << " went from side "
                                              << side << " to " << end << (&hit == &exact ? " (castRay)" : " (caster)");
      }
    }
    EXPECT_GT(corner_rays, 5000);
  }
}

TEST(DistanceRayCaster, ARayThroughTheCornerOfTwoBlockedCellsHits)
{
  // Cells (3, 3) and (4, 4) touch at the corner (4, 4): rays from (4.5, 3.5) or (3.5, 4.5) through
  // that corner, and the diagonal along the corners themselves, must stop there.
  const GridGeometry g = makeGrid(8, 8, 1.0, 0.0, 0.0);
  cv::Mat mask(8, 8, CV_8U, cv::Scalar(0));
  mask.at<uint8_t>(3, 3) = mask.at<uint8_t>(4, 4) = 255;
  const DistanceRayCaster caster(g, mask);
  auto blocked = [&](int cx, int cy) { return mask.at<uint8_t>(cy, cx) != 0; };
  for (const auto& [x, y, a] : {std::tuple<double, double, double>{4.5, 3.5, 3.0 * M_PI / 4.0},
                               {3.5, 4.5, -M_PI / 4.0},
                               {6.0, 2.0, 3.0 * M_PI / 4.0},
                               {2.0, 6.0, -M_PI / 4.0}})
  {
    const auto exact = explorer_core::castRay(g, x, y, a, 10.0, blocked);
    const auto fast = caster.cast(x, y, a, 10.0);
    const double expected = std::hypot(x - 4.0, y - 4.0);
    EXPECT_TRUE(exact.hit) << "castRay from (" << x << ", " << y << ")";
    EXPECT_TRUE(fast.hit) << "caster from (" << x << ", " << y << ")";
    EXPECT_NEAR(exact.range, expected, 1e-9) << "castRay from (" << x << ", " << y << ")";
    EXPECT_NEAR(fast.range, expected, 1e-9) << "caster from (" << x << ", " << y << ")";
  }
}

TEST(DistanceRayCaster, RefusesAMismatchedMask)
{
  const GridGeometry g = makeGrid(10, 10, 0.1, 0.0, 0.0);
  EXPECT_THROW(DistanceRayCaster(g, cv::Mat(5, 10, CV_8U, cv::Scalar(0))), std::invalid_argument);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
