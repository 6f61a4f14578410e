// Tests of DubinsPlanner on small synthetic maps. Statistical assertions over seeded runs.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "explorer_planner/dubins_planner.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using namespace explorer_planner;

namespace
{
OccupancyGrid emptyGrid(double w, double h, double res = 0.05, int8_t fill = explorer_core::kFree)
{
  GridGeometry g;
  g.width = static_cast<int>(std::lround(w / res));
  g.height = static_cast<int>(std::lround(h / res));
  g.resolution = res;
  return OccupancyGrid(g, fill);
}

/// Marks the world rectangle [x0, x1] x [y0, y1] with `value`.
void fillRect(OccupancyGrid& grid, double x0, double y0, double x1, double y1, int8_t value = explorer_core::kOccupied)
{
  const auto& g = grid.geometry;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx);
      const double y = g.cellCenterY(cy);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
        grid.at(cx, cy) = value;
    }
}

/// A border wall around the map.
void addBorder(OccupancyGrid& grid)
{
  const auto& g = grid.geometry;
  const double W = g.width * g.resolution;
  const double H = g.height * g.resolution;
  fillRect(grid, 0, 0, W, 0.05);
  fillRect(grid, 0, H - 0.05, W, H);
  fillRect(grid, 0, 0, 0.05, H);
  fillRect(grid, W - 0.05, 0, W, H);
}

/// 8 x 6 m room with a border; a wall from y = 0 to 4.5 m at x = 4 m, the gap above it.
OccupancyGrid wallRoom()
{
  OccupancyGrid grid = emptyGrid(8, 6);
  addBorder(grid);
  fillRect(grid, 3.9, 0.0, 4.1, 4.5);
  return grid;
}

/// From the left of wallRoom()'s wall to the right of it, goal heading free.
PlanRequest aroundTheWall()
{
  PlanRequest req;
  req.start = {2.0, 1.0, 0.0};
  req.goal = {6.0, 1.0, 0.0};
  req.use_goal_heading = false;
  return req;
}

/// The PlannerParams defaults these tests were written with, before the defaults became
/// config/planner.yaml's (issue #12): plain RRT* (no guide, one start heading), no goal search, a
/// 0.3 m start escape, no improve_iterations stop, 1000 iterations or 0.5 s. Each test turns on what
/// it is about.
PlannerParams legacyDefaults()
{
  PlannerParams p;
  p.start_escape_radius = 0.3;
  p.goal_search_radius = 0.0;
  p.max_iterations = 1000;
  p.time_budget = 0.5;
  p.improve_iterations = 0;
  p.start_headings = 1;
  p.guide_bias = 0.0;
  return p;
}

PlannerParams testParams(int seed)
{
  PlannerParams p = legacyDefaults();
  p.seed = seed;
  p.max_iterations = 1500;
  p.time_budget = 30.0;  // iterations terminate; the time budget only guards against hangs
  return p;
}

double polylineLength(const std::vector<Pose2D>& path)
{
  double l = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    l += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return l;
}

/// Every pose valid, consecutive poses no more than the spacing apart, headings forward-feasible
/// (the displacement points along the heading) and the heading change per step within 1/r.
void expectDrivable(const DubinsPlanner& planner, const PlanResult& r, int seed)
{
  const PlannerParams& p = planner.params();
  ASSERT_GE(r.path.size(), 2u) << "seed " << seed;
  const int blocked = planner.firstBlockedIndex(r.path, r.path.front());
  EXPECT_EQ(blocked, -1) << "seed " << seed;
  if (blocked >= 0)
    ADD_FAILURE() << "blocked pose " << r.path[blocked].x << " " << r.path[blocked].y << " of " << r.path.size();
  for (std::size_t i = 1; i < r.path.size(); ++i)
  {
    const Pose2D& a = r.path[i - 1];
    const Pose2D& b = r.path[i];
    const double chord = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_LE(chord, p.path_spacing + 1e-6) << "seed " << seed << " pose " << i;
    if (chord < 1e-9)
      continue;
    // Arc of radius >= r through a and b: heading change at most 2 asin(chord / 2r).
    const double max_turn = 2.0 * std::asin(std::min(1.0, chord / (2.0 * p.turning_radius))) + 1e-6;
    EXPECT_LE(std::abs(explorer_core::normalizeAngle(b.yaw - a.yaw)), max_turn) << "seed " << seed << " pose " << i;
    const double along = (b.x - a.x) * std::cos(a.yaw) + (b.y - a.y) * std::sin(a.yaw);
    EXPECT_GT(along, 0.0) << "seed " << seed << " pose " << i << ": edge driven backwards";
  }
}
}  // namespace

TEST(DubinsMath, StraightAndTurn)
{
  EXPECT_NEAR(dubinsDistance({0, 0, 0}, {2, 0, 0}, 0.2), 2.0, 1e-9);
  // A U-turn to the parallel lane 2r to the left: a half circle, pi r.
  EXPECT_NEAR(dubinsDistance({0, 0, 0}, {0, 0.4, M_PI}, 0.2), M_PI * 0.2, 1e-9);
  // Forward only: reaching a point straight behind needs a loop, longer than the straight line.
  EXPECT_GT(dubinsDistance({0, 0, 0}, {-1, 0, 0}, 0.2), 2.0);
  // The asymmetry the planner keeps on purpose.
  EXPECT_GT(std::abs(dubinsDistance({0, 0, 0}, {1, 0.3, 1.0}, 0.2) - dubinsDistance({1, 0.3, 1.0}, {0, 0, 0}, 0.2)), 0.1);
  EXPECT_NEAR(dubinsDistanceToPoint({0, 0, 0}, 2.0, 0.0, 0.2), 2.0, 1e-6);
}

TEST(DubinsMath, EveryCurveArrivesAndIsNoShorterThanTheChord)
{
  // Random pose pairs, including near-degenerate ones (close, aligned, opposite headings).
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i)
  {
    const double scale = i % 4 == 0 ? 0.01 : 2.0;
    const Pose2D a{scale * u(rng), scale * u(rng), M_PI * u(rng)};
    Pose2D b{scale * u(rng), scale * u(rng), M_PI * u(rng)};
    if (i % 7 == 0)
      b.yaw = a.yaw;
    if (i % 11 == 0)
      b.yaw = a.yaw + M_PI;
    const double len = dubinsDistance(a, b, 0.2);
    ASSERT_TRUE(std::isfinite(len)) << "pair " << i;
    EXPECT_GE(len, std::hypot(b.x - a.x, b.y - a.y) - 1e-9) << "pair " << i;
    EXPECT_LE(len, std::hypot(b.x - a.x, b.y - a.y) + 4.0 * M_PI * 0.2 + 1e-9) << "pair " << i;
    const auto poses = sampleDubins(a, b, 0.2, 0.01);
    if (poses.empty())
      continue;
    const Pose2D& last = poses.back();
    EXPECT_LE(std::hypot(b.x - last.x, b.y - last.y), 0.01 + 1e-6) << "pair " << i;
    EXPECT_LE(std::abs(explorer_core::normalizeAngle(b.yaw - last.yaw)), 0.01 / 0.2 + 1e-6) << "pair " << i;
  }
}

// Found by fuzz_planner: for poses 1e17 m apart, length / spacing was cast to int (undefined
// behaviour; on x86 a single pose came back as if the curve were sampled).
TEST(DubinsMath, SamplingRefusesCurvesTooLongToSample)
{
  EXPECT_TRUE(sampleDubins(Pose2D{0, 0, 0}, Pose2D{1e17, 0, 0}, 0.2, 0.1).empty());
  EXPECT_TRUE(sampleDubins(Pose2D{0, 0, 0}, Pose2D{std::nan(""), 0, 0}, 0.2, 0.1).empty());
  EXPECT_EQ(sampleDubins(Pose2D{0, 0, 0}, Pose2D{1, 0, 0}, 0.2, 0.1).size(), 10u);
}

// Found by fuzz_planner (UBSan: signed overflow): with goal_search_radius > 0, a goal 1e12 m away
// gave a centre cell near INT_MIN and the search's centre + d overflowed. Fails before the fix in
// the sanitizer pass (scripts/test --sanitize=address,undefined), where the overflow aborts.
TEST(DubinsPlanner, FarGoalWithGoalSearchIsRefusedCleanly)
{
  PlannerParams params = legacyDefaults();
  params.goal_search_radius = 0.5;
  params.max_iterations = 50;
  DubinsPlanner planner(params);
  planner.setMap(emptyGrid(8, 6));
  PlanRequest req;
  req.start = Pose2D{1.0, 1.0, 0.0};
  req.goal = Pose2D{-1e12, 1.0, 0.0};
  const PlanResult r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::kGoalInvalid) << r.message;
  EXPECT_FALSE(r.goal_moved);
}

TEST(DubinsPlanner, FreeSpaceMatchesAnalyticDubinsDistance)
{
  OccupancyGrid grid = emptyGrid(8, 6);
  for (int seed = 1; seed <= 10; ++seed)
  {
    DubinsPlanner planner(testParams(seed));
    planner.setMap(grid);
    PlanRequest req;
    req.start = {1.0, 1.0, 0.3 * seed};
    req.goal = {6.5, 4.5, -0.5 * seed};
    const PlanResult r = planner.plan(req);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << "seed " << seed << ": " << r.message;
    const double analytic = dubinsDistance(req.start, req.goal, 0.2);
    EXPECT_NEAR(r.stats.final_length, analytic, 0.01 * analytic) << "seed " << seed;
    EXPECT_NEAR(polylineLength(r.path), analytic, 0.01 * analytic) << "seed " << seed;
    EXPECT_NEAR(r.path.back().x, req.goal.x, 1e-6);
    EXPECT_NEAR(r.path.back().y, req.goal.y, 1e-6);
    EXPECT_NEAR(std::abs(explorer_core::normalizeAngle(r.path.back().yaw - req.goal.yaw)), 0.0, 1e-6);
    EXPECT_NEAR(r.stats.lower_bound, analytic, 1e-9);
    expectDrivable(planner, r, seed);
  }
}

TEST(DubinsPlanner, GoalBehindWallIsReachedAroundIt)
{
  OccupancyGrid grid = wallRoom();
  int successes = 0;
  const int runs = 10;
  for (int seed = 1; seed <= runs; ++seed)
  {
    DubinsPlanner planner(testParams(seed));
    planner.setMap(grid);
    const PlanRequest req = aroundTheWall();
    const PlanResult r = planner.plan(req);
    if (r.status != PlanStatus::kSuccess)
      continue;
    ++successes;
    expectDrivable(planner, r, seed);
    EXPECT_NEAR(std::hypot(r.path.back().x - 6.0, r.path.back().y - 1.0), 0.0, planner.params().goal_tolerance);
    double max_y = 0.0;
    for (const auto& p : r.path)
      max_y = std::max(max_y, p.y);
    EXPECT_GT(max_y, 4.5 + planner.params().clearance() - 0.05) << "seed " << seed << ": did not go around the wall";
    // Much longer than the blocked straight line, as it must be.
    EXPECT_GT(r.stats.final_length, 8.0) << "seed " << seed;
  }
  EXPECT_GE(successes, 9) << successes << " of " << runs << " seeds";
}

namespace
{
/// The paper's Fig. 8 situation, a sharp turn: two 0.5 m corridors side by side, separated by a
/// 0.1 m wall, joined at their right end. Turning back needs a lateral extent of at least 2r for any
/// forward curve; the robot centre has 1.1 - 2 * 0.177 = 0.746 m, so r = 0.2 m fits and r = 0.4 m
/// cannot, whatever the planner does.
OccupancyGrid hairpinMap()
{
  OccupancyGrid grid = emptyGrid(4, 1.5, 0.05, explorer_core::kOccupied);
  fillRect(grid, 0.2, 0.2, 3.6, 1.3, explorer_core::kFree);
  fillRect(grid, 0.2, 0.7, 3.0, 0.8, explorer_core::kOccupied);
  return grid;
}
}  // namespace

TEST(DubinsPlanner, SharpTurnPassesWithSmallRadiusAndFailsCleanlyWithLarge)
{
  const OccupancyGrid grid = hairpinMap();
  PlanRequest req;
  req.start = {0.6, 0.45, 0.0};
  req.goal = {0.6, 1.05, M_PI};
  int small_ok = 0;
  const int runs = 10;
  for (int seed = 1; seed <= runs; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.safety_margin = 0.0;
    p.turning_radius = 0.2;
    p.max_iterations = 3000;  // a narrow passage: more samples
    DubinsPlanner planner(p);
    planner.setMap(grid);
    const PlanResult r = planner.plan(req);
    if (r.status == PlanStatus::kSuccess)
    {
      ++small_ok;
      expectDrivable(planner, r, seed);
      double max_x = 0.0;
      for (const auto& q : r.path)
        max_x = std::max(max_x, q.x);
      EXPECT_GT(max_x, 3.0) << "seed " << seed;  // around the end of the middle wall
    }
    else
      std::printf("seed %d: %s: %s\n", seed, toString(r.status), r.message.c_str());
  }
  EXPECT_GE(small_ok, 9) << small_ok << " of " << runs;

  for (int seed = 1; seed <= 3; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.safety_margin = 0.0;
    p.turning_radius = 0.4;
    p.max_iterations = 800;
    DubinsPlanner planner(p);
    planner.setMap(grid);
    const PlanResult r = planner.plan(req);
    EXPECT_EQ(r.status, PlanStatus::kNoSolution) << "seed " << seed << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    // The best partial path is returned, valid, and does not claim the goal.
    if (!r.path.empty())
    {
      EXPECT_TRUE(r.partial);
      EXPECT_EQ(planner.firstBlockedIndex(r.path, r.path.front()), -1);
      EXPECT_GT(std::hypot(r.path.back().x - req.goal.x, r.path.back().y - req.goal.y), p.goal_tolerance);
    }
  }
}

TEST(DubinsPlanner, StartHeadingsLetTheRobotTurnInPlaceInADeadEnd)
{
  // A 0.6 m dead-end corridor, the robot facing its closed end: the centre has 0.6 - 0.354 =
  // 0.246 m of lateral room, less than the 2r = 0.4 m any forward U-turn needs.
  OccupancyGrid grid = emptyGrid(4, 1, 0.05, explorer_core::kOccupied);
  fillRect(grid, 0.2, 0.2, 3.6, 0.8, explorer_core::kFree);
  PlanRequest req;
  req.start = {3.2, 0.5, 0.0};
  req.goal = {0.8, 0.5, 0.0};
  req.use_goal_heading = false;
  for (int seed = 1; seed <= 3; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.safety_margin = 0.0;
    p.max_iterations = 800;
    DubinsPlanner dubins_only(p);
    dubins_only.setMap(grid);
    EXPECT_EQ(dubins_only.plan(req).status, PlanStatus::kNoSolution) << "seed " << seed;

    p.start_headings = 8;
    DubinsPlanner turning(p);
    turning.setMap(grid);
    const PlanResult r = turning.plan(req);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << "seed " << seed << ": " << r.message;
    expectDrivable(turning, r, seed);
    // The path starts where the robot stands, turned round, and runs straight down the corridor.
    EXPECT_NEAR(r.path.front().x, 3.2, 1e-6);
    EXPECT_NEAR(r.path.front().y, 0.5, 1e-6);
    EXPECT_NEAR(std::abs(explorer_core::normalizeAngle(r.path.front().yaw)), M_PI, 0.3) << "seed " << seed;
    EXPECT_LT(r.stats.final_length, 2.4 + 2 * p.goal_tolerance + 0.05) << "seed " << seed;
  }
}

TEST(DubinsPlanner, GuidedSamplingThroughANarrowDoor)
{
  // Two rooms joined by a 0.5 m door in a wall at x = 3: 0.15 m of lateral room for the centre.
  OccupancyGrid grid = emptyGrid(6, 3);
  addBorder(grid);
  fillRect(grid, 2.95, 0.0, 3.05, 1.25);
  fillRect(grid, 2.95, 1.75, 3.05, 3.0);
  PlanRequest req;
  req.start = {1.0, 2.4, M_PI / 2};
  req.goal = {5.0, 0.6, 0.0};
  req.use_goal_heading = false;
  const int runs = 10;
  auto successes = [&](double guide_bias) {
    int ok = 0;
    for (int seed = 1; seed <= runs; ++seed)
    {
      PlannerParams p = testParams(seed);
      p.safety_margin = 0.0;
      p.max_iterations = 100;
      p.guide_bias = guide_bias;
      DubinsPlanner planner(p);
      planner.setMap(grid);
      const PlanResult r = planner.plan(req);
      if (r.status == PlanStatus::kSuccess)
      {
        ++ok;
        expectDrivable(planner, r, seed);
      }
    }
    return ok;
  };
  const int uniform = successes(0.0);
  const int guided = successes(0.5);
  std::printf("narrow door, 100 iterations: %d of %d uniform, %d of %d guided\n", uniform, runs, guided, runs);
  EXPECT_GE(guided, 9) << guided << " of " << runs;
  EXPECT_GE(guided, uniform + 3) << "guided " << guided << ", uniform " << uniform;
}

TEST(DubinsPlanner, GuideChainThroughAWindingCorridor)
{
  // A 6 x 6 m serpentine: three walls, each leaving a 1 m gap at alternating ends, so the way from
  // the bottom-left corridor to the top-left one is about 22 m with six sharp turns. The guide chain
  // (grid A* path moved off the inflation border, fed to RRT* in order as its first samples)
  // reaches the goal within tens of iterations; uniform sampling rarely does within 100.
  OccupancyGrid grid = emptyGrid(6, 6);
  addBorder(grid);
  fillRect(grid, 0.0, 1.45, 5.0, 1.55);
  fillRect(grid, 1.0, 2.95, 6.0, 3.05);
  fillRect(grid, 0.0, 4.45, 5.0, 4.55);
  PlanRequest req;
  req.start = {0.8, 0.75, M_PI};  // facing the wall behind it: the start headings turn it round
  req.goal = {0.8, 5.25, 0.0};
  const int runs = 10;
  int chained = 0;
  for (int seed = 1; seed <= runs; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.max_iterations = 150;  // the chain's work is done by then (and the test stays quick)
    p.guide_bias = 0.5;
    p.start_headings = 8;
    p.early_stop_ratio = 0.0;
    DubinsPlanner planner(p);
    planner.setMap(grid);
    for (bool heading : {false, true})
    {
      req.use_goal_heading = heading;
      const PlanResult r = planner.plan(req);
      ASSERT_EQ(r.status, PlanStatus::kSuccess) << "seed " << seed << ": " << r.message;
      expectDrivable(planner, r, seed);
      EXPECT_LE(std::hypot(r.path.back().x - req.goal.x, r.path.back().y - req.goal.y), p.goal_tolerance + 1e-6)
          << "seed " << seed;
      EXPECT_GT(r.stats.final_length, 18.0) << "seed " << seed;  // no way through a wall
      ASSERT_GE(r.stats.first_solution_iteration, 1) << "seed " << seed;
      if (r.stats.first_solution_iteration <= 100)
        ++chained;
    }
  }
  std::printf("winding corridor: first solution within 100 iterations in %d of %d runs\n", chained, 2 * runs);
  EXPECT_GE(chained, 2 * runs - 2);

  // Plain uniform RRT* on the same query, for contrast: far fewer runs reach the goal that early.
  int uniform = 0;
  for (int seed = 1; seed <= runs; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.max_iterations = 100;
    p.start_headings = 8;
    DubinsPlanner planner(p);
    planner.setMap(grid);
    req.use_goal_heading = false;
    uniform += planner.plan(req).status == PlanStatus::kSuccess ? 1 : 0;
  }
  std::printf("winding corridor, uniform sampling, 100 iterations: %d of %d\n", uniform, runs);
  EXPECT_LE(uniform, 2);
}

TEST(DubinsPlanner, PostProcessingKeepsOffTheWallOfAWideCorridor)
{
  // A corridor 10 m long and 1.4 m wide; start and goal 0.3 m from its lower wall. The shortest path
  // runs along that wall at the bare margin; the guide and the tree run down the middle.
  OccupancyGrid grid = emptyGrid(11, 2.0, 0.05, explorer_core::kOccupied);
  fillRect(grid, 0.3, 0.3, 10.7, 1.7, explorer_core::kFree);
  PlanRequest req;
  req.start = {0.8, 0.6, 0.0};
  req.goal = {10.0, 0.6, 0.0};
  req.use_goal_heading = false;
  // Median distance [m] from the wall of the poses of the corridor's middle 5 m, and the length.
  const auto run = [&](double weight, int seed, double& length) {
    PlannerParams p;
    p.seed = seed;
    p.clearance_weight = weight;
    DubinsPlanner planner(p);
    planner.setMap(grid);
    const PlanResult r = planner.plan(req);
    EXPECT_EQ(r.status, PlanStatus::kSuccess) << r.message;
    expectDrivable(planner, r, seed);
    std::vector<double> d;
    for (const auto& q : r.path)
      if (q.x > 3.0 && q.x < 8.0)
        d.push_back(std::min(q.y - 0.3, 1.7 - q.y));
    length = r.stats.final_length;
    if (d.empty())
      return 0.0;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
  };
  for (int seed = 1; seed <= 5; ++seed)
  {
    double kept_length = 0.0, shortest_length = 0.0;
    const double kept = run(PlannerParams{}.clearance_weight, seed, kept_length);
    const double shortest = run(0.0, seed, shortest_length);
    // Measured: 0.46-0.50 m from the wall for 0.3-0.4 % more length; 0.30 m without the price.
    EXPECT_GE(kept, 0.4) << "seed " << seed;
    EXPECT_LE(shortest, 0.35) << "seed " << seed << ": the shortest path no longer runs along the wall";
    EXPECT_LE(kept_length, 1.02 * shortest_length) << "seed " << seed;
  }
}

TEST(DubinsPlanner, FirstBlockedIndex)
{
  OccupancyGrid grid = emptyGrid(6, 4);
  DubinsPlanner planner(testParams(1));
  planner.setMap(grid);
  std::vector<Pose2D> path;
  for (int i = 0; i <= 100; ++i)
    path.push_back({0.5 + 0.05 * i, 2.0, 0.0});  // x from 0.5 to 5.5
  EXPECT_EQ(planner.firstBlockedIndex(path, path.front()), -1);
  // An obstacle appears at x = 3.0: blocked from the first pose within the clearance of it.
  fillRect(grid, 2.95, 1.9, 3.05, 2.1);
  planner.setMap(grid);
  const double clearance = planner.params().clearance();
  int expected = -1;
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const auto& g = grid.geometry;
    const auto c = g.worldToCell(path[i].x, path[i].y);
    // Obstacle cell centres at x = 2.975 and 3.025; the clearance is measured between cell centres.
    const double d = std::min(std::abs(g.cellCenterX(c.x) - 2.975), std::abs(g.cellCenterX(c.x) - 3.025));
    if (d <= clearance + 1e-6)
    {
      expected = static_cast<int>(i);
      break;
    }
  }
  ASSERT_GT(expected, 0);
  EXPECT_EQ(planner.firstBlockedIndex(path, path.front()), expected);
  EXPECT_EQ(planner.firstBlockedIndex(path, path.front(), 80), -1);  // the part after the obstacle is clear
  // Sparse poses: a blocked point between two valid poses is caught too (index of the pose after it).
  const std::vector<Pose2D> sparse{{1.0, 2.0, 0.0}, {5.0, 2.0, 0.0}};
  EXPECT_EQ(planner.firstBlockedIndex(sparse, sparse.front()), 1);
}

TEST(DubinsPlanner, BadInputsAreTyped)
{
  OccupancyGrid grid = emptyGrid(6, 4);
  addBorder(grid);
  fillRect(grid, 2.0, 1.0, 3.0, 3.0);
  fillRect(grid, 4.5, 0.5, 5.5, 1.5, explorer_core::kUnknown);
  DubinsPlanner planner(testParams(3));
  PlanRequest req;
  req.start = {1.0, 2.0, 0.0};
  req.goal = {4.0, 3.5, 0.0};
  EXPECT_EQ(planner.plan(req).status, PlanStatus::kNoMap);
  planner.setMap(grid);

  auto statusOf = [&](Pose2D start, Pose2D goal, double budget = 0.0) {
    PlanRequest r = req;
    r.start = start;
    r.goal = goal;
    r.time_budget = budget;
    const PlanResult res = planner.plan(r);
    EXPECT_FALSE(res.message.empty());
    return res.status;
  };
  EXPECT_EQ(statusOf({-1.0, 2.0, 0.0}, req.goal), PlanStatus::kStartInvalid);           // outside
  EXPECT_EQ(statusOf({2.5, 2.0, 0.0}, req.goal), PlanStatus::kStartInvalid);            // in the obstacle
  EXPECT_EQ(statusOf({NAN, 2.0, 0.0}, req.goal), PlanStatus::kStartInvalid);            // NaN
  EXPECT_EQ(statusOf(req.start, {2.5, 2.0, 0.0}), PlanStatus::kGoalInvalid);            // in the obstacle
  EXPECT_EQ(statusOf(req.start, {1.9, 2.0, 0.0}), PlanStatus::kGoalInvalid);            // inside the inflation
  EXPECT_EQ(statusOf(req.start, {10.0, 2.0, 0.0}), PlanStatus::kGoalInvalid);           // outside
  EXPECT_EQ(statusOf(req.start, {4.0, 3.5, INFINITY}), PlanStatus::kGoalInvalid);       // inf
  EXPECT_EQ(statusOf(req.start, req.goal, NAN), PlanStatus::kInvalidRequest);
  // A start inside the inflated zone (not on an obstacle) is accepted: the robot must be able to leave.
  EXPECT_EQ(statusOf({1.9, 2.0, M_PI}, {1.0, 3.5, 0.0}), PlanStatus::kSuccess);
  // Unknown: free by default, refused when forbidden.
  EXPECT_EQ(statusOf(req.start, {5.0, 1.0, 0.0}), PlanStatus::kSuccess);
  PlannerParams p = testParams(3);
  p.unknown_policy = "forbidden";
  DubinsPlanner strict(p);
  strict.setMap(grid);
  PlanRequest r = req;
  r.goal = {5.0, 1.0, 0.0};
  EXPECT_EQ(strict.plan(r).status, PlanStatus::kGoalInvalid);
  r.start = {5.0, 1.0, 0.0};
  r.goal = req.goal;
  EXPECT_EQ(strict.plan(r).status, PlanStatus::kStartInvalid);
  // near_start: unknown around the start is allowed.
  p.unknown_policy = "near_start";
  DubinsPlanner lenient(p);
  lenient.setMap(grid);
  EXPECT_EQ(lenient.plan(r).status, PlanStatus::kSuccess);
}

TEST(DubinsPlanner, TimeBudgetHoldsAndSeedsReproduce)
{
  // The budget: a huge iteration count must stop on time (checked loosely; tests never assert
  // wall-clock figures, but a budget that is ignored would run for minutes here).
  OccupancyGrid grid = wallRoom();
  PlannerParams p = testParams(5);
  p.early_stop_ratio = 0.0;
  DubinsPlanner planner(p);
  planner.setMap(grid);
  PlanRequest req;
  req.start = {2.0, 1.0, 0.0};
  req.goal = {6.0, 1.0, 0.0};
  req.max_iterations = 100000000;
  req.time_budget = 0.3;
  const PlanResult r = planner.plan(req);
  EXPECT_LT(r.stats.planning_time, 3.0);
  EXPECT_LT(r.stats.iterations, 100000000u);
  // The benchmark's CPU-time clock holds the budget too.
  PlanRequest cpu = req;
  cpu.cpu_time = true;
  const PlanResult c = planner.plan(cpu);
  EXPECT_LT(c.stats.planning_time, 3.0);
  EXPECT_LT(c.stats.iterations, 100000000u);
  // Same seed, same iterations: the same path.
  PlanRequest q = req;
  q.max_iterations = 600;
  q.time_budget = 30.0;
  const PlanResult a = planner.plan(q);
  const PlanResult b = planner.plan(q);
  ASSERT_EQ(a.status, PlanStatus::kSuccess) << a.message;
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_DOUBLE_EQ(a.stats.cost, b.stats.cost);
  EXPECT_DOUBLE_EQ(a.stats.final_length, b.stats.final_length);
  // Post-processing never lengthens the tree's path.
  EXPECT_LE(a.stats.final_length, a.stats.cost + 1e-6);
  EXPECT_GE(a.stats.final_length, a.stats.lower_bound - 1e-6);
}

TEST(DubinsPlanner, EarlyStopNearLowerBound)
{
  OccupancyGrid grid = emptyGrid(8, 6);
  PlannerParams p = testParams(2);
  p.early_stop_ratio = 0.05;
  p.max_iterations = 100000;
  DubinsPlanner planner(p);
  planner.setMap(grid);
  PlanRequest req;
  req.start = {1.0, 1.0, 0.0};
  req.goal = {6.0, 4.0, 0.0};
  const PlanResult r = planner.plan(req);
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  EXPECT_LT(r.stats.iterations, 100000u);
  EXPECT_LE(r.stats.final_length, 1.05 * r.stats.lower_bound + 1e-9);
}

TEST(DubinsPlanner, ARequestSeedGivesAnotherTreeReproducibly)
{
  OccupancyGrid grid = wallRoom();
  PlannerParams p = testParams(1);
  p.max_iterations = 300;
  DubinsPlanner planner(p);
  planner.setMap(grid);
  PlanRequest req = aroundTheWall();
  const PlanResult base = planner.plan(req);
  req.seed = 1;  // the params' own seed: the same tree
  const PlanResult same = planner.plan(req);
  EXPECT_EQ(same.stats.tree_nodes, base.stats.tree_nodes);
  EXPECT_DOUBLE_EQ(same.stats.cost, base.stats.cost);
  req.seed = 2;
  const PlanResult other = planner.plan(req);
  const PlanResult other_again = planner.plan(req);
  EXPECT_EQ(other.stats.tree_nodes, other_again.stats.tree_nodes);
  EXPECT_DOUBLE_EQ(other.stats.cost, other_again.stats.cost);
  EXPECT_TRUE(other.stats.tree_nodes != base.stats.tree_nodes || other.stats.cost != base.stats.cost)
      << "seed 2 gave seed 1's tree";
}

TEST(DubinsPlanner, AGoalTooCloseToAWallIsMovedWithinTheSearchRadius)
{
  OccupancyGrid grid = emptyGrid(8, 6);
  addBorder(grid);
  fillRect(grid, 5.0, 0.0, 5.2, 6.0);  // a wall at x = 5.0
  PlannerParams p = testParams(1);
  PlanRequest req;
  req.start = {1.0, 3.0, 0.0};
  req.goal = {4.85, 3.0, 0.0};  // 0.15 m from the wall: clearance 0.277 m is required
  req.use_goal_heading = false;
  {
    DubinsPlanner refusing(p);
    refusing.setMap(grid);
    const PlanResult r = refusing.plan(req);
    EXPECT_EQ(r.status, PlanStatus::kGoalInvalid) << r.message;
  }
  p.goal_search_radius = 0.3;
  DubinsPlanner planner(p);
  planner.setMap(grid);
  const PlanResult r = planner.plan(req);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_TRUE(r.goal_moved);
  expectDrivable(planner, r, 1);
  const Pose2D end = r.path.back();
  // The nearest valid position: 0.277 m from the wall face, about 0.13 m back from the goal.
  EXPECT_LE(std::hypot(end.x - req.goal.x, end.y - req.goal.y), 0.3 + p.goal_tolerance);
  EXPECT_LT(end.x, 5.0 - p.clearance() + 0.06);
  EXPECT_NE(r.message.find("moved to"), std::string::npos) << r.message;

  // Nothing valid within the radius (the goal inside the wall's thickness and beyond): refused.
  req.goal = {5.1, 3.0, 0.0};
  p.goal_search_radius = 0.1;
  DubinsPlanner small(p);
  small.setMap(grid);
  EXPECT_EQ(small.plan(req).status, PlanStatus::kGoalInvalid);
}

TEST(DubinsPlanner, ImproveIterationsStopsSoonAfterTheFirstSolution)
{
  // Around a wall, where the Dubins lower bound (the straight line) is far below any path: early
  // stopping by ratio never triggers, so without improve_iterations the planner runs to the limit.
  OccupancyGrid grid = wallRoom();
  PlannerParams p = testParams(3);
  p.early_stop_ratio = 0.0;
  p.max_iterations = 3000;
  PlanRequest req = aroundTheWall();
  DubinsPlanner full(p);
  full.setMap(grid);
  const PlanResult a = full.plan(req);
  ASSERT_EQ(a.status, PlanStatus::kSuccess);
  EXPECT_EQ(a.stats.iterations, 3000u);

  p.improve_iterations = 300;
  DubinsPlanner quick(p);
  quick.setMap(grid);
  const PlanResult b = quick.plan(req);
  ASSERT_EQ(b.status, PlanStatus::kSuccess);
  expectDrivable(quick, b, 3);
  EXPECT_LT(b.stats.iterations, 3000u);
  EXPECT_GE(b.stats.iterations, 300u);
  // Same seed, same tree up to the first solution: the first solution came at most
  // iterations - 300 iterations in, and the path is no worse than 10 % above the full run's.
  EXPECT_LE(b.stats.final_length, 1.10 * a.stats.final_length);

  p.improve_iterations = -1;
  std::string why;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("improve_iterations"), std::string::npos) << why;
}

namespace
{
/// A wall across an 8 x 6 m room with one door 0.5 m wide: 0.354 m of robot fits, but not with the
/// full 0.10 m margin on both sides (the door's centre is 0.275 m from the jambs' cell centres).
OccupancyGrid narrowDoorRoom()
{
  OccupancyGrid grid = emptyGrid(8, 6);
  addBorder(grid);
  fillRect(grid, 3.9, 0.0, 4.1, 2.75);
  fillRect(grid, 3.9, 3.25, 4.1, 6.0);
  return grid;
}

/// From one side of narrowDoorRoom()'s door to the other, goal heading free.
PlanRequest throughTheDoor()
{
  PlanRequest req;
  req.start = {2.0, 3.0, 0.0};
  req.goal = {6.0, 3.0, 0.0};
  req.use_goal_heading = false;
  return req;
}
}  // namespace

TEST(DubinsPlanner, ANarrowDoorIsPassedWithTheNarrowMarginOnly)
{
  const OccupancyGrid grid = narrowDoorRoom();
  const PlanRequest req = throughTheDoor();
  unsigned narrow_ok = 0;
  for (int seed = 1; seed <= 5; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.max_iterations = 5000;  // as the exploration stack runs it (config/planner.yaml)
    DubinsPlanner planner(p);
    planner.setMap(grid);
    const PlanResult r = planner.plan(req);
    if (r.status != PlanStatus::kSuccess)
    {
      std::printf("seed %d: %s: %s\n", seed, toString(r.status), r.message.c_str());
      continue;
    }
    EXPECT_DOUBLE_EQ(r.safety_margin, planner.params().narrow_safety_margin) << "seed " << seed;
    EXPECT_NE(r.message.find("narrow"), std::string::npos) << r.message;
    // Valid with the margin it was planned with; "blocked" with the full one (the door).
    EXPECT_EQ(planner.firstBlockedIndex(r.path, r.path.front(), 0, r.safety_margin), -1) << "seed " << seed;
    EXPECT_GE(planner.firstBlockedIndex(r.path, r.path.front()), 0) << "seed " << seed;
    narrow_ok += r.status == PlanStatus::kSuccess;
  }
  // Sampling through a door with 6 cm to spare: statistically (a failed goal is retried with
  // another seed by the exploration loop).
  EXPECT_GE(narrow_ok, 4u);

  // Without the second try the door is closed.
  PlannerParams strict = testParams(1);
  strict.narrow_safety_margin = strict.safety_margin;
  DubinsPlanner planner(strict);
  planner.setMap(grid);
  EXPECT_EQ(planner.plan(req).status, PlanStatus::kNoSolution);
  // And a wide passage keeps the full margin.
  DubinsPlanner wide(testParams(1));
  wide.setMap(wallRoom());
  const PlanResult r = wide.plan(aroundTheWall());
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_DOUBLE_EQ(r.safety_margin, wide.params().safety_margin);
}

// A goal inside a passage too narrow for the full margin (a 0.5 m corridor 2 m long: 0.275 m from
// the walls' cell centres, 0.277 m needed, nothing better within goal_search_radius) was refused as
// GOAL_INVALID, although the frontier detector calls it reachable and a path through the same
// corridor would have been planned with the narrow margin. It gets the narrow margin too.
TEST(DubinsPlanner, AGoalInsideANarrowPassageIsReachedWithTheNarrowMargin)
{
  OccupancyGrid grid = emptyGrid(8, 6);
  addBorder(grid);
  fillRect(grid, 3.0, 0.0, 5.0, 2.75);
  fillRect(grid, 3.0, 3.25, 5.0, 6.0);
  PlanRequest req;
  req.start = {1.5, 3.0, 0.0};
  req.goal = {4.0, 3.0, 0.0};
  req.use_goal_heading = false;
  PlannerParams p = testParams(1);
  p.max_iterations = 5000;
  p.goal_search_radius = 0.3;
  DubinsPlanner planner(p);
  planner.setMap(grid);
  const PlanResult r = planner.plan(req);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_DOUBLE_EQ(r.safety_margin, p.narrow_safety_margin);
  EXPECT_NE(r.message.find("narrow passage"), std::string::npos) << r.message;
  EXPECT_EQ(planner.firstBlockedIndex(r.path, r.path.front(), 0, r.safety_margin), -1);
  EXPECT_LE(std::hypot(r.path.back().x - req.goal.x, r.path.back().y - req.goal.y), p.goal_tolerance + 1e-9);

  // Without the second try it is refused, as before; and a goal closer to a wall than even the
  // narrow margin allows is refused with the full margin's message and the narrow try's.
  PlannerParams strict = p;
  strict.narrow_safety_margin = strict.safety_margin;
  DubinsPlanner refusing(strict);
  refusing.setMap(grid);
  EXPECT_EQ(refusing.plan(req).status, PlanStatus::kGoalInvalid);
  req.goal = {4.0, 2.9, 0.0};  // 0.175 m from the cell centres of the lower wall
  PlannerParams nosearch = p;
  nosearch.goal_search_radius = 0.0;  // (with the search it moves to the corridor's middle)
  DubinsPlanner exact(nosearch);
  exact.setMap(grid);
  const PlanResult tight = exact.plan(req);
  EXPECT_EQ(tight.status, PlanStatus::kGoalInvalid) << tight.message;
  EXPECT_NE(tight.message.find("(keeping narrow_safety_margin:"), std::string::npos) << tight.message;
}

TEST(DubinsPlanner, AGoalCutOffOnTheGridFailsWithoutRunningRrtStar)
{
  // The narrow door, closed to the full margin on the grid: the full-margin try ends before RRT*
  // runs (it used to spend all 5000 iterations, seconds with the tree spread over a building).
  OccupancyGrid grid = narrowDoorRoom();
  const PlanRequest req = throughTheDoor();
  PlannerParams p = testParams(1);
  p.max_iterations = 5000;
  p.guide_bias = 0.0;  // the grid check does not depend on the guide
  PlannerParams strict = p;
  strict.narrow_safety_margin = strict.safety_margin;
  DubinsPlanner full(strict);
  full.setMap(grid);
  const PlanResult closed = full.plan(req);
  EXPECT_EQ(closed.status, PlanStatus::kNoSolution);
  EXPECT_EQ(closed.stats.iterations, 0u);
  EXPECT_TRUE(closed.path.empty());
  EXPECT_NE(closed.message.find("0.277 m of clearance"), std::string::npos) << closed.message;
  EXPECT_NE(closed.message.find("cut off"), std::string::npos) << closed.message;

  // The door walled up: no margin gets through, and the message says both were tried.
  fillRect(grid, 3.9, 2.7, 4.1, 3.3);
  DubinsPlanner both(p);
  both.setMap(grid);
  const PlanResult walled = both.plan(req);
  EXPECT_EQ(walled.status, PlanStatus::kNoSolution);
  EXPECT_EQ(walled.stats.iterations, 0u);
  EXPECT_NE(walled.message.find("(keeping narrow_safety_margin: no way to the goal"), std::string::npos)
      << walled.message;
  EXPECT_NE(walled.message.find("0.217 m of clearance"), std::string::npos) << walled.message;

  // A goal that is reachable only with corner cutting on the grid is cut off too: the rule of
  // explorer_core::shortestGridPath, which the frontier wavefront shares. Two free cells that touch
  // only at a corner, in a map of obstacles, for an almost point robot.
  OccupancyGrid pinch = emptyGrid(1.0, 1.0, 0.05, explorer_core::kOccupied);
  fillRect(pinch, 0.2, 0.2, 0.5, 0.5, explorer_core::kFree);
  fillRect(pinch, 0.51, 0.51, 0.8, 0.8, explorer_core::kFree);  // cell (10, 10) touches (9, 9) at a corner
  PlannerParams point = p;
  point.robot_radius = 0.01;
  point.safety_margin = 0.0;
  point.narrow_safety_margin = 0.0;
  point.turning_radius = 0.01;
  DubinsPlanner corner(point);
  corner.setMap(pinch);
  PlanRequest diag;
  diag.start = {0.325, 0.325, M_PI / 4};
  diag.goal = {0.675, 0.675, M_PI / 4};
  diag.use_goal_heading = false;
  const PlanResult r = corner.plan(diag);
  EXPECT_EQ(r.status, PlanStatus::kNoSolution) << r.message;
  EXPECT_EQ(r.stats.iterations, 0u);
}

TEST(DubinsPlanner, ANarrowDoorBesideTheRobotBeatsALongDetour)
{
  // A wall across the room: a door 0.5 m wide right between start and goal, and a wide gap at
  // the far end. Keeping the full margin means going round through the gap (about 3.5 times as
  // long); the narrow door wins.
  OccupancyGrid grid = emptyGrid(8, 8);
  addBorder(grid);
  fillRect(grid, 3.9, 0.0, 4.1, 1.75);
  fillRect(grid, 3.9, 2.25, 4.1, 6.8);  // the gap: y 6.8 to the border at 7.95
  PlanRequest req;
  req.start = {3.0, 2.0, 0.0};
  req.goal = {5.0, 2.0, 0.0};
  req.use_goal_heading = false;
  unsigned narrow_ok = 0;
  for (int seed = 1; seed <= 3; ++seed)
  {
    PlannerParams p = testParams(seed);
    p.max_iterations = 5000;
    DubinsPlanner planner(p);
    planner.setMap(grid);
    const PlanResult r = planner.plan(req);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << "seed " << seed << ": " << r.message;
    if (r.safety_margin != p.narrow_safety_margin)
    {
      std::printf("seed %d: %s\n", seed, r.message.c_str());
      continue;
    }
    EXPECT_NE(r.message.find("narrow passage"), std::string::npos) << r.message;
    EXPECT_LT(r.stats.final_length, 4.0) << "seed " << seed;
    EXPECT_EQ(planner.firstBlockedIndex(r.path, r.path.front(), 0, r.safety_margin), -1) << "seed " << seed;
    ++narrow_ok;
  }
  EXPECT_GE(narrow_ok, 2u);

  // Off: the full margin and the detour.
  PlannerParams off = testParams(1);
  off.narrow_detour_ratio = 0.0;
  DubinsPlanner planner(off);
  planner.setMap(grid);
  const PlanResult r = planner.plan(req);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_DOUBLE_EQ(r.safety_margin, off.safety_margin);
  EXPECT_GT(r.stats.final_length, 8.0);

  PlannerParams bad = testParams(1);
  bad.narrow_detour_ratio = 0.5;
  std::string why;
  EXPECT_FALSE(bad.validate(&why));
  EXPECT_NE(why.find("narrow_detour_ratio"), std::string::npos) << why;
}

TEST(DubinsPlanner, OneCellOfNoiseAtAJambDoesNotBlockAFollowedPath)
{
  // A straight path through a 0.5 m door, 3 cm off its centre line, planned with the narrow
  // margin: it keeps 0.04 m to the jambs' cells.
  OccupancyGrid grid = emptyGrid(8, 6);
  addBorder(grid);
  fillRect(grid, 3.9, 0.0, 4.1, 2.75);
  fillRect(grid, 3.9, 3.25, 4.1, 6.0);
  std::vector<Pose2D> path;
  for (double x = 2.0; x <= 6.0; x += 0.05)
    path.push_back({x, 2.97, 0.0});
  DubinsPlanner planner(testParams(1));
  planner.setMap(grid);
  const PlannerParams& p = planner.params();
  const double narrow = p.narrow_safety_margin;
  ASSERT_EQ(planner.firstBlockedIndex(path, path.front(), 0, narrow), -1);

  // The mapper marks one more cell of the jamb's face occupied (a beam's endpoint rounded into
  // the door): the path no longer keeps the narrow margin, but keeps what a followed path must.
  fillRect(grid, 3.95, 2.76, 4.05, 2.79);
  planner.setMap(grid);
  EXPECT_GE(planner.firstBlockedIndex(path, path.front(), 0, narrow), 0);
  EXPECT_DOUBLE_EQ(p.keepMargin(narrow), 0.0);
  EXPECT_DOUBLE_EQ(p.keepMargin(-1.0), p.safety_margin - p.keep_margin_slack);
  EXPECT_EQ(planner.firstBlockedIndex(path, path.front(), 0, p.keepMargin(narrow)), -1);

  // Something in the door itself blocks it at any margin.
  fillRect(grid, 3.95, 2.9, 4.05, 3.0);
  planner.setMap(grid);
  EXPECT_GE(planner.firstBlockedIndex(path, path.front(), 0, p.keepMargin(narrow)), 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
