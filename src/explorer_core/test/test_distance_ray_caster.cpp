#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>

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
