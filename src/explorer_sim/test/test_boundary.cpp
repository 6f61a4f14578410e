// What lies beyond the world image (outside_is_obstacle): one decision for the contact model and
// the lidar. The bug this guards against: the border was solid to the robot but transparent to
// the beams, so a robot facing an image edge with no wall drawn got /scan = inf and then touched it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "explorer_sim/simulator.h"
#include "test_world_fixtures.h"

using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using explorer_sim::Simulator;
using explorer_sim::SimulatorParams;
using explorer_sim::World;

namespace
{
/// 10 x 10 m of `res` cells, walls on the outermost pixels of the top, bottom and right edges,
/// nothing drawn on the left edge (x = 0).
OccupancyGrid openOnTheLeft(double res)
{
  const int n = static_cast<int>(std::lround(10.0 / res));
  OccupancyGrid grid = explorer_sim_test::boxRoom(n, n, res);
  for (int y = 1; y < n - 1; ++y)
    grid.at(0, y) = explorer_core::kFree;
  return grid;
}

/// At (0.6, 5.0) facing the left edge (-x), noiseless lidar 0.1 m ahead of the base centre.
SimulatorParams facingTheLeftEdge(bool outside_is_obstacle)
{
  SimulatorParams p;
  p.world = "open_on_the_left";
  p.outside_is_obstacle = outside_is_obstacle;
  p.start_x = 0.6;
  p.start_y = 5.0;
  p.start_yaw = M_PI;
  p.laser_noise_stddev = 0.0;
  p.laser_x = 0.1;
  return p;
}

/// The range of the beam straight ahead (laser x axis) in the last scan.
float ahead(const Simulator& sim)
{
  // Full circle: beam i at -pi + i * 2 pi / beams, so beams / 2 is at 0.
  return sim.scan()[static_cast<std::size_t>(sim.params().laser_beams / 2)];
}

/// Steps until the next scan (at most 1 s of sim time).
void stepToScan(Simulator& sim)
{
  for (int i = 0; i < 1000; ++i)
    if (sim.step().scan)
      return;
  FAIL() << "no scan within 1000 steps";
}

void drive(Simulator& sim, double seconds, double v, double w)
{
  const int steps = static_cast<int>(std::lround(seconds * 1e9 / sim.stepNs()));
  for (int i = 0; i < steps; ++i)
  {
    sim.setCommand(v, w);
    sim.step();
  }
}
}  // namespace

TEST(Boundary, SolidOutsideIsSeenAndTouchedAtTheImageBorder)
{
  const SimulatorParams p = facingTheLeftEdge(true);
  Simulator sim(p, World(openOnTheLeft(0.05), true, p.outside_is_obstacle));
  stepToScan(sim);
  // The laser is at x = 0.5: the image border at x = 0 is 0.5 m ahead, as a wall just outside it.
  EXPECT_NEAR(ahead(sim), 0.6 - p.laser_x, 1e-6);
  // Driving at it, the robot stops with its disc at the border: one contact, never beyond.
  drive(sim, 5.0, 0.3, 0.0);
  EXPECT_EQ(sim.contacts(), 1u);
  EXPECT_TRUE(sim.inContact());
  EXPECT_GE(sim.pose().x - p.robot_radius, -1e-9);
  EXPECT_LT(sim.pose().x - p.robot_radius, 0.01);
  stepToScan(sim);
  // The laser is now 0.08 m from the border, closer than range_min: -inf (REP-117), not +inf.
  EXPECT_TRUE(std::isinf(ahead(sim)) && ahead(sim) < 0.0f) << ahead(sim);
  // The same cells are solid to clearance() and to a beam: off the image is inside the wall.
  const World& world = sim.world();
  EXPECT_NEAR(world.clearance(0.15, 5.0, 1.0), 0.15, 1e-12);
  EXPECT_EQ(world.clearance(-0.01, 5.0, 1.0), 0.0);
  EXPECT_EQ(world.clearance(-3.0, 5.0, 1.0), 0.0);
  EXPECT_TRUE(world.outsideIsObstacle());
  std::string why;
  EXPECT_FALSE(sim.setPose(Pose2D{-1.0, 5.0, 0.0}, false, why));
}

TEST(Boundary, FreeOutsideIsNeitherSeenNorTouched)
{
  const SimulatorParams p = facingTheLeftEdge(false);
  Simulator sim(p, World(openOnTheLeft(0.05), true, p.outside_is_obstacle));
  stepToScan(sim);
  EXPECT_TRUE(std::isinf(ahead(sim)) && ahead(sim) > 0.0f) << ahead(sim);
  // The robot crosses the border and drives on off the image without a contact.
  drive(sim, 6.0, 0.5, 0.0);
  EXPECT_EQ(sim.contacts(), 0u);
  EXPECT_LT(sim.pose().x, -1.0);
  EXPECT_FALSE(sim.world().outsideIsObstacle());
  EXPECT_EQ(sim.world().clearance(-3.0, 5.0, 1.0), 1.0);
  // Off the image, looking back in: the beam sees the right-hand wall (inner face x = 9.95) it
  // would bump into, and the robot drives back in and stops at that wall.
  std::string why;
  ASSERT_TRUE(sim.setPose(Pose2D{-1.0, 5.0, 0.0}, false, why)) << why;
  stepToScan(sim);
  EXPECT_NEAR(ahead(sim), 9.95 - (-1.0 + p.laser_x), 1e-6);
  drive(sim, 30.0, 0.5, 0.0);
  EXPECT_EQ(sim.contacts(), 1u);
  EXPECT_NEAR(sim.pose().x + p.robot_radius, 9.95, 0.01);
  // A beam from off the image that misses it, or points away, returns nothing.
  const World& world = sim.world();
  EXPECT_FALSE(world.cast(-1.0, 5.0, -1.0, 0.0, 30.0).hit);
  EXPECT_FALSE(world.cast(-1.0, 11.0, 1.0, 0.0, 30.0).hit);
  EXPECT_TRUE(world.cast(-1.0, 11.0, std::cos(-0.3), std::sin(-0.3), 30.0).hit);  // enters through the top wall
  // Near the image from outside, the drawn walls still count for the disc.
  EXPECT_NEAR(world.clearance(5.0, 10.1, 1.0), 0.1, 1e-12);  // top wall: y in [9.95, 10]
}

TEST(Boundary, WallsOnTheOutermostPixelsAreSeenAtTheirRangeEitherWay)
{
  for (double res : {0.03, 0.05})
    for (bool solid : {true, false})
    {
      SimulatorParams p = facingTheLeftEdge(solid);
      p.laser_x = 0.0;
      const int n = static_cast<int>(std::lround(10.0 / res));
      Simulator sim(p, World(explorer_sim_test::boxRoom(n, n, res), true, solid));
      stepToScan(sim);
      // The wall's inner face is one cell in from the border: 0.6 - res (0.57 / 0.55 m).
      EXPECT_NEAR(ahead(sim), 0.6 - res, 1e-6) << "res " << res << " outside_is_obstacle " << solid;
      EXPECT_GE(ahead(sim), 0.54f);
      EXPECT_LE(ahead(sim), 0.57f + 1e-6f);
      drive(sim, 5.0, 0.3, 0.0);
      EXPECT_EQ(sim.contacts(), 1u) << "res " << res << " outside_is_obstacle " << solid;
      EXPECT_NEAR(sim.pose().x - p.robot_radius, res, 0.01) << "res " << res << " outside_is_obstacle " << solid;
    }
}

TEST(Boundary, ParameterDefaultsToSolid)
{
  EXPECT_TRUE(SimulatorParams().outside_is_obstacle);
  explorer_core::OccupancyGrid grid = openOnTheLeft(0.1);
  EXPECT_TRUE(World(grid, true).outsideIsObstacle());
  // The frame is not part of the image: geometry and cell indices are the image's.
  const World world(grid, true);
  EXPECT_EQ(world.geometry().width, grid.geometry.width);
  EXPECT_EQ(world.geometry().origin_x, 0.0);
  EXPECT_FALSE(world.blocked(0, 50));
  EXPECT_TRUE(world.blocked(99, 50));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
