// The seeable-area scorer on tiny worlds whose answer is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "seeable_area.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
namespace sa = explorer_core::seeable;

namespace
{
constexpr double kRes = 0.1;

/// A grid of solid cells (occupied), w x h cells of 0.1 m, origin (0, 0).
OccupancyGrid solid(int w, int h)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = kRes;
  return OccupancyGrid(g, explorer_core::kOccupied);
}

void fill(OccupancyGrid& grid, int x0, int y0, int x1, int y1, int8_t v)  // cells [x0, x1) x [y0, y1)
{
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      grid.at(x, y) = v;
}

long count(const cv::Mat& m, int x0, int y0, int x1, int y1)
{
  return cv::countNonZero(m(cv::Rect(x0, y0, x1 - x0, y1 - y0)));
}
}  // namespace

// A 3 x 3 m room with a closed 1 x 1 m room inside it (walls, no door): everything free in the big
// room is seen, nothing of the closed room, and no wall counts as free area.
TEST(SeeableArea, ClosedRoomIsNotSeeable)
{
  OccupancyGrid w = solid(32, 32);
  fill(w, 1, 1, 31, 31, explorer_core::kFree);          // 30 x 30 free cells
  fill(w, 12, 12, 24, 24, explorer_core::kOccupied);    // the inner room's walls ...
  fill(w, 13, 13, 23, 23, explorer_core::kFree);        // ... round 10 x 10 free cells
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 0.5, 0.5, 0.177, c, error)) << error;
  const sa::Params p;
  int poses = 0;
  const cv::Mat m = sa::seeableMask(w, c, p, &poses);
  EXPECT_GT(poses, 10);
  EXPECT_EQ(cv::countNonZero(m), 30 * 30 - 12 * 12);
  EXPECT_EQ(count(m, 13, 13, 23, 23), 0);
  // Unknown is as solid as a wall: the same with the inner room unknown instead of free.
  fill(w, 13, 13, 23, 23, explorer_core::kUnknown);
  EXPECT_EQ(cv::countNonZero(sa::seeableMask(w, c, p, nullptr)), 30 * 30 - 12 * 12);
}

// A 3 x 3 m room and a 1 m-wide corridor 17 m long off its east side. A robot of radius 0.6 m does
// not fit into the corridor, so with a 4 m range it sees the corridor up to 4 m beyond its
// easternmost reachable centre, and with 30 m all of it.
TEST(SeeableArea, RangeAndReachability)
{
  OccupancyGrid w = solid(212, 32);
  fill(w, 1, 1, 31, 31, explorer_core::kFree);       // room: x in [0.1, 3.1] m
  fill(w, 31, 11, 211, 21, explorer_core::kFree);    // corridor: y in [1.1, 2.1] m, to x = 21.1 m
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 1.5, 1.5, 0.6, c, error)) << error;
  // The reachable centres stay in the room, 0.6 m from its walls (centre to cell centre).
  int max_x = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 212; ++x)
      if (c.centres.at<uint8_t>(y, x))
        max_x = std::max(max_x, x);
  EXPECT_LT(max_x, 31);
  sa::Params p;
  p.robot_radius = 0.6;
  p.range = 4.0;
  p.pose_step = 0.1;  // every reachable centre is a pose
  const cv::Mat m = sa::seeableMask(w, c, p, nullptr);
  EXPECT_EQ(count(m, 1, 1, 31, 31), 30 * 30);  // the whole room
  // Corridor columns whose centre lies within 4 m of the easternmost centre, straight down the
  // corridor: (column - max_x) * 0.1 <= 4; one column of slack for the ray's cell borders.
  const int last = max_x + 40;
  EXPECT_EQ(count(m, 31, 11, last, 21), (last - 31) * 10);
  EXPECT_EQ(count(m, last + 2, 0, 212, 32), 0);
  p.range = 30.0;
  EXPECT_EQ(cv::countNonZero(sa::seeableMask(w, c, p, nullptr)), 30 * 30 + 180 * 10);
  // A narrower field of view sees the same: the robot turns on the spot.
  p.fov_deg = 90.0;
  EXPECT_EQ(cv::countNonZero(sa::seeableMask(w, c, p, nullptr)), 30 * 30 + 180 * 10);
}

// Coverage samples the map at the world cells' centres, whatever the map's origin and resolution.
TEST(SeeableArea, CoverageAgainstAShiftedFinerMap)
{
  OccupancyGrid w = solid(42, 22);
  fill(w, 1, 1, 41, 21, explorer_core::kFree);   // 4 x 2 m room
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 1.0, 1.0, 0.177, c, error)) << error;
  const cv::Mat m = sa::seeableMask(w, c, sa::Params(), nullptr);
  ASSERT_EQ(cv::countNonZero(m), 40 * 20);

  // A map at 0.05 m with its origin at (-1.03, -0.52): known (free, or a wall cell) for x < 2.1 m.
  GridGeometry mg;
  mg.width = 200;
  mg.height = 100;
  mg.resolution = 0.05;
  mg.origin_x = -1.03;
  mg.origin_y = -0.52;
  OccupancyGrid map(mg, explorer_core::kUnknown);
  for (int y = 0; y < mg.height; ++y)
    for (int x = 0; x < mg.width; ++x)
      if (mg.cellCenterX(x) < 2.1)
        map.at(x, y) = (x + y) % 7 == 0 ? explorer_core::kOccupied : explorer_core::kFree;
  // World columns 1..20 (centres 0.15 .. 2.05 m) are known: half of the room.
  sa::Coverage cov = sa::coverage(w, m, map);
  EXPECT_EQ(cov.seeable, 800);
  EXPECT_EQ(cov.known, 400);
  EXPECT_DOUBLE_EQ(cov.ratio(), 0.5);
  // An empty map knows nothing; a start in a wall is refused with a reason.
  EXPECT_EQ(sa::coverage(w, m, OccupancyGrid(mg, explorer_core::kUnknown)).known, 0);
  EXPECT_FALSE(sa::reachableComponent(w, 0.05, 0.05, 0.177, c, error));
  EXPECT_NE(error.find("clearance"), std::string::npos) << error;
  EXPECT_FALSE(sa::reachableComponent(w, 9.0, 1.0, 0.177, c, error));
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
