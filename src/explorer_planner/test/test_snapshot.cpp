// MapSnapshot and ValidityRule: clearance, unknown policy, start escape, and the safe-radius claim
// the motion validator relies on to skip samples.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "explorer_planner/map_snapshot.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using namespace explorer_planner;

namespace
{
/// The start escape radius these tests were written with (the struct default before it became
/// config/planner.yaml's 1.0 m, issue #12).
constexpr double kStartEscapeRadius = 0.3;

OccupancyGrid clutter(unsigned seed)
{
  GridGeometry g;
  g.width = 120;
  g.height = 80;
  g.resolution = 0.05;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  OccupancyGrid grid(g, explorer_core::kFree);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cx(0, g.width - 1), cy(0, g.height - 1);
  for (int i = 0; i < 60; ++i)
    grid.at(cx(rng), cy(rng)) = explorer_core::kOccupied;
  for (int i = 0; i < 40; ++i)
    grid.at(cx(rng), cy(rng)) = explorer_core::kUnknown;
  return grid;
}
}  // namespace

TEST(ValidityRule, ClearanceAndPolicies)
{
  GridGeometry g;
  g.width = 40;
  g.height = 40;
  g.resolution = 0.05;
  OccupancyGrid grid(g, explorer_core::kFree);
  grid.at(20, 20) = explorer_core::kOccupied;
  grid.at(5, 5) = explorer_core::kUnknown;
  const MapSnapshot map(grid, explorer_core::OccupancyThresholds{});
  PlannerParams p;
  p.start_escape_radius = kStartEscapeRadius;
  p.safety_margin = 0.03;  // clearance 0.207 m
  const ValidityRule rule(map, p, explorer_core::Pose2D{1.9, 1.9, 0.0});
  EXPECT_FALSE(rule.valid(g.cellCenterX(20), g.cellCenterY(20)));
  EXPECT_FALSE(rule.valid(g.cellCenterX(24), g.cellCenterY(20)));  // 0.20 m from the obstacle
  EXPECT_TRUE(rule.valid(g.cellCenterX(25), g.cellCenterY(20)));   // 0.25 m
  EXPECT_FALSE(rule.valid(-0.01, 1.0));                            // outside
  EXPECT_TRUE(rule.valid(g.cellCenterX(5), g.cellCenterY(5)));     // unknown is free by default
  p.unknown_policy = "forbidden";
  EXPECT_FALSE(ValidityRule(map, p, {1.9, 1.9, 0.0}).valid(g.cellCenterX(5), g.cellCenterY(5)));
  p.unknown_policy = "near_start";
  EXPECT_TRUE(ValidityRule(map, p, {0.3, 0.3, 0.0}).valid(g.cellCenterX(5), g.cellCenterY(5)));
  EXPECT_FALSE(ValidityRule(map, p, {1.9, 1.9, 0.0}).valid(g.cellCenterX(5), g.cellCenterY(5)));
  // Start escape: a start 0.10 m from the obstacle is valid, and so is its neighbourhood at the same
  // clearance, but not closer to the obstacle, and not far from the start.
  p.unknown_policy = "free";
  const double sx = g.cellCenterX(22), sy = g.cellCenterY(20);
  const ValidityRule escape(map, p, {sx, sy, 0.0});
  EXPECT_TRUE(escape.valid(sx, sy));
  EXPECT_TRUE(escape.valid(g.cellCenterX(23), sy));
  EXPECT_FALSE(escape.valid(g.cellCenterX(21), sy));
}

TEST(ValidityRule, EveryPositionWithinTheSafeRadiusIsValid)
{
  for (unsigned seed = 1; seed <= 5; ++seed)
  {
    const OccupancyGrid grid = clutter(seed);
    const MapSnapshot map(grid, explorer_core::OccupancyThresholds{});
    const auto& g = grid.geometry;
    PlannerParams p;
    p.start_escape_radius = kStartEscapeRadius;
    p.robot_radius = 0.1;
    p.safety_margin = 0.0;
    const ValidityRule rule(map, p, {0.0, 3.0, 0.0});
    std::mt19937 rng(seed * 101);
    std::uniform_real_distribution<double> ux(g.origin_x, g.origin_x + g.width * g.resolution);
    std::uniform_real_distribution<double> uy(g.origin_y, g.origin_y + g.height * g.resolution);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int tested = 0;
    for (int i = 0; i < 3000; ++i)
    {
      const double x = ux(rng), y = uy(rng);
      if (!rule.valid(x, y))
        continue;
      const double r = rule.safeRadius(x, y);
      if (r <= 0.0)
        continue;
      ++tested;
      for (int k = 0; k < 20; ++k)
      {
        const double a = u01(rng) * 2 * M_PI, d = r * std::sqrt(u01(rng));
        EXPECT_TRUE(rule.valid(x + d * std::cos(a), y + d * std::sin(a)))
            << "seed " << seed << " at (" << x << ", " << y << ") radius " << r;
      }
    }
    EXPECT_GT(tested, 100) << "seed " << seed;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
