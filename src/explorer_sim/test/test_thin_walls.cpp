// One-pixel walls (a row, a column, both diagonals as 8-connected staircases that touch only at
// corners) at 0.02 to 0.1 m cells: no beam gets through and no robot gets across.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "explorer_sim/simulator.h"

using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using explorer_sim::Simulator;
using explorer_sim::SimulatorParams;
using explorer_sim::World;

namespace
{
enum class Wall
{
  kRow,
  kColumn,
  kDiagonal,      ///< cells (i, i)
  kAntiDiagonal,  ///< cells (i, n - 1 - i)
};
const char* name(Wall w)
{
  return w == Wall::kRow ? "row" : w == Wall::kColumn ? "column" : w == Wall::kDiagonal ? "diagonal" : "anti-diagonal";
}

constexpr double kSide = 4.0;  ///< the world is kSide x kSide m

int cellsOf(double res) { return static_cast<int>(std::lround(kSide / res)); }

/// -1 or +1 for the two sides of the wall, 0 on it, for the cell (cx, cy) of an n x n image.
int sideOfCell(Wall wall, int n, int cx, int cy)
{
  const int k = n / 2;
  const int d = wall == Wall::kRow ? cy - k
                : wall == Wall::kColumn ? cx - k
                : wall == Wall::kDiagonal ? cx - cy
                                          : cx + cy - (n - 1);
  return d < 0 ? -1 : (d > 0 ? 1 : 0);
}

/// The side of a world point; 2 off the image.
int sideOf(const World& world, Wall wall, double x, double y)
{
  const explorer_core::GridGeometry& g = world.geometry();
  const explorer_core::Cell c = g.worldToCell(x, y);
  return g.contains(c) ? sideOfCell(wall, g.width, c.x, c.y) : 2;
}

OccupancyGrid thinWall(Wall wall, double res)
{
  explorer_core::GridGeometry g;
  g.width = g.height = cellsOf(res);
  g.resolution = res;
  g.origin_x = -1.3;  // not on a round number, as a real map's origin
  g.origin_y = 0.7;
  OccupancyGrid grid(g, explorer_core::kFree);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (sideOfCell(wall, g.width, cx, cy) == 0)
        grid.at(cx, cy) = explorer_core::kOccupied;
  return grid;
}

const Wall kWalls[] = {Wall::kRow, Wall::kColumn, Wall::kDiagonal, Wall::kAntiDiagonal};
const double kResolutions[] = {0.02, 0.03, 0.05, 0.1};
}  // namespace

TEST(ThinWalls, NoBeamGetsThrough)
{
  for (bool solid : {true, false})
    for (Wall wall : kWalls)
      for (double res : kResolutions)
      {
        const World world(thinWall(wall, res), true, solid);
        const explorer_core::GridGeometry& g = world.geometry();
        const unsigned seed = 31;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        int rays = 0, hits = 0;
        for (int i = 0; i < 4000; ++i)
        {
          double x, y, a;
          if (i % 2 == 0)
          {
            // Random point, random direction.
            x = g.origin_x + u(rng) * kSide;
            y = g.origin_y + u(rng) * kSide;
            a = (2.0 * u(rng) - 1.0) * M_PI;
          }
          else
          {
            // From a cell centre at a random cell corner of the image, where the staircase's cells meet.
            const int n = g.width;
            const int cx = static_cast<int>(u(rng) * n), cy = static_cast<int>(u(rng) * n);
            const int kx = static_cast<int>(u(rng) * (n + 1)), ky = static_cast<int>(u(rng) * (n + 1));
            x = g.cellCenterX(cx);
            y = g.cellCenterY(cy);
            a = std::atan2(g.origin_y + ky * res - y, g.origin_x + kx * res - x);
          }
          const int side = sideOf(world, wall, x, y);
          if (side != -1 && side != 1)
            continue;
          ++rays;
          const explorer_core::RayHit hit = world.cast(x, y, std::cos(a), std::sin(a), 3.0 * kSide);
          hits += hit.hit;
          // Just short of where the beam stopped (or left the image) it is still on its side.
          const double r = std::max(0.0, hit.range - 1e-9);
          const int end = sideOf(world, wall, x + std::cos(a) * r, y + std::sin(a) * r);
          ASSERT_TRUE(end == side || end == 2)
              << "seed " << seed << " wall " << name(wall) << " res " << res << " outside_is_obstacle " << solid
              << " ray " << i << " from (" << x << ", " << y << ") angle " << a << " range " << hit.range
              << " crossed from side " << side << " to " << end;
        }
        EXPECT_GT(rays, 3000) << name(wall) << " res " << res;
        if (solid)
        {
          EXPECT_EQ(hits, rays) << "closed world: every beam returns; " << name(wall) << " res " << res;
        }
      }
}

TEST(ThinWalls, NoRobotGetsAcross)
{
  for (Wall wall : kWalls)
    for (double res : kResolutions)
    {
      const OccupancyGrid grid = thinWall(wall, res);
      const unsigned seed = 7;
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      int contacts = 0;
      for (int trial = 0; trial < 12; ++trial)
      {
        SimulatorParams p;
        p.world = "thin_wall";
        p.laser_noise_stddev = 0.0;
        p.laser_beams = 36;
        // A start on a random side with room for the disc; heading anywhere, mostly at the wall.
        const World probe(grid, true);
        double x, y;
        do
        {
          x = grid.geometry.origin_x + u(rng) * kSide;
          y = grid.geometry.origin_y + u(rng) * kSide;
        } while (probe.clearance(x, y, 0.3) < 0.3);
        p.start_x = x;
        p.start_y = y;
        p.start_yaw = (2.0 * u(rng) - 1.0) * M_PI;
        Simulator sim(p, World(grid, true));
        const int side = sideOf(sim.world(), wall, x, y);
        ASSERT_TRUE(side == -1 || side == 1);
        const double w = 0.4 * (2.0 * u(rng) - 1.0);
        for (int i = 0; i < 1500; ++i)
        {
          // Steer towards the wall's other side most of the time, so that it is met at many angles.
          sim.setCommand(0.5, i % 300 < 200 ? w : 0.0);
          sim.step();
          const Pose2D& q = sim.pose();
          ASSERT_EQ(sideOf(sim.world(), wall, q.x, q.y), side)
              << "seed " << seed << " wall " << name(wall) << " res " << res << " trial " << trial << " step " << i
              << " at (" << q.x << ", " << q.y << ")";
          ASSERT_FALSE(sim.world().overlaps(q.x, q.y, p.robot_radius - 1e-9)) << "trial " << trial << " step " << i;
        }
        contacts += static_cast<int>(sim.contacts());
      }
      EXPECT_GT(contacts, 0) << "the robots met the walls: " << name(wall) << " res " << res;
    }
}

TEST(ThinWalls, AFastRobotDoesNotJumpAThinWall)
{
  // 8 m/s at 10 Hz physics: 0.8 m per step, more than the disc's diameter plus the wall, so the
  // poses before and after a step can both be clear of a wall that lies between them.
  for (Wall wall : {Wall::kColumn, Wall::kDiagonal})
    for (double res : kResolutions)
    {
      SimulatorParams p;
      p.world = "thin_wall";
      p.laser_noise_stddev = 0.0;
      p.max_linear_velocity = 8.0;
      p.max_linear_acceleration = 1000.0;
      p.physics_rate = p.scan_rate = p.odom_rate = p.clock_rate = 10.0;
      const OccupancyGrid grid = thinWall(wall, res);
      const explorer_core::GridGeometry& g = grid.geometry;
      const double mid = 0.5 * kSide;
      // Column: 0.4 m left of the wall's face, heading +x. Diagonal: 0.4 m below-right of it,
      // heading across it (up-left).
      const double face = g.origin_x + (g.width / 2) * res;
      p.start_x = wall == Wall::kColumn ? face - 0.4 : g.origin_x + mid + 0.4;
      p.start_y = wall == Wall::kColumn ? g.origin_y + mid : g.origin_y + mid - 0.4;
      p.start_yaw = wall == Wall::kColumn ? 0.0 : 3.0 * M_PI / 4.0;
      Simulator sim(p, World(grid, true));
      const int side = sideOf(sim.world(), wall, p.start_x, p.start_y);
      ASSERT_TRUE(side == -1 || side == 1);
      for (int i = 0; i < 20; ++i)
      {
        sim.setCommand(8.0, 0.0);
        sim.step();
        ASSERT_EQ(sideOf(sim.world(), wall, sim.pose().x, sim.pose().y), side)
            << name(wall) << " res " << res << " step " << i << " at (" << sim.pose().x << ", " << sim.pose().y << ")";
      }
      EXPECT_EQ(sim.contacts(), 1u) << name(wall) << " res " << res;
    }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
