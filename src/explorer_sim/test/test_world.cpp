#include <gtest/gtest.h>

#include "explorer_sim/world.h"
#include "test_world_fixtures.h"

using explorer_sim::World;

TEST(World, ClearanceToACellIsThePointToSquareDistance)
{
  explorer_core::GridGeometry g;
  g.width = g.height = 40;
  g.resolution = 0.1;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  grid.at(20, 20) = explorer_core::kOccupied;  // square [2.0, 2.1] x [2.0, 2.1]
  const World world(grid, true);
  EXPECT_NEAR(world.clearance(1.7, 2.05, 1.0), 0.3, 1e-12);           // facing a side
  EXPECT_NEAR(world.clearance(1.7, 1.6, 1.0), std::hypot(0.3, 0.4), 1e-12);  // facing a corner
  EXPECT_NEAR(world.clearance(2.05, 2.05, 1.0), 0.0, 1e-12);          // inside
  EXPECT_NEAR(world.clearance(0.5, 0.5, 0.2), 0.2, 1e-12);            // capped at the limit
  // The grid's border is solid: 0.15 m from x = 0.
  EXPECT_NEAR(world.clearance(0.15, 3.0, 1.0), 0.15, 1e-12);
  EXPECT_EQ(world.clearance(-0.1, 3.0, 1.0), 0.0);
  EXPECT_TRUE(world.overlaps(1.8, 2.05, 0.25));
  EXPECT_FALSE(world.overlaps(1.7, 2.05, 0.25));
}

TEST(World, AFreeOutsideIgnoresTheBorderButNotTheCellsNearIt)
{
  explorer_core::GridGeometry g;
  g.width = g.height = 40;
  g.resolution = 0.1;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  grid.at(20, 20) = explorer_core::kOccupied;  // square [2.0, 2.1] x [2.0, 2.1]
  grid.at(0, 30) = explorer_core::kOccupied;   // square [0.0, 0.1] x [3.0, 3.1], on the border
  const World world(grid, true, false);
  EXPECT_NEAR(world.clearance(0.15, 1.0, 1.0), 1.0, 1e-12);  // the border is no obstacle
  EXPECT_NEAR(world.clearance(-5.0, 1.0, 1.0), 1.0, 1e-12);  // far off the image: nothing
  EXPECT_NEAR(world.clearance(-0.3, 3.05, 1.0), 0.3, 1e-12);  // off the image, facing a border cell
  EXPECT_NEAR(world.clearance(-0.3, 3.5, 1.0), std::hypot(0.3, 0.4), 1e-12);  // and its corner
  EXPECT_NEAR(world.clearance(1.7, 2.05, 1.0), 0.3, 1e-12);  // inside as before
  EXPECT_FALSE(world.overlaps(-1.0, 1.0, 0.25));
  EXPECT_TRUE(world.overlaps(-0.2, 3.05, 0.25));
}

TEST(World, UnknownCellsAreSolidOnlyWhenAsked)
{
  explorer_core::OccupancyGrid grid = explorer_sim_test::boxRoom(20, 20, 0.1);
  grid.at(10, 10) = explorer_core::kUnknown;
  EXPECT_TRUE(World(grid, true).blocked(10, 10));
  EXPECT_FALSE(World(grid, false).blocked(10, 10));
  EXPECT_TRUE(World(grid, false).blocked(0, 5));
}

TEST(World, LoadNamesTheBadFile)
{
  World world;
  std::string error;
  EXPECT_FALSE(World::load("does_not_exist.yaml", true, true, world, error));
  EXPECT_NE(error.find("does_not_exist.yaml"), std::string::npos) << error;
  ASSERT_TRUE(World::load("box.yaml", true, true, world, error)) << error;
  EXPECT_EQ(world.geometry().width, 120);
  EXPECT_TRUE(world.outsideIsObstacle());
  ASSERT_TRUE(World::load("box.yaml", true, false, world, error)) << error;
  EXPECT_FALSE(world.outsideIsObstacle());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
