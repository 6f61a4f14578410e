// Frontier detection, clustering, viewpoints, reachability and gain on synthetic grids with known
// answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>

#include "explorer_core/bit_rows.h"
#include "explorer_frontiers/frontier_detector.h"
#include "explorer_frontiers/frontier_pipeline.h"

using explorer_core::Cell;
using explorer_core::GridGeometry;
using explorer_core::kFree;
using explorer_core::kOccupied;
using explorer_core::kUnknown;
using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using namespace explorer_frontiers;

namespace
{
OccupancyGrid makeGrid(int w, int h, int8_t fill, double res = 0.1)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  return OccupancyGrid(g, fill);
}

void fillRect(OccupancyGrid& g, int x0, int y0, int x1, int y1, int8_t v)
{
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      g.at(x, y) = v;
}

/// Small robot so that test geometry stays readable: dilation radius 0.15 m = 1.5 cells at 0.1 m.
FrontierParams smallRobot()
{
  FrontierParams p;
  p.robot_radius = 0.1;
  p.inflation_margin = 0.05;
  p.min_frontier_length = 0.0;
  p.max_frontier_extent = 100.0;
  return p;
}

Pose2D at(const OccupancyGrid& g, int cx, int cy) { return {g.geometry.cellCenterX(cx), g.geometry.cellCenterY(cy), 0.0}; }

std::set<std::pair<int, int>> cellsOf(const std::vector<Frontier>& fs)
{
  std::set<std::pair<int, int>> s;
  for (const Frontier& f : fs)
    for (const Cell& c : f.cells)
      s.insert({c.x, c.y});
  return s;
}
}  // namespace

TEST(Detection, FrontierCellsExactAtAFreeUnknownBorder)
{
  // Columns 0..9 free, 10..19 unknown: the frontier is column 9 (every row), with either
  // neighbourhood.
  for (int nb : {4, 8})
  {
    OccupancyGrid g = makeGrid(20, 12, kUnknown);
    fillRect(g, 0, 0, 9, 11, kFree);
    FrontierParams p = smallRobot();
    p.neighbourhood = nb;
    FrontierDetector d(p);
    std::vector<Frontier> fs;
    std::string err;
    ASSERT_TRUE(d.detect(g, fs, err)) << err;
    EXPECT_EQ(d.frontierCellCount(), 12u);
    std::set<std::pair<int, int>> want;
    for (int y = 0; y < 12; ++y)
      want.insert({9, y});
    EXPECT_EQ(cellsOf(fs), want) << "neighbourhood " << nb;
    ASSERT_EQ(fs.size(), 1u);
    EXPECT_EQ(fs[0].bbox_min.x, 9);
    EXPECT_EQ(fs[0].bbox_max.y, 11);
    EXPECT_NEAR(fs[0].centroid_x, 0.95, 1e-9);
    EXPECT_NEAR(fs[0].centroid_y, 0.6, 1e-9);
    // Facing the unknown side (+x).
    EXPECT_NEAR(fs[0].viewpoint.yaw, 0.0, 1e-6);
  }
}

TEST(Detection, DiagonalNeighbourCountsOnlyWithEight)
{
  OccupancyGrid g = makeGrid(9, 9, kFree);
  g.at(4, 4) = kUnknown;
  FrontierParams p = smallRobot();
  std::vector<Frontier> fs;
  std::string err;
  p.neighbourhood = 8;
  FrontierDetector d8(p);
  ASSERT_TRUE(d8.detect(g, fs, err));
  EXPECT_EQ(d8.frontierCellCount(), 8u);
  p.neighbourhood = 4;
  FrontierDetector d4(p);
  ASSERT_TRUE(d4.detect(g, fs, err));
  EXPECT_EQ(d4.frontierCellCount(), 4u);
  EXPECT_EQ(cellsOf(fs), (std::set<std::pair<int, int>>{{3, 4}, {5, 4}, {4, 3}, {4, 5}}));
}

TEST(Detection, ProbabilisticValuesUseTheThresholds)
{
  // A SLAM map: 12 is free, 80 an obstacle, 50 unknown (between the thresholds).
  OccupancyGrid g = makeGrid(30, 10, 12);
  fillRect(g, 20, 0, 29, 9, 50);
  FrontierParams p = smallRobot();
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err));
  EXPECT_EQ(d.frontierCellCount(), 10u);  // column 19
  // An 80 cell right on the frontier dilates it away: rows within 1.5 cells of (19, 5) vanish.
  g.at(19, 5) = 80;
  ASSERT_TRUE(d.detect(g, fs, err));
  std::set<std::pair<int, int>> got = cellsOf(fs);
  for (int y = 4; y <= 6; ++y)
    EXPECT_EQ(got.count({19, y}), 0u) << y;
  EXPECT_EQ(got.count({19, 2}), 1u);
  EXPECT_EQ(got.count({19, 8}), 1u);
}

TEST(Detection, NoFrontierCellInsideDilatedObstacles)
{
  // A wall parallel to the frontier, 2 cells away: with a 0.25 m dilation (2.5 cells) no frontier
  // cell survives; with 0.15 m (1.5 cells) all do.
  OccupancyGrid g = makeGrid(20, 10, kUnknown);
  fillRect(g, 0, 0, 9, 9, kFree);
  fillRect(g, 7, 0, 7, 9, kOccupied);
  FrontierParams p = smallRobot();
  std::vector<Frontier> fs;
  std::string err;
  FrontierDetector narrow(p);
  ASSERT_TRUE(narrow.detect(g, fs, err));
  EXPECT_EQ(narrow.frontierCellCount(), 10u);
  p.inflation_margin = 0.15;
  FrontierDetector wide(p);
  ASSERT_TRUE(wide.detect(g, fs, err));
  EXPECT_EQ(wide.frontierCellCount(), 0u);
  EXPECT_TRUE(fs.empty());
}

TEST(Clustering, CountsMinimumSizeAndSplitting)
{
  // Three frontier segments on the right edge of a free room: 20, 5 and 60 cells long.
  OccupancyGrid g = makeGrid(40, 100, kOccupied);
  fillRect(g, 1, 1, 30, 98, kFree);
  fillRect(g, 31, 2, 31, 21, kUnknown);   // 20 cells
  fillRect(g, 31, 30, 31, 34, kUnknown);  // 5 cells
  fillRect(g, 31, 38, 31, 97, kUnknown);  // 60 cells
  FrontierParams p = smallRobot();
  p.inflation_margin = 0.0;  // dilation 1 cell: the frontier column 30 keeps cells 1 away from walls
  std::vector<Frontier> fs;
  std::string err;
  {
    FrontierDetector d(p);
    ASSERT_TRUE(d.detect(g, fs, err));
    EXPECT_EQ(fs.size(), 3u);
  }
  p.min_frontier_length = 1.0;  // 10 cells at 0.1 m: the 5-cell segment goes
  {
    FrontierDetector d(p);
    ASSERT_TRUE(d.detect(g, fs, err));
    EXPECT_EQ(fs.size(), 2u);
    for (const Frontier& f : fs)
      EXPECT_GE(f.size(), 10u);
  }
  p.max_frontier_extent = 2.5;  // the 6 m segment splits into pieces no longer than 2.5 m
  {
    FrontierDetector d(p);
    ASSERT_TRUE(d.detect(g, fs, err));
    std::size_t total = 0;
    for (const Frontier& f : fs)
    {
      const double diag = std::hypot(f.bbox_max.x - f.bbox_min.x + 1, f.bbox_max.y - f.bbox_min.y + 1) * 0.1;
      EXPECT_LE(diag, 2.5 + 1e-9);
      total += f.size();
    }
    EXPECT_GE(fs.size(), 4u);  // 20 cells stay one, 60 cells become at least 3
    EXPECT_EQ(total, d.frontierCellCount() - 5u);  // all but the dropped 5-cell segment
  }
}

namespace
{
/// A 6 x 4 m map at 0.05 m: a known room (x < 3 m) whose wall (x = 3.0-3.1 m) has an 11-cell
/// (0.55 m) opening; behind it either a large unknown room, whose far wall (x = 5.95 m) was seen
/// from elsewhere, or, with `closet`, a 0.45 x 0.55 m pocket closed by walls that the lidar never
/// looked into.
OccupancyGrid doorMap(bool closet, bool far_wall = true)
{
  OccupancyGrid g = makeGrid(120, 80, kUnknown, 0.05);
  fillRect(g, 0, 0, 61, 79, kOccupied);
  fillRect(g, 1, 1, 59, 78, kFree);
  fillRect(g, 60, 35, 61, 45, kUnknown);  // the opening, not yet seen through
  if (far_wall)
    fillRect(g, 119, 0, 119, 79, kOccupied);
  if (closet)
  {
    fillRect(g, 60, 34, 70, 34, kOccupied);
    fillRect(g, 60, 46, 70, 46, kOccupied);
    fillRect(g, 70, 34, 70, 46, kOccupied);
  }
  return g;
}
}  // namespace

TEST(Clustering, ANarrowDoorIsAFrontierWhenItsClearMiddleIsShort)
{
  // The Kobuki's dilation (0.217 m) leaves 3 clear frontier cells (0.15 m) in front of a 0.55 m
  // door, less than min_frontier_length (0.5 m); with the 10 dilated frontier cells beside them
  // the frontier is 0.65 m long: a narrow frontier, with its viewpoint on a clear cell.
  FrontierParams p;
  ASSERT_NEAR(p.inflationRadius(), 0.217, 0.01);
  ASSERT_DOUBLE_EQ(p.min_frontier_length, 0.5);
  const OccupancyGrid g = doorMap(false);
  std::vector<Frontier> fs;
  std::string err;
  FrontierDetector d(p);
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  ASSERT_EQ(fs.size(), 1u);
  EXPECT_TRUE(fs[0].narrow);
  EXPECT_EQ(fs[0].size(), 3u);
  for (const Frontier& f : fs)
    for (const Cell& c : f.cells)
      EXPECT_TRUE(d.isClear(c)) << c.x << "," << c.y;
  EXPECT_EQ(fs[0].median_cell.x, 59);
  EXPECT_EQ(fs[0].median_cell.y, 40);

  p.narrow_frontiers = false;  // as before: the door's frontier is dropped, the room never entered
  FrontierDetector off(p);
  ASSERT_TRUE(off.detect(g, fs, err)) << err;
  EXPECT_TRUE(fs.empty());

  // A short clear cluster with no dilated frontier cells beside it stays noise: one unknown cell
  // in the middle of the room (8 frontier cells, 0.4 m).
  OccupancyGrid speck = doorMap(false);
  fillRect(speck, 60, 35, 61, 45, kOccupied);
  speck.at(30, 40) = kUnknown;
  p.narrow_frontiers = true;
  FrontierDetector noise(p);
  ASSERT_TRUE(noise.detect(speck, fs, err)) << err;
  EXPECT_EQ(noise.frontierCellCount(), 8u);
  EXPECT_TRUE(fs.empty());
}

TEST(Clustering, ANarrowFrontierIsKeptOnlyWhenItShowsEnoughUnknownArea)
{
  // Through the door lies an unknown room of 3 x 4 m: the narrow frontier is a goal. Behind the
  // same opening a closed 0.25 m2 pocket (a recess, the face of a block) shows too little.
  FrontierParams p;
  p.min_distance = 0.0;
  std::string err;
  const Pose2D robot{1.0, 2.0, 0.0};
  {
    FrontierPipeline pipe(p);
    ASSERT_TRUE(pipe.setMap(doorMap(false), err)) << err;
    const FrontierResult r = pipe.update(robot, 0.0);
    ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
    ASSERT_EQ(r.frontiers.size(), 1u);
    EXPECT_TRUE(r.frontiers[0].narrow);
    EXPECT_TRUE(r.frontiers[0].reachable);
    EXPECT_GE(r.frontiers[0].information_gain * 0.05 * 0.05, p.min_narrow_gain);
    EXPECT_EQ(r.selected, 0);
    // Looked through from narrow_standoff (0.6 m) in front of the door, facing it.
    EXPECT_NEAR(r.frontiers[0].viewpoint.x, 59.5 * 0.05 - p.narrow_standoff, 0.051);
    EXPECT_NEAR(r.frontiers[0].viewpoint.y, 40.5 * 0.05, 0.051);
    EXPECT_NEAR(r.frontiers[0].viewpoint.yaw, 0.0, 0.1);
  }
  {
    FrontierPipeline pipe(p);
    ASSERT_TRUE(pipe.setMap(doorMap(true), err)) << err;
    ASSERT_EQ(pipe.clusters().size(), 1u);  // detected, narrow ...
    EXPECT_TRUE(pipe.clusters()[0].narrow);
    const FrontierResult r = pipe.update(robot, 0.0);
    ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
    EXPECT_TRUE(r.frontiers.empty());  // ... but not worth a visit
    EXPECT_EQ(r.selected, -1);
    p.min_narrow_gain = 0.1;  // a smaller threshold keeps it
    FrontierPipeline lenient(p);
    ASSERT_TRUE(lenient.setMap(doorMap(true), err)) << err;
    EXPECT_EQ(lenient.update(robot, 0.0).frontiers.size(), 1u);
  }
  {
    // Its gain counts only unknown cells within the bounding box of the known ones: behind a door
    // at the edge of what is mapped (the far wall not seen), the room may as well be the outside
    // of the building, as behind a block against an outer wall, and the narrow frontier stays out.
    FrontierPipeline pipe(p);
    ASSERT_TRUE(pipe.setMap(doorMap(false, false), err)) << err;
    EXPECT_TRUE(pipe.update(robot, 0.0).frontiers.empty());
  }
}

TEST(Viewpoints, FreeReachableAndBehindWallExcluded)
{
  // Two rooms separated by a solid wall; each has a frontier (unknown space on its far side,
  // wider than gain_wall_gap, so not a stretch of wall left unseen). The robot is in the left
  // room: only the left frontier is reachable.
  OccupancyGrid g = makeGrid(60, 40, kOccupied);
  fillRect(g, 1, 1, 27, 28, kFree);   // left room
  fillRect(g, 32, 1, 57, 28, kFree);  // right room behind the wall x = 28..31
  fillRect(g, 1, 29, 26, 38, kUnknown);
  fillRect(g, 33, 29, 56, 38, kUnknown);
  FrontierParams p = smallRobot();
  FrontierPipeline pipe(p);
  std::string err;
  ASSERT_TRUE(pipe.setMap(g, err)) << err;
  ASSERT_EQ(pipe.clusters().size(), 2u);
  const FrontierResult r = pipe.update(at(g, 10, 10), 0.0);
  ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
  ASSERT_EQ(r.frontiers.size(), 2u);
  ASSERT_EQ(r.selected, 0);
  const Frontier& good = r.frontiers[0];
  const Frontier& behind = r.frontiers[1];
  EXPECT_TRUE(good.reachable);
  EXPECT_LT(good.viewpoint.x, 2.8);
  EXPECT_FALSE(behind.reachable);
  EXPECT_GT(behind.centroid_x, 3.2);
  EXPECT_EQ(behind.path_distance, -1.0);
  // The viewpoint is a free cell outside the dilated obstacles, and faces the unknown (+y).
  const Cell v = good.viewpoint_cell;
  EXPECT_TRUE(p.thresholds().isFree(g.at(v.x, v.y)));
  EXPECT_NEAR(good.viewpoint.yaw, M_PI / 2, 1e-6);
  // Straight-line lower bound and octile upper bound on the path distance.
  const Pose2D robot = at(g, 10, 10);
  const double straight = std::hypot(good.viewpoint.x - robot.x, good.viewpoint.y - robot.y);
  EXPECT_GE(good.path_distance, straight * 0.98);
  EXPECT_LE(good.path_distance, straight * 1.1 + 0.1);
  EXPECT_GT(good.information_gain, 0.0);
  EXPECT_EQ(behind.information_gain, 0.0);  // gain is computed for reachable frontiers only
  // What the robot can reach is its own room's clear cells (fewer than its 27 x 28 free cells:
  // the dilation along the walls), never the other room's: from the right room (26 x 28) fewer.
  // The explorer tells a robot cut off in a pocket from this count.
  EXPECT_GT(r.reachable_cells, 27u * 28u / 2);
  EXPECT_LE(r.reachable_cells, 27u * 28u);
  const FrontierResult right = pipe.update(at(g, 45, 10), 0.0);
  ASSERT_EQ(right.status, ReachStatus::kOk) << right.message;
  EXPECT_GT(right.reachable_cells, 26u * 28u / 2);
  EXPECT_LT(right.reachable_cells, r.reachable_cells);
  // A pose with no reachability (NaN) counts none.
  EXPECT_EQ(pipe.update(Pose2D{NAN, NAN, NAN}, 0.0).reachable_cells, 0u);
}

TEST(Viewpoints, UnreachableMedianMovesToNearestReachableCell)
{
  // A frontier along row 30 whose middle lies in a pocket (a U-shaped shelf open only towards the
  // unknown): the pocket's cluster has its median cell where the robot cannot go, so its
  // viewpoint moves to the nearest reachable clear cell.
  OccupancyGrid g = makeGrid(40, 40, kOccupied);
  fillRect(g, 1, 1, 38, 30, kFree);
  fillRect(g, 10, 31, 30, 31, kUnknown);
  fillRect(g, 17, 25, 23, 25, kOccupied);
  fillRect(g, 17, 25, 17, 30, kOccupied);
  fillRect(g, 23, 25, 23, 30, kOccupied);
  FrontierParams p = smallRobot();
  p.viewpoint_search_radius = 1.5;
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err));
  ASSERT_FALSE(fs.empty());
  ASSERT_EQ(d.computeReachability(at(g, 5, 5), fs, err), ReachStatus::kOk) << err;
  for (const Frontier& f : fs)
  {
    if (!f.reachable)
      continue;
    EXPECT_TRUE(d.isClear(f.viewpoint_cell));
    EXPECT_GE(d.pathDistance(f.viewpoint_cell), 0.0);
  }
  bool moved = false;
  for (const Frontier& f : fs)
    if (f.reachable && !(f.viewpoint_cell == f.median_cell))
    {
      moved = true;
      EXPECT_LE(std::hypot(f.viewpoint_cell.x - f.median_cell.x, f.viewpoint_cell.y - f.median_cell.y), 15.0 + 1e-9);
    }
  EXPECT_TRUE(moved);
}

TEST(Viewpoints, ARoomSeenAtASlantThroughADoorIsReachableInTheDoor)
{
  // A room seen through a door at a slant is known as a wedge that starts in the door and soon
  // narrows below what the robot can pass: here a pocket just beyond the door, then a diagonal
  // strip one cell wide, up and away (its diagonal steps have unknown side cells). The strip's
  // cells and the pocket's make one frontier whose median cell lies far up the strip, more than
  // viewpoint_search_radius from any reachable cell (doors_a, seed 3, completed at 0.76 of the
  // seeable area with such a frontier unreachable). Its cells in the pocket are reachable.
  OccupancyGrid g = makeGrid(80, 60, kUnknown);
  fillRect(g, 0, 0, 29, 59, kOccupied);
  fillRect(g, 1, 1, 27, 58, kFree);   // the robot's room
  fillRect(g, 28, 10, 29, 14, kFree); // the door in the wall x = 28..29
  fillRect(g, 30, 10, 31, 14, kFree); // the pocket beyond it
  for (int k = 0; k < 40; ++k)
    g.at(32 + k, 14 + k) = kFree;  // the strip, 5.6 m long
  FrontierParams p = smallRobot();
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  ASSERT_EQ(d.computeReachability(at(g, 10, 12), fs, err), ReachStatus::kOk) << err;
  const Frontier* wedge = nullptr;
  for (const Frontier& f : fs)
    if (f.size() >= 40)
      wedge = &f;
  ASSERT_NE(wedge, nullptr) << fs.size() << " frontiers, none with the strip";
  ASSERT_GT(wedge->median_cell.x, 32 + 10) << "the median cell should lie up the strip, beyond the search radius";
  EXPECT_FALSE(d.isClear(wedge->median_cell) && d.pathDistance(wedge->median_cell) >= 0.0)
      << "the strip must be cut off for the robot, or the test proves nothing";
  EXPECT_TRUE(wedge->reachable);
  // The pocket, or the strip's first cell beside it: where the frontier begins.
  EXPECT_LE(wedge->viewpoint_cell.x, 32) << "the viewpoint should be where the frontier begins";
  EXPECT_TRUE(d.isClear(wedge->viewpoint_cell));
  EXPECT_GE(d.pathDistance(wedge->viewpoint_cell), 0.0);
  EXPECT_NEAR(wedge->path_distance, d.pathDistance(wedge->viewpoint_cell), 1e-9);
}

/// Whether every cell within `radius` of cell c is free (the test's own reading of "roomy").
bool allFreeWithin(const OccupancyGrid& g, const Cell& c, double radius)
{
  const int r = static_cast<int>(std::ceil(radius / g.geometry.resolution));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (std::hypot(dx, dy) * g.geometry.resolution <= radius &&
          (!g.geometry.contains(Cell{c.x + dx, c.y + dy}) || g.at(c.x + dx, c.y + dy) != kFree))
        return false;
  return true;
}

/// A room of the office (0.05 m cells): a desk against the outer wall (its top face seen, its
/// side and the 0.35 m gap beneath it unknown) and, between the desk and a divider wall, a 0.5 m
/// slot. The slot's side along the desk is a frontier whose median cell has the 0.354 m Kobuki's
/// clear cells around it (the unknown desk is no obstacle), but only 0.07 m to spare at each side
/// once the desk is seen.
OccupancyGrid deskSlotRoom()
{
  OccupancyGrid g = makeGrid(100, 100, kOccupied, 0.05);
  fillRect(g, 1, 1, 98, 98, kFree);
  fillRect(g, 20, 1, 44, 21, kUnknown);    // desk x 1.00-2.25 m and the gap under it, y 0.05-1.10 m
  fillRect(g, 20, 22, 44, 22, kOccupied);  // its top face, seen from the room
  fillRect(g, 55, 1, 58, 60, kOccupied);   // the divider, x 2.75-2.95 m: the slot is x 2.25-2.75 m
  return g;
}

const Frontier* slotFrontier(const std::vector<Frontier>& fs)
{
  for (const Frontier& f : fs)
    if (f.centroid_x > 2.25 && f.centroid_x < 2.35 && f.centroid_y < 1.1)
      return &f;
  return nullptr;
}

TEST(Viewpoints, ASlotBesideADeskIsLookedIntoFromWhereTheRobotHasRoom)
{
  // The office's rooms have such slots; their goals used to lie in the slot, where the controller
  // stopped blocked at the desk once it was seen (10-13 goals given up per office run). The
  // viewpoint is now the nearest reachable place with the planner's full margin around it that
  // sees the median cell: the slot's mouth.
  const OccupancyGrid g = deskSlotRoom();
  FrontierParams p;  // Kobuki: 0.177 m, viewpoint_margin 0.10
  std::string err;
  for (const double margin : {0.0, 0.10})
  {
    p.viewpoint_margin = margin;
    FrontierDetector d(p);
    std::vector<Frontier> fs;
    ASSERT_TRUE(d.detect(g, fs, err)) << err;
    ASSERT_EQ(d.computeReachability(Pose2D{1.0, 4.0, 0.0}, fs, err), ReachStatus::kOk) << err;
    const Frontier* f = slotFrontier(fs);
    ASSERT_NE(f, nullptr);
    ASSERT_TRUE(f->reachable);
    const double vx = f->viewpoint.x, vy = f->viewpoint.y;
    const double mx = g.geometry.cellCenterX(f->median_cell.x), my = g.geometry.cellCenterY(f->median_cell.y);
    if (margin == 0.0)
    {
      EXPECT_EQ(f->viewpoint_cell, f->median_cell);  // in the slot, beside the unseen desk
      EXPECT_LT(vy, 1.1);
      continue;
    }
    SCOPED_TRACE("viewpoint (" + std::to_string(vx) + ", " + std::to_string(vy) + ")");
    EXPECT_TRUE(allFreeWithin(g, f->viewpoint_cell, p.robot_radius + p.viewpoint_margin));
    EXPECT_GT(vy, 1.15);  // out of the slot: above the desk's top face
    EXPECT_GT(vx, 2.25);                  // where the slot can be seen down
    EXPECT_LE(std::hypot(vx - mx, vy - my), p.viewpoint_search_radius + 1e-9);
    EXPECT_NEAR(f->viewpoint.yaw, std::atan2(my - vy, mx - vx), 1e-9);  // facing the median cell
    EXPECT_NEAR(f->path_distance, d.pathDistance(f->viewpoint_cell), 1e-9);
  }
}

TEST(Viewpoints, ANarrowPassageWithNoRoomNearbyIsStillEntered)
{
  // A 0.5 m passage, 3 m long, from the room to the unknown: within viewpoint_search_radius of
  // its end there is no place with the full margin, so the viewpoint stays in the passage (a
  // frontier the robot can only reach narrowly is still a goal, as through a narrow door).
  OccupancyGrid g = makeGrid(100, 160, kOccupied, 0.05);
  fillRect(g, 1, 1, 98, 60, kFree);        // the room, y up to 3.05 m
  fillRect(g, 45, 61, 54, 120, kFree);     // the passage, x 2.25-2.75 m, y to 6.05 m
  fillRect(g, 1, 121, 98, 158, kUnknown);  // a hall beyond, not seen yet
  FrontierParams p;
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  ASSERT_EQ(d.computeReachability(Pose2D{2.5, 1.5, 0.0}, fs, err), ReachStatus::kOk) << err;
  ASSERT_EQ(fs.size(), 1u);
  EXPECT_TRUE(fs[0].reachable);
  EXPECT_GT(fs[0].viewpoint.y, 5.0);  // at the passage's end
  EXPECT_FALSE(allFreeWithin(g, fs[0].viewpoint_cell, p.robot_radius + p.viewpoint_margin));
}

TEST(Reachability, RobotInsideDilatedZoneCanLeave)
{
  // The robot stands next to a wall (inside the dilated zone): frontiers stay reachable.
  OccupancyGrid g = makeGrid(30, 30, kOccupied);
  fillRect(g, 1, 1, 28, 27, kFree);
  fillRect(g, 5, 28, 25, 28, kUnknown);
  FrontierParams p = smallRobot();
  FrontierPipeline pipe(p);
  std::string err;
  ASSERT_TRUE(pipe.setMap(g, err));
  const FrontierResult r = pipe.update(at(g, 1, 10), 0.0);  // cell 1 touches the wall at x = 0
  ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
  ASSERT_EQ(r.selected, 0);
  EXPECT_TRUE(r.frontiers[0].reachable);
}

TEST(Reachability, ARobotInADoorClosedByTheDilationReachesBothRooms)
{
  // A Kobuki (0.177 m + 0.04 m dilation) stands in a 0.40 m door of a one-cell wall: the dilated
  // map closes the door, and the clear cells under the robot lie on both sides of it. Each side's
  // frontier is reachable (the wavefront starts from all of them, not from the nearest alone).
  OccupancyGrid g = makeGrid(120, 60, kOccupied, 0.05);
  fillRect(g, 1, 1, 118, 58, kFree);
  fillRect(g, 60, 1, 60, 58, kOccupied);  // the wall, x = 3.00-3.05 m
  fillRect(g, 60, 26, 60, 33, kFree);     // the door, 8 cells = 0.40 m
  fillRect(g, 20, 10, 22, 50, kUnknown);  // an unknown strip in the left room ...
  fillRect(g, 97, 10, 99, 50, kUnknown);  // ... and one in the right room
  FrontierParams p;
  p.min_frontier_length = 0.0;
  p.max_frontier_extent = 100.0;
  p.viewpoint_margin = 0.0;  // viewpoints on the strips: path distances from the door to them
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  ASSERT_GE(fs.size(), 2u);
  const Pose2D robot{g.geometry.cellCenterX(60), 1.5, 0.0};
  ASSERT_FALSE(d.isClear(g.geometry.worldToCell(robot.x, robot.y)));  // the door is closed to the dilation
  ASSERT_EQ(d.computeReachability(robot, fs, err), ReachStatus::kOk) << err;
  for (const Frontier& f : fs)
  {
    EXPECT_TRUE(f.reachable) << "frontier at x " << f.centroid_x;
    EXPECT_GT(f.path_distance, 1.5);
  }
  // From inside the left room only the left frontier is reachable: the door stays closed.
  ASSERT_EQ(d.computeReachability(Pose2D{1.5, 1.5, 0.0}, fs, err), ReachStatus::kOk) << err;
  for (const Frontier& f : fs)
    EXPECT_EQ(f.reachable, f.centroid_x < 3.0) << "frontier at x " << f.centroid_x;
}

TEST(Reachability, ADiagonalPinchIsNoWayThroughAsForThePlannersGuide)
{
  // A wall of single cells along the diagonal, dilated by less than a cell: free cells on its two
  // sides touch only at corners. A diagonal step between them would cut the wall's corners, which
  // the planner's grid guide (explorer_core::shortestGridPath) never does, so the frontier on the
  // far side is unreachable (it used to be reachable and its goals failed until blacklisted).
  OccupancyGrid g = makeGrid(40, 40, kFree);
  for (int x = 0; x < 40; ++x)
    g.at(x, x) = kOccupied;
  fillRect(g, 3, 30, 8, 32, kUnknown);  // above the diagonal
  fillRect(g, 30, 3, 32, 8, kUnknown);  // below it
  FrontierParams p = smallRobot();
  p.robot_radius = 0.02;
  p.inflation_margin = 0.0;
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  const Pose2D robot = at(g, 25, 15);  // below the diagonal
  ASSERT_TRUE(d.isClear(Cell{25, 15}));
  ASSERT_EQ(d.computeReachability(robot, fs, err), ReachStatus::kOk) << err;
  bool below = false, above = false;
  for (const Frontier& f : fs)
  {
    const bool is_below = f.centroid_y < f.centroid_x;
    EXPECT_EQ(f.reachable, is_below) << "frontier at (" << f.centroid_x << ", " << f.centroid_y << ")";
    (is_below ? below : above) = true;
  }
  EXPECT_TRUE(below && above);
  EXPECT_LT(d.pathDistance(Cell{15, 25}), 0.0);
  EXPECT_GT(d.pathDistance(Cell{20, 10}), 0.0);
}

TEST(Reachability, TheWavefrontReachesExactlyTheCellsAFourConnectedFillDoes)
{
  // Diagonal steps need both cells beside them, so what the wavefront reaches is what a
  // 4-connected flood fill over the clear cells reaches from the same start cells (every clear
  // cell under the footprint). Seeded random clutter, a Kobuki on a 5 cm grid.
  std::mt19937 rng(11);
  FrontierParams p;
  p.min_frontier_length = 0.0;
  p.max_frontier_extent = 100.0;
  int compared = 0, pinched = 0;
  for (int trial = 0; trial < 30; ++trial)
  {
    const int w = 80, h = 70;
    OccupancyGrid g = makeGrid(w, h, kFree, 0.05);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1), len(1, 12);
    for (int k = 0; k < 25; ++k)
    {
      const int x = ux(rng), y = uy(rng);
      if (rng() % 2)
        fillRect(g, x, y, std::min(w - 1, x + len(rng)), y, kOccupied);
      else
        fillRect(g, x, y, x, std::min(h - 1, y + len(rng)), kOccupied);
    }
    for (int k = 0; k < 3; ++k)
    {
      const int x = ux(rng), y = uy(rng);
      fillRect(g, x, y, std::min(w - 1, x + 4), std::min(h - 1, y + 4), kUnknown);
    }
    FrontierDetector d(p);
    std::vector<Frontier> fs;
    std::string err;
    ASSERT_TRUE(d.detect(g, fs, err)) << err;
    Cell rc{-1, -1};
    for (int tries = 0; tries < 200 && rc.x < 0; ++tries)
    {
      const Cell c{ux(rng), uy(rng)};
      if (d.isClear(c))
        rc = c;
    }
    if (rc.x < 0)
      continue;
    ASSERT_EQ(d.computeReachability(at(g, rc.x, rc.y), fs, err), ReachStatus::kOk) << err;
    // The reference: the detector's start cells, then a fill over clear cells with 4 or 8 neighbours.
    const int r = static_cast<int>(std::ceil(p.robot_radius / 0.05));
    auto fill = [&](int neighbours) {
      std::vector<uint8_t> seen(static_cast<std::size_t>(w) * h, 0);
      std::vector<Cell> stack;
      auto visit = [&](const Cell& c) {
        if (g.geometry.contains(c) && d.isClear(c) && !seen[g.geometry.index(c)])
        {
          seen[g.geometry.index(c)] = 1;
          stack.push_back(c);
        }
      };
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (dx * dx + dy * dy <= r * r)
            visit(Cell{rc.x + dx, rc.y + dy});
      while (!stack.empty())
      {
        const Cell c = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if ((dx != 0) != (dy != 0) || (neighbours == 8 && dx != 0 && dy != 0))
              visit(Cell{c.x + dx, c.y + dy});
      }
      return seen;
    };
    const std::vector<uint8_t> four = fill(4), eight = fill(8);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const std::size_t i = g.geometry.index(Cell{x, y});
        ASSERT_EQ(d.pathDistance(Cell{x, y}) >= 0.0, four[i] != 0)
            << "trial " << trial << ", cell (" << x << ", " << y << "), robot in (" << rc.x << ", " << rc.y << ")";
        pinched += eight[i] && !four[i];  // reached only through a corner
      }
    ++compared;
  }
  EXPECT_GE(compared, 20);
  EXPECT_GT(pinched, 0);  // the clutter does make pockets behind corner pinches
}

TEST(BadInput, ClearErrorsOrEmptyResultsNeverACrash)
{
  FrontierParams p = smallRobot();
  FrontierPipeline pipe(p);
  std::string err;
  // No map yet.
  EXPECT_EQ(pipe.update(Pose2D{}, 0.0).status, ReachStatus::kNoMap);
  // Empty grid.
  EXPECT_FALSE(pipe.setMap(OccupancyGrid(), err));
  EXPECT_NE(err.find("no cells"), std::string::npos) << err;
  EXPECT_EQ(pipe.update(Pose2D{}, 0.0).status, ReachStatus::kNoMap);
  // Data length other than width x height.
  OccupancyGrid bad = makeGrid(10, 10, kFree);
  bad.data.resize(99);
  EXPECT_FALSE(pipe.setMap(bad, err));
  EXPECT_NE(err.find("99"), std::string::npos) << err;
  // All unknown: a valid map with no frontier.
  ASSERT_TRUE(pipe.setMap(makeGrid(10, 10, kUnknown), err));
  FrontierResult r = pipe.update(Pose2D{0.5, 0.5, 0.0}, 0.0);
  EXPECT_EQ(r.status, ReachStatus::kOk) << r.message;
  EXPECT_TRUE(r.frontiers.empty());
  EXPECT_EQ(r.selected, -1);
  // Robot outside the map, inside an obstacle, NaN.
  OccupancyGrid g = makeGrid(20, 20, kFree);
  fillRect(g, 15, 0, 19, 19, kUnknown);
  fillRect(g, 2, 2, 8, 8, kOccupied);
  ASSERT_TRUE(pipe.setMap(g, err));
  r = pipe.update(Pose2D{-5.0, 1.0, 0.0}, 0.0);
  EXPECT_EQ(r.status, ReachStatus::kPoseOutsideMap);
  EXPECT_NE(r.message.find("-5"), std::string::npos) << r.message;
  EXPECT_EQ(r.selected, -1);
  for (const Frontier& f : r.frontiers)
    EXPECT_FALSE(f.reachable);
  r = pipe.update(at(g, 5, 5), 0.0);
  EXPECT_EQ(r.status, ReachStatus::kPoseInObstacle);
  EXPECT_EQ(r.selected, -1);
  r = pipe.update(Pose2D{std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0}, 0.0);
  EXPECT_EQ(r.status, ReachStatus::kPoseNotFinite);
  // And a sane pose still works afterwards.
  r = pipe.update(at(g, 11, 12), 0.0);
  EXPECT_EQ(r.status, ReachStatus::kOk);
  EXPECT_EQ(r.selected, 0);
}

TEST(Gain, MoreUnknownVisibleMeansMoreGain)
{
  // Two frontiers at equal distance: one opens onto a big unknown hall, the other onto a 1-cell
  // deep unknown niche closed by a wall.
  // The room spans x = 3.1..8.9 m, wider than the sensor range, so the niche cannot see the hall.
  OccupancyGrid g = makeGrid(120, 40, kUnknown);
  fillRect(g, 30, 0, 90, 39, kOccupied);
  fillRect(g, 31, 1, 89, 38, kFree);
  fillRect(g, 30, 15, 30, 24, kFree);  // opening to the left hall (x < 30, all unknown)
  fillRect(g, 90, 15, 90, 24, kUnknown);
  fillRect(g, 91, 14, 91, 25, kOccupied);
  FrontierParams p = smallRobot();
  p.min_distance = 0.0;
  p.sensor_range = 2.5;
  FrontierPipeline pipe(p);
  std::string err;
  ASSERT_TRUE(pipe.setMap(g, err));
  Pose2D robot = at(g, 60, 20);
  robot.yaw = M_PI;  // facing the hall, so that heading change does not decide
  const FrontierResult r = pipe.update(robot, 0.0);
  ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
  const Frontier* hall = nullptr;
  const Frontier* niche = nullptr;
  for (const Frontier& f : r.frontiers)
    (f.centroid_x < 6.0 ? hall : niche) = &f;
  ASSERT_TRUE(hall && niche);
  EXPECT_TRUE(hall->reachable && niche->reachable);
  EXPECT_GT(hall->information_gain, 5 * niche->information_gain);
  EXPECT_LE(niche->information_gain, 12.0);  // at most the niche's 10 cells (+ wall ends)
  ASSERT_GE(r.selected, 0);
  EXPECT_EQ(&r.frontiers[r.selected], hall);  // the combined cost prefers the hall
}

namespace
{
/// The ranked frontiers of `g` for a small robot at `robot`, with wall gaps closed or not.
FrontierResult rankedWithGapClosing(const OccupancyGrid& g, const Pose2D& robot, bool closes)
{
  FrontierParams p = smallRobot();
  p.gain_closes_gaps = closes;
  FrontierPipeline pipe(p);
  std::string err;
  EXPECT_TRUE(pipe.setMap(g, err)) << err;
  return pipe.update(robot, 0.0);
}
}  // namespace

TEST(Gain, AStretchOfWallHiddenBehindABlockDoesNotLetTheRaysOutButADoorDoes)
{
  // A room (5 cm cells) against the outside of the building (all unknown below y = 39). A block
  // 1.5 m long stands against the outer wall: its front face and the upper parts of its sides are
  // known, its inside, its feet and the wall behind it are not. Beside each foot, 0.5 x 0.5 m of
  // unknown shadow makes a frontier. The top wall has a 1 m door onto unknown space.
  OccupancyGrid g = makeGrid(200, 140, kUnknown, 0.05);
  fillRect(g, 19, 39, 180, 120, kOccupied);
  fillRect(g, 20, 40, 179, 119, kFree);
  fillRect(g, 30, 120, 49, 120, kFree);       // the door
  fillRect(g, 80, 39, 109, 60, kUnknown);     // the block and the wall behind it, unseen ...
  fillRect(g, 80, 60, 109, 60, kOccupied);    // ... but its front face
  fillRect(g, 80, 50, 80, 60, kOccupied);     // and the upper parts of its sides
  fillRect(g, 109, 50, 109, 60, kOccupied);
  fillRect(g, 70, 40, 79, 49, kUnknown);      // the shadows beside its feet
  fillRect(g, 110, 40, 119, 49, kUnknown);
  auto gains = [&](bool closes, double& foot, double& door) {
    const FrontierResult r = rankedWithGapClosing(g, at(g, 100, 80), closes);
    ASSERT_EQ(r.status, ReachStatus::kOk) << r.message;
    foot = door = -1.0;
    for (const Frontier& f : r.frontiers)
    {
      ASSERT_TRUE(f.reachable);
      if (f.centroid_y > 5.9)
        door = f.information_gain;
      else if (f.centroid_x < 4.1 && f.centroid_y < 2.6)
        foot = f.information_gain;
    }
    ASSERT_GE(foot, 0.0) << "no frontier at the block's left foot";
    ASSERT_GE(door, 0.0) << "no frontier at the door";
  };
  double foot_open = 0, door_open = 0, foot_closed = 0, door_closed = 0;
  gains(false, foot_open, door_open);
  gains(true, foot_closed, door_closed);
  // Without closing, the foot's rays run on through the unseen wall into the outside: more than
  // the shadow, the block and the gap behind it could ever show (10 x 10 + 30 x 20 cells).
  EXPECT_GT(foot_open, 700.0);
  // Closed: the wall behind the block (a 1.5 m run between known wall cells, nothing free beside
  // it) stops the rays; what is left is the shadow and the block's inside (352 cells against 956
  // when this was written).
  std::printf("[gain] foot %.0f -> %.0f, door %.0f -> %.0f cells\n", foot_open, foot_closed, door_open, door_closed);
  EXPECT_LT(foot_closed, 0.5 * foot_open);
  // The door keeps its gain: its row holds free cells, and nothing closes the space beyond it.
  EXPECT_EQ(door_closed, door_open);
  EXPECT_GT(door_closed, 3.0 * foot_closed);
}

TEST(Gain, AnOpeningBetweenTwoThickWallEndsKeepsItsGain)
{
  // The maze (explore_maze: a first attempt in CI, 1 of 3 runs at speed 4): a 1.9 m opening in
  // a wall 3 cells (15 cm) thick, at the end of a wall that goes on up beside it. The opening's
  // first row has the room's free cells below it and stays open; its second and third rows are
  // runs between the same two wall ends with only unknown cells beside them. Closed as walls, they
  // stopped every ray through the opening (a gain of 0.19 m2 instead of 4.1 m2), the frontier
  // showed less than min_frontier_gain and the run ended `complete` at 0.24 of the maze. A run
  // stacked on an open run of the same opening is open too.
  OccupancyGrid g = makeGrid(200, 140, kUnknown, 0.05);
  fillRect(g, 19, 19, 180, 82, kOccupied);
  fillRect(g, 20, 20, 179, 79, kFree);     // the room, its top wall rows 80..82
  fillRect(g, 100, 80, 137, 82, kUnknown);  // the opening: 38 cells, not seen from inside yet
  fillRect(g, 98, 83, 99, 139, kOccupied);  // the wall that goes on up from its left end
  auto doorGain = [&](bool closes) {
    const FrontierResult r = rankedWithGapClosing(g, at(g, 118, 50), closes);
    EXPECT_EQ(r.status, ReachStatus::kOk) << r.message;
    for (const Frontier& f : r.frontiers)
      if (f.reachable && f.centroid_y > 3.8)
        return f.information_gain;
    ADD_FAILURE() << "no reachable frontier in the opening";
    return -1.0;
  };
  const double open = doorGain(false), closed = doorGain(true);
  std::printf("[gain] opening between thick wall ends: %.0f cells, %.0f with gaps closed\n", open, closed);
  EXPECT_GT(open, 1000.0);
  EXPECT_EQ(closed, open);
}

TEST(Gain, WallGapsOnPackedRowsEqualARowAndColumnScanOfTheCells)
{
  // detail::closeWallGaps against the plain definition, on seeded random grids of rectangles
  // (widths that are not multiples of 64, runs across word boundaries, both directions).
  std::mt19937 rng(7);
  const explorer_core::OccupancyThresholds th;
  int stacked = 0;  // runs open only for being stacked on an opening: the grids exercise the rule
  for (int trial = 0; trial < 40; ++trial)
  {
    const int w = 1 + static_cast<int>(rng() % 200), h = 1 + static_cast<int>(rng() % 90);
    const int max_run = static_cast<int>(rng() % 45);
    OccupancyGrid g = makeGrid(w, h, kUnknown);
    for (int r = 0; r < 30; ++r)
    {
      const int x0 = static_cast<int>(rng() % w), y0 = static_cast<int>(rng() % h);
      const int x1 = std::min(w - 1, x0 + static_cast<int>(rng() % 50));
      const int y1 = std::min(h - 1, y0 + static_cast<int>(rng() % 20));
      const int8_t v[] = { kFree, kUnknown, kOccupied, 50 };
      fillRect(g, x0, y0, x1, y1, v[rng() % 4]);
    }
    for (int k = 0; k < w * h / 10; ++k)  // single cells: dashed walls
      g.data[rng() % g.data.size()] = rng() % 2 ? kOccupied : kUnknown;
    // The definition: runs of 1..max_run unknown cells between two obstacle cells ...
    std::vector<uint8_t> expected(g.data.size(), 0);
    struct Run
    {
      int line, a, b;  // the unknown cells a+1..b-1 of line `line`
      bool open;
    };
    auto scan = [&](int n, int len, auto cell) {
      std::vector<Run> runs;
      for (int i = 0; i < n; ++i)
        for (int a = 0; a < len; ++a)
        {
          if (!th.isOccupied(g.data[cell(i, a)]))
            continue;
          int b = a + 1;
          while (b < len && th.isUnknown(g.data[cell(i, b)]))
            ++b;
          if (!(b < len && th.isOccupied(g.data[cell(i, b)]) && b - a - 1 >= 1 && b - a - 1 <= max_run))
            continue;
          // ... that are not openings: no free cell beside the run (across it) ...
          bool beside_free = false;
          for (int c = a + 1; c < b; ++c)
            for (int j : { i - 1, i + 1 })
              beside_free = beside_free || (j >= 0 && j < n && th.isFree(g.data[cell(j, c)]));
          runs.push_back(Run{i, a, b, beside_free});
        }
      // ... and not stacked on an opening: a run of the next line with a cell across one of its own.
      for (bool changed = true; changed;)
      {
        changed = false;
        for (Run& r : runs)
          for (const Run& s : runs)
            if (!r.open && s.open && std::abs(s.line - r.line) == 1 && s.a + 1 <= r.b - 1 && r.a + 1 <= s.b - 1)
            {
              r.open = changed = true;
              ++stacked;
            }
      }
      for (const Run& r : runs)
        if (!r.open)
          for (int c = r.a + 1; c < r.b; ++c)
            expected[cell(r.line, c)] = 1;
    };
    scan(h, w, [&](int y, int x) { return static_cast<std::size_t>(y) * w + x; });
    scan(w, h, [&](int x, int y) { return static_cast<std::size_t>(y) * w + x; });
    const int words = explorer_core::packedWords(w);
    std::vector<uint64_t> fr(static_cast<std::size_t>(words) * h), un(fr.size()), out(fr.size(), ~0ull);
    for (int y = 0; y < h; ++y)
      explorer_core::packRow(g.data.data() + static_cast<std::size_t>(y) * w, w, th, &fr[y * words], &un[y * words],
                             nullptr);
    detail::WallGapScratch scratch;
    detail::closeWallGaps(fr.data(), un.data(), w, h, words, max_run, out.data(), scratch);
    int wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        wrong += ((out[y * words + (x >> 6)] >> (x & 63)) & 1) != expected[static_cast<std::size_t>(y) * w + x];
    EXPECT_EQ(wrong, 0) << "trial " << trial << ": " << w << " x " << h << ", max_run " << max_run;
  }
  EXPECT_GT(stacked, 20);
}

TEST(Reachability, ViewpointDistancesGoRoundWallsAndLeaveTheRobotsWavefront)
{
  // Two rooms side by side, joined by a door at their bottom end; a frontier at the top of each
  // and one on the left room's outer wall. The robot stands in the door.
  OccupancyGrid g = makeGrid(60, 40, kOccupied);
  fillRect(g, 1, 1, 27, 38, kFree);
  fillRect(g, 32, 1, 57, 38, kFree);
  fillRect(g, 28, 1, 31, 8, kFree);  // the door
  fillRect(g, 5, 39, 20, 39, kUnknown);
  fillRect(g, 40, 39, 55, 39, kUnknown);
  fillRect(g, 0, 20, 0, 30, kUnknown);
  FrontierParams p = smallRobot();
  FrontierDetector d(p);
  std::vector<Frontier> fs;
  std::string err;
  ASSERT_TRUE(d.detect(g, fs, err)) << err;
  ASSERT_EQ(fs.size(), 3u);
  const Pose2D robot = at(g, 29, 4);
  ASSERT_EQ(d.computeReachability(robot, fs, err), ReachStatus::kOk) << err;
  std::vector<double> before;
  for (const Frontier& f : fs)
  {
    ASSERT_TRUE(f.reachable);
    before.push_back(d.pathDistance(f.viewpoint_cell));
  }
  const std::vector<double> m = d.viewpointDistances(fs, {0, 1, 2});
  ASSERT_EQ(m.size(), 9u);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_EQ(m[a * 3 + a], 0.0);
    for (int b = 0; b < 3; ++b)
    {
      EXPECT_TRUE(std::isfinite(m[a * 3 + b]));
      EXPECT_EQ(m[a * 3 + b], m[b * 3 + a]);
      const double straight = std::hypot(fs[a].viewpoint.x - fs[b].viewpoint.x, fs[a].viewpoint.y - fs[b].viewpoint.y);
      EXPECT_GE(m[a * 3 + b], straight * 0.98);
    }
  }
  // The robot's wavefront is left as it was.
  for (std::size_t i = 0; i < fs.size(); ++i)
    EXPECT_EQ(d.pathDistance(fs[i].viewpoint_cell), before[i]);
  // Between the two tops: down to the door and up again, well over the 3.5 m straight line, and
  // about the two robot distances (the robot stands on that way).
  int top_left = -1, top_right = -1;
  for (int i = 0; i < 3; ++i)
    if (fs[i].viewpoint.y > 3.0)
      (fs[i].viewpoint.x < 2.8 ? top_left : top_right) = i;
  ASSERT_GE(top_left, 0);
  ASSERT_GE(top_right, 0);
  const double across = m[top_left * 3 + top_right];
  EXPECT_GT(across, 2.0 * std::hypot(fs[top_left].viewpoint.x - fs[top_right].viewpoint.x, 0.0));
  EXPECT_NEAR(across, before[top_left] + before[top_right], 0.5);
  // Each entry is what a wavefront from that viewpoint alone finds (early stop or not), within
  // the footprint the robot's own wavefront starts from.
  for (int a = 0; a < 3; ++a)
  {
    std::vector<Frontier> again = fs;
    ASSERT_EQ(d.computeReachability(fs[a].viewpoint, again, err), ReachStatus::kOk) << err;
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(m[a * 3 + b], d.pathDistance(fs[b].viewpoint_cell), p.robot_radius + 0.15) << a << " " << b;
  }
  EXPECT_TRUE(d.viewpointDistances(fs, {}).empty());
}

TEST(Reachability, ThePipelinesTourTakesTheCorridorsFarEndBeforeTheOpeningNearby)
{
  // A corridor along x, unknown beyond both ends, and an opening in its upper wall 1.5 m to the
  // right of the robot. Nearest takes the opening and comes back past the robot for the left end;
  // the tour, on the pipeline's own legs between viewpoints, takes the left end first.
  OccupancyGrid g = makeGrid(80, 14, kOccupied);
  fillRect(g, 1, 1, 78, 10, kFree);
  fillRect(g, 0, 1, 0, 10, kUnknown);
  fillRect(g, 79, 1, 79, 10, kUnknown);
  fillRect(g, 42, 11, 48, 13, kUnknown);
  const auto selected = [&](const std::string& strategy) {
    FrontierParams p = smallRobot();
    p.strategy = strategy;
    p.min_distance = 0.0;
    FrontierPipeline pipe(p);
    std::string err;
    EXPECT_TRUE(pipe.setMap(g, err)) << err;
    EXPECT_EQ(pipe.clusters().size(), 3u);
    const FrontierResult r = pipe.update(Pose2D{3.05, 0.55, M_PI / 2}, 0.0);
    EXPECT_EQ(r.status, ReachStatus::kOk) << r.message;
    EXPECT_EQ(r.selected, 0);
    return r.frontiers.empty() ? Pose2D{} : r.frontiers[0].viewpoint;
  };
  const Pose2D nearest = selected("nearest");
  EXPECT_GT(nearest.x, 4.0);
  EXPECT_LT(nearest.x, 5.0);
  const Pose2D tour = selected("tour");
  EXPECT_LT(tour.x, 0.5);
}

TEST(Reachability, ThePipelineTakesTheCornerBehindTheRobotBeforeTheRoomAhead)
{
  // A corridor along x (y 1.1-2.0 m). Below it, 1.2-2.0 m along, a pocket of 0.8 m2 is unknown (its
  // frontier shows 0.9 m2); above it, 5.5-8.5 m along, a room (8.7 m2 within sensor range). The
  // robot stands at 3.35 m facing +x, 1.7 m from the pocket's viewpoint and 3.7 m from the room's.
  // The paper's cost takes the room ahead and leaves the pocket behind, to come back for it later.
  // With leftovers on, clearing the pocket first costs 3.4 m more path (less than 4): pocket first.
  OccupancyGrid g = makeGrid(100, 60, kOccupied);
  fillRect(g, 1, 11, 98, 20, kFree);
  fillRect(g, 12, 1, 20, 10, kUnknown);
  fillRect(g, 55, 21, 85, 58, kUnknown);
  const auto first = [&](double leftover_gain) {
    FrontierParams p = smallRobot();
    p.min_distance = 0.0;
    p.leftover_gain = leftover_gain;
    p.leftover_detour = 4.0;
    FrontierPipeline pipe(p);
    std::string err;
    EXPECT_TRUE(pipe.setMap(g, err)) << err;
    EXPECT_EQ(pipe.clusters().size(), 2u);
    const FrontierResult r = pipe.update(Pose2D{3.35, 1.55, 0.0}, 0.0);
    EXPECT_EQ(r.status, ReachStatus::kOk) << r.message;
    EXPECT_EQ(r.selected, 0);
    EXPECT_EQ(r.frontiers.size(), 2u);
    return r.frontiers;
  };
  const std::vector<Frontier> paper = first(0.0);
  ASSERT_EQ(paper.size(), 2u);
  EXPECT_GT(paper[0].viewpoint.x, 5.5);
  const std::vector<Frontier> leftovers = first(4.0);
  ASSERT_EQ(leftovers.size(), 2u);
  EXPECT_LT(leftovers[0].viewpoint.x, 2.1);
  EXPECT_LT(leftovers[0].information_gain * 0.01, 4.0);   // the pocket is small...
  EXPECT_GT(leftovers[1].information_gain * 0.01, 4.0);   // ... the room is not
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
