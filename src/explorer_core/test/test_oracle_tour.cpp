// The oracle tour and the path replay on tiny worlds whose answers follow from their geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "oracle_tour.h"
#include "seeable_area.h"

using explorer_core::Cell;
using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
namespace sa = explorer_core::seeable;
namespace oc = explorer_core::oracle;

namespace
{
constexpr double kRes = 0.1;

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

/// A straight corridor, 20 m x 1 m of free cells (x in [0.1, 20.1], y in [0.1, 1.1]), closed ends.
OccupancyGrid corridor()
{
  OccupancyGrid w = solid(203, 12);
  fill(w, 1, 1, 201, 11, explorer_core::kFree);
  return w;
}

/// Two 4 x 4 m rooms (A: x in [0.1, 4.1], B: x in [6.1, 10.1]) joined by a corridor 2 m long and
/// 1 m wide (y in [1.6, 2.6]).
OccupancyGrid twoRooms()
{
  OccupancyGrid w = solid(102, 42);
  fill(w, 1, 1, 41, 41, explorer_core::kFree);
  fill(w, 41, 16, 61, 26, explorer_core::kFree);
  fill(w, 61, 1, 101, 41, explorer_core::kFree);
  return w;
}
}  // namespace

TEST(Geodesic, StraightDiagonalKnightAndAroundAWall)
{
  cv::Mat open(21, 21, CV_8U, cv::Scalar(255));
  const std::vector<float> d = oc::geodesicDistances(open, Cell{ 5, 5 });
  EXPECT_NEAR(d[5 * 21 + 15], 10.0, 1e-5);                    // 10 cells east
  EXPECT_NEAR(d[15 * 21 + 15], 10.0 * std::sqrt(2.0), 1e-4);  // diagonal
  EXPECT_NEAR(d[13 * 21 + 9], std::hypot(4.0, 8.0), 1e-4);    // two knight moves
  // (5,5) -> (20,11): 15 x 6 cells, between the knight and the straight direction: within 2.7 %.
  EXPECT_GE(d[11 * 21 + 20], std::hypot(15.0, 6.0) - 1e-4);
  EXPECT_LE(d[11 * 21 + 20], std::hypot(15.0, 6.0) * 1.027);

  // A wall along column 10 from row 0 to row 15: from (5,5) to (15,5) the way leads round its end
  // through some cell (10, >= 16), so at least twice hypot(5, 11) cells, and within 2.7 % of it.
  cv::Mat wall = open.clone();
  wall(cv::Rect(10, 0, 1, 16)).setTo(0);
  const std::vector<float> dw = oc::geodesicDistances(wall, Cell{ 5, 5 });
  EXPECT_GE(dw[5 * 21 + 15], 2.0 * std::hypot(5.0, 11.0) - 1e-3);
  EXPECT_LE(dw[5 * 21 + 15], 2.0 * std::hypot(5.0, 11.0) * 1.027);
  // Closing the gap cuts the east off; knight moves do not jump a one-cell wall.
  wall(cv::Rect(10, 0, 1, 21)).setTo(0);
  EXPECT_TRUE(std::isinf(oc::geodesicDistances(wall, Cell{ 5, 5 })[5 * 21 + 15]));
}

TEST(OpenTour, TwoOptAndOrOptStraightenALine)
{
  // Stops on a line at x = 0 (start), 5, 1, 4, 2, 3: the best open tour drives 0 -> 5 once.
  const std::vector<double> x{ 0, 5, 1, 4, 2, 3 };
  std::vector<std::vector<double>> d(x.size(), std::vector<double>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      d[i][j] = std::abs(x[i] - x[j]);
  std::vector<int> order{ 0, 1, 2, 3, 4, 5 };
  EXPECT_DOUBLE_EQ(oc::openTourLength(order, d), 5 + 4 + 3 + 2 + 1);
  oc::improveOpenTour(order, d);
  EXPECT_NEAR(oc::openTourLength(order, d), 5.0, 1e-9);
  EXPECT_EQ(order.front(), 0);
  EXPECT_EQ(order.back(), 1);  // ends at x = 5
}

// The corridor with a 4 m lidar from its west end (x = 0.55): 95 % of its 200 columns is the first
// 190 (x < 19.1), so the one further viewpoint must be at x >= 15.1 (it sees 4 m ahead) and the
// lattice (0.5 m blocks) holds one within 0.5 m of that: length in [14.55 - 0.1, 14.55 + 0.6].
TEST(OracleTour, CorridorNeedsOneViewpointFourMetresFromTheFarEnd)
{
  const OccupancyGrid w = corridor();
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 0.55, 0.55, 0.177, c, error)) << error;
  sa::Params sp;
  sp.range = 4.0;
  const cv::Mat mask = sa::seeableMask(w, c, sp, nullptr);
  ASSERT_EQ(cv::countNonZero(mask), 2000);  // the whole corridor
  oc::Params p;
  p.range = 4.0;
  p.speed = 0.5;
  oc::Tour t;
  ASSERT_TRUE(oc::planTour(w, c, mask, 0.55, 0.55, p, t, error)) << error;
  EXPECT_TRUE(t.reached);
  EXPECT_GE(t.seen, 1900);
  ASSERT_EQ(t.viewpoints.size(), 2u);
  EXPECT_EQ(t.viewpoints[0], (Cell{ 5, 5 }));
  const double xe = w.geometry.cellCenterX(t.viewpoints[1].x);
  EXPECT_GE(xe, 15.0);
  EXPECT_LE(xe, 15.7);
  EXPECT_GE(t.length, 14.45);
  EXPECT_LE(t.length, 15.15);
  EXPECT_NEAR(t.time, t.length / 0.5, 1e-9);
  ASSERT_EQ(t.legs.size(), 1u);
  EXPECT_NEAR(t.legs[0], t.length, 1e-9);

  // The start sees its first 4 m (> 20 % of the corridor): a 20 % tour is the start alone.
  p.share = 0.2;
  ASSERT_TRUE(oc::planTour(w, c, mask, 0.55, 0.55, p, t, error)) << error;
  EXPECT_EQ(t.viewpoints.size(), 1u);
  EXPECT_DOUBLE_EQ(t.length, 0.0);
  // A start outside the component, and a bad parameter, are refused with a reason.
  EXPECT_FALSE(oc::planTour(w, c, mask, 0.05, 0.05, p, t, error));
  EXPECT_NE(error.find("start"), std::string::npos) << error;
  p.share = 1.5;
  EXPECT_FALSE(oc::planTour(w, c, mask, 0.55, 0.55, p, t, error));
  EXPECT_NE(error.find("share"), std::string::npos) << error;
}

// Two rooms: from the centre of A the start sees A, the corridor and a cone of B (about 69 % of the
// 3400 cells). 95 % leaves 170 cells unseen; a viewpoint in the corridor at x <= 5.6 m misses two
// corner triangles of B of 1.1 m2 each (its 45-degree cone through the 1 m exit), so the viewpoint
// lies beyond x = 5.6 m, and one inside B (x >= 6.6 m, sees all of convex B) is enough:
// length in [5.6 - 2.05, 6.6 - 2.05 + 0.5].
TEST(OracleTour, TwoRoomsNeedOneLookIntoTheSecond)
{
  const OccupancyGrid w = twoRooms();
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 2.05, 2.05, 0.177, c, error)) << error;
  const cv::Mat mask = sa::seeableMask(w, c, sa::Params(), nullptr);
  ASSERT_EQ(cv::countNonZero(mask), 3400);
  oc::Params p;
  oc::Tour t;
  ASSERT_TRUE(oc::planTour(w, c, mask, 2.05, 2.05, p, t, error)) << error;
  EXPECT_TRUE(t.reached);
  ASSERT_EQ(t.viewpoints.size(), 2u);
  EXPECT_GE(t.length, 3.5);
  EXPECT_LE(t.length, 5.1);
  EXPECT_GE(w.geometry.cellCenterX(t.viewpoints[1].x), 5.6);

  // The start alone sees more than 60 %: that tour has no leg.
  p.share = 0.6;
  ASSERT_TRUE(oc::planTour(w, c, mask, 2.05, 2.05, p, t, error)) << error;
  EXPECT_EQ(t.viewpoints.size(), 1u);
  EXPECT_GT(t.share(), 0.6);
  EXPECT_LT(t.share(), 0.8);
}

// Replaying a 360-beam, 4 m lidar along the corridor at 1 m/s from x = 0.55: 95 % is seen when the
// robot reaches x = 15.1 (it sees 4 m ahead, 19.1 m is 95 % of the columns), at t = x - 0.55.
TEST(PathCoverage, CorridorReplayReachesTheShareWhereTheLidarSeesIt)
{
  const OccupancyGrid w = corridor();
  sa::Component c;
  std::string error;
  ASSERT_TRUE(sa::reachableComponent(w, 0.55, 0.55, 0.177, c, error)) << error;
  sa::Params sp;
  sp.range = 4.0;
  const cv::Mat mask = sa::seeableMask(w, c, sp, nullptr);
  std::vector<sa::PathPose> path;
  for (double x = 0.55; x <= 17.0; x += 0.05)
    path.push_back(sa::PathPose{ x - 0.55, x, 0.55, 0.3 });
  const auto angles = sa::lidarAngles(360, 360.0);
  ASSERT_EQ(angles.size(), 360u);
  EXPECT_DOUBLE_EQ(angles[0], -M_PI);
  sa::PathCoverage r = sa::pathCoverage(w, mask, path, angles, 4.0, 0.95);
  EXPECT_EQ(r.seeable, 2000);
  EXPECT_GE(r.t_share, 15.0 - 0.55);
  EXPECT_LE(r.t_share, 15.2 - 0.55);
  EXPECT_NEAR(r.distance_share, r.t_share, 1e-6);
  EXPECT_NEAR(r.distance, 17.0 - 0.55, 0.06);
  EXPECT_GT(r.ratio(), 0.99);  // at x = 17 it sees to the end
  // Cut at x = 10: never 95 %; a teleport of 7 m does not count as distance.
  path.resize(190);
  r = sa::pathCoverage(w, mask, path, angles, 4.0, 0.95);
  EXPECT_LT(r.t_share, 0.0);
  EXPECT_LT(r.distance_share, 0.0);
  path.push_back(sa::PathPose{ 20.0, 17.0, 0.55, 0.0 });
  r = sa::pathCoverage(w, mask, path, angles, 4.0, 0.95);
  EXPECT_NEAR(r.distance, 189 * 0.05, 1e-6);
  EXPECT_GT(r.t_share, 19.9);  // seen from the pose it jumped to
  // A lidar of 90 degrees facing west from x = 0.55 sees behind the start only.
  std::vector<sa::PathPose> one{ sa::PathPose{ 0, 0.55, 0.55, M_PI } };
  r = sa::pathCoverage(w, mask, one, sa::lidarAngles(91, 90.0), 4.0, 0.95);
  EXPECT_LT(r.seen, 10 * 6);
  EXPECT_GT(r.seen, 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
