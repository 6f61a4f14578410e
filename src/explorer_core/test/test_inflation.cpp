#include <gtest/gtest.h>

#include <random>

#include "explorer_core/inflation.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::OccupancyThresholds;

namespace
{
OccupancyGrid emptyGrid(int w, int h, double res)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  return OccupancyGrid(g, explorer_core::kFree);
}
}  // namespace

TEST(ObstacleMask, ThresholdsAndUnknown)
{
  OccupancyGrid grid = emptyGrid(4, 1, 0.1);
  grid.data = {0, 30, 70, -1};
  const OccupancyThresholds t;
  cv::Mat m = explorer_core::obstacleMask(grid, t, false);
  EXPECT_EQ(m.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(m.at<uint8_t>(0, 1), 0);
  EXPECT_EQ(m.at<uint8_t>(0, 2), 255);
  EXPECT_EQ(m.at<uint8_t>(0, 3), 0);
  m = explorer_core::obstacleMask(grid, t, true);
  EXPECT_EQ(m.at<uint8_t>(0, 1), 255);  // 30 is neither free nor occupied: unknown
  EXPECT_EQ(m.at<uint8_t>(0, 3), 255);
}

TEST(DistanceField, ExactEuclideanDistanceInMetres)
{
  OccupancyGrid grid = emptyGrid(41, 41, 0.05);
  grid.at(20, 20) = explorer_core::kOccupied;
  const cv::Mat d = explorer_core::distanceField(explorer_core::obstacleMask(grid, OccupancyThresholds()), 0.05);
  ASSERT_EQ(d.type(), CV_32F);
  for (int y = 0; y < 41; y += 5)
    for (int x = 0; x < 41; x += 3)
      EXPECT_NEAR(d.at<float>(y, x), 0.05 * std::hypot(x - 20, y - 20), 1e-4) << x << "," << y;
}

TEST(DistanceField, NoObstacleIsFarEverywhere)
{
  OccupancyGrid grid = emptyGrid(10, 10, 0.1);
  const cv::Mat d = explorer_core::distanceField(explorer_core::obstacleMask(grid, OccupancyThresholds()), 0.1);
  double lo;
  cv::minMaxLoc(d, &lo);
  EXPECT_GT(lo, std::hypot(1.0, 1.0));
}

TEST(Inflate, DiscOfTheRobotRadius)
{
  OccupancyGrid grid = emptyGrid(41, 41, 0.05);
  grid.at(20, 20) = explorer_core::kOccupied;
  const double radius = 0.2;  // 4 cells
  const cv::Mat inflated = explorer_core::inflate(explorer_core::obstacleMask(grid, OccupancyThresholds()), radius, 0.05);
  int count = 0;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x)
    {
      const bool inside = std::hypot(x - 20, y - 20) <= 4.0;
      EXPECT_EQ(inflated.at<uint8_t>(y, x) != 0, inside) << x << "," << y;
      count += inside;
    }
  EXPECT_EQ(cv::countNonZero(inflated), count);
}

TEST(CellDisc, LocalInflationMatchesInflate)
{
  const unsigned seed = 20261214;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, 99);
  const OccupancyThresholds t;
  for (const double radius : {0.0, 0.05, 0.12, 0.227, 0.4})
  {
    OccupancyGrid grid = emptyGrid(57, 43, 0.05);
    for (auto& v : grid.data)
    {
      const int u = value(rng);
      v = u < 3 ? explorer_core::kOccupied : (u < 10 ? explorer_core::kUnknown : explorer_core::kFree);
    }
    const cv::Mat expected = explorer_core::inflate(explorer_core::obstacleMask(grid, t), radius, 0.05);
    const auto disc = explorer_core::CellDisc::make(radius, 0.05);
    int disc_cells = 0;
    for (int w : disc.half_width)
      disc_cells += 2 * w + 1;
    EXPECT_EQ(cv::countNonZero(disc.kernel()), disc_cells);
    // Regions that touch the border, lie inside, or stick out of the grid.
    cv::Mat local(grid.geometry.height, grid.geometry.width, CV_8U, cv::Scalar(7));
    for (const cv::Rect roi : {cv::Rect(0, 0, 20, 20), cv::Rect(20, 0, 40, 25), cv::Rect(-5, 20, 30, 30),
                               cv::Rect(25, 20, 40, 40)})
      explorer_core::inflateRegion(grid, t, disc, roi, local);
    for (int y = 0; y < grid.geometry.height; ++y)
      for (int x = 0; x < grid.geometry.width; ++x)
      {
        const bool want = expected.at<uint8_t>(y, x) != 0;
        ASSERT_EQ(explorer_core::nearObstacle(grid, t, disc, x, y), want)
            << "seed " << seed << " radius " << radius << " cell " << x << "," << y;
        ASSERT_EQ(local.at<uint8_t>(y, x), want ? 255 : 0)
            << "seed " << seed << " radius " << radius << " cell " << x << "," << y;
      }
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
