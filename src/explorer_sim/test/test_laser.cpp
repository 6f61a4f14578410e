#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "explorer_sim/laser_model.h"
#include "test_world_fixtures.h"

using explorer_core::Pose2D;
using explorer_sim::LaserConfig;
using explorer_sim::LaserModel;
using explorer_sim::World;

namespace
{
/// Distance from (x, y) along `angle` to the inside of the box [x0, x1] x [y0, y1].
double boxDistance(double x, double y, double angle, double x0, double x1, double y0, double y1)
{
  const double c = std::cos(angle), s = std::sin(angle);
  double t = std::numeric_limits<double>::infinity();
  if (c > 1e-12)
    t = std::min(t, (x1 - x) / c);
  if (c < -1e-12)
    t = std::min(t, (x0 - x) / c);
  if (s > 1e-12)
    t = std::min(t, (y1 - y) / s);
  if (s < -1e-12)
    t = std::min(t, (y0 - y) / s);
  return t;
}

LaserConfig noiseless(int beams, double fov_deg, double range_max)
{
  LaserConfig c;
  c.beams = beams;
  c.fov = fov_deg * M_PI / 180.0;
  c.range_min = 0.05;
  c.range_max = range_max;
  c.noise_stddev = 0.0;
  return c;
}
}  // namespace

TEST(Laser, BeamAngles)
{
  const LaserModel full(noiseless(360, 360.0, 12.0), 1);
  EXPECT_NEAR(full.angleMin(), -M_PI, 1e-12);
  EXPECT_NEAR(full.angleIncrement(), M_PI / 180.0, 1e-12);
  EXPECT_NEAR(full.angleMax(), M_PI - M_PI / 180.0, 1e-12);
  const LaserModel hokuyo(noiseless(1081, 270.0, 30.0), 1);
  EXPECT_NEAR(hokuyo.angleMin(), -0.75 * M_PI, 1e-12);
  EXPECT_NEAR(hokuyo.angleIncrement(), 0.25 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(hokuyo.angleMax(), 0.75 * M_PI, 1e-12);
}

TEST(Laser, RangesInABoxMatchTheAnalyticDistance)
{
  // 6 x 4 m room, walls one 0.05 m cell thick: the free inside is [0.05, 5.95] x [0.05, 3.95].
  const World world(explorer_sim_test::boxRoom(120, 80, 0.05), true);
  LaserModel laser(noiseless(360, 360.0, 12.0), 1);
  std::vector<float> ranges;
  for (const Pose2D& p : {Pose2D{1.234, 2.71, 0.0}, Pose2D{4.5, 0.9, 2.1}, Pose2D{3.0, 2.0, -0.4}})
  {
    laser.scan(world, p, ranges);
    ASSERT_EQ(ranges.size(), 360u);
    for (int i = 0; i < 360; ++i)
    {
      const double a = p.yaw + laser.angleMin() + i * laser.angleIncrement();
      const double expected = boxDistance(p.x, p.y, a, 0.05, 5.95, 0.05, 3.95);
      // Walls lie on cell borders, so the ranges are exact up to float rounding.
      EXPECT_NEAR(ranges[i], expected, 1e-5) << "pose " << p.x << ", " << p.y << " beam " << i;
    }
  }
}

TEST(Laser, RangesToACircularWallAreWithinACell)
{
  explorer_core::GridGeometry g;
  g.width = g.height = 200;
  g.resolution = 0.05;
  g.origin_x = g.origin_y = -5.0;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (std::hypot(g.cellCenterX(x), g.cellCenterY(y)) >= 3.0)
        grid.at(x, y) = explorer_core::kOccupied;
  const World world(grid, true);
  LaserModel laser(noiseless(1081, 270.0, 30.0), 1);
  std::vector<float> ranges;
  laser.scan(world, Pose2D{0.31, -0.17, 0.5}, ranges);
  for (int i = 0; i < 1081; ++i)
  {
    const double a = 0.5 + laser.angleMin() + i * laser.angleIncrement();
    // Distance from the laser to the circle of radius 3 along the beam.
    const double px = 0.31, py = -0.17, c = std::cos(a), s = std::sin(a);
    const double b = px * c + py * s;
    const double expected = -b + std::sqrt(b * b - (px * px + py * py - 9.0));
    EXPECT_NEAR(ranges[i], expected, g.resolution * std::sqrt(2.0)) << "beam " << i;
  }
}

TEST(Laser, Rep117NoReturnAndTooClose)
{
  const World world(explorer_sim_test::boxRoom(120, 80, 0.05), true);
  LaserConfig config = noiseless(4, 360.0, 2.0);  // beams at -180, -90, 0, 90 deg
  config.range_min = 0.2;
  LaserModel laser(config, 1);
  std::vector<float> ranges;
  // At (0.15, 2.0): the wall behind is 0.1 m away (too close), ahead 5.8 m (beyond range_max).
  laser.scan(world, Pose2D{0.15, 2.0, 0.0}, ranges);
  EXPECT_TRUE(std::isinf(ranges[0]) && ranges[0] < 0) << ranges[0];
  EXPECT_NEAR(ranges[1], 1.95, 1e-5);
  EXPECT_TRUE(std::isinf(ranges[2]) && ranges[2] > 0) << ranges[2];
  EXPECT_NEAR(ranges[3], 1.95, 1e-5);
  config.no_return_as_range_max = true;
  LaserModel clipped(config, 1);
  clipped.scan(world, Pose2D{0.15, 2.0, 0.0}, ranges);
  EXPECT_FLOAT_EQ(ranges[2], 2.0f);
}

TEST(Laser, NoiseIsGaussianSeededAndInRange)
{
  const World world(explorer_sim_test::boxRoom(120, 80, 0.05), true);
  LaserConfig config = noiseless(3600, 360.0, 12.0);
  config.noise_stddev = 0.02;
  const unsigned seed = 7;
  LaserModel a(config, seed), b(config, seed), truth(noiseless(3600, 360.0, 12.0), seed);
  std::vector<float> ra, rb, rt;
  const Pose2D p{3.0, 2.0, 0.0};
  a.scan(world, p, ra);
  b.scan(world, p, rb);
  truth.scan(world, p, rt);
  EXPECT_EQ(ra, rb) << "seed " << seed;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < ra.size(); ++i)
  {
    const double e = ra[i] - rt[i];
    sum += e;
    sum2 += e * e;
    EXPECT_GE(ra[i], config.range_min);
    EXPECT_LE(ra[i], config.range_max);
  }
  const double mean = sum / ra.size(), sd = std::sqrt(sum2 / ra.size() - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002) << "seed " << seed;
  EXPECT_NEAR(sd, 0.02, 0.002) << "seed " << seed;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
