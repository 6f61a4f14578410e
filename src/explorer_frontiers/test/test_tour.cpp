// Open tours through viewpoints: the heuristic against brute force, and the tour costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "explorer_frontiers/frontier_tour.h"

using namespace explorer_frontiers;

namespace
{
struct Pt
{
  double x, y;
};

std::vector<double> euclidean(const std::vector<Pt>& p)
{
  const int n = static_cast<int>(p.size());
  std::vector<double> c(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      c[i * n + j] = std::hypot(p[i].x - p[j].x, p[i].y - p[j].y);
  return c;
}

double pathLength(const std::vector<double>& c, int n, const std::vector<int>& t)
{
  double l = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    l += c[t[k - 1] * n + t[k]];
  return l;
}

// The shortest open path from `first` through all nodes, by enumeration.
double bruteForce(const std::vector<double>& c, int n, int first)
{
  std::vector<int> rest;
  for (int i = 0; i < n; ++i)
    if (i != first)
      rest.push_back(i);
  double best = 1e300;
  do
  {
    std::vector<int> t{first};
    t.insert(t.end(), rest.begin(), rest.end());
    best = std::min(best, pathLength(c, n, t));
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}
}  // namespace

TEST(OpenTour, VisitsEveryNodeOnceStartingAtTheFirst)
{
  const std::vector<Pt> p{{0, 0}, {5, 0}, {1, 0}, {3, 0}, {2, 0}, {4, 0}};
  const auto c = euclidean(p);
  double length = -1.0;
  const auto t = openTour(c, 6, 0, &length);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t.front(), 0);
  std::vector<int> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(sorted[i], i);
  // Along the line: 0, 1, 2, 3, 4, 5 m.
  EXPECT_NEAR(length, 5.0, 1e-12);
  EXPECT_NEAR(pathLength(c, 6, t), length, 1e-12);
  // From the middle of the line: to the nearer end first, then to the other one.
  openTour(c, 6, 3, &length);  // node 3 is at x = 3
  EXPECT_NEAR(length, 2.0 + 5.0, 1e-12);
}

TEST(OpenTour, DegenerateInputsGiveNoTour)
{
  const std::vector<double> c{0.0};
  double length = -1.0;
  EXPECT_EQ(openTour(c, 1, 0, &length), std::vector<int>{0});
  EXPECT_EQ(length, 0.0);
  EXPECT_TRUE(openTour(c, 0, 0).empty());
  EXPECT_TRUE(openTour(c, 1, 1).empty());
  EXPECT_TRUE(openTour(c, 2, 0).empty());  // matrix too small for 2 nodes
}

TEST(OpenTour, WithinAFewPercentOfTheOptimumOnRandomInstances)
{
  // Where nearest neighbour alone goes wrong (it leaves a node behind and returns for it), 2-opt
  // and or-opt repair it: seeded instances of 8 nodes against enumeration.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  int optimal = 0;
  double worst = 1.0;
  const int kInstances = 60;
  for (int k = 0; k < kInstances; ++k)
  {
    std::vector<Pt> p(8);
    for (Pt& q : p)
      q = Pt{u(rng), u(rng)};
    const auto c = euclidean(p);
    double length = 0.0;
    openTour(c, 8, 0, &length);
    const double best = bruteForce(c, 8, 0);
    ASSERT_GE(length, best - 1e-9);
    worst = std::max(worst, length / best);
    optimal += length <= best + 1e-9;
  }
  EXPECT_LE(worst, 1.10);
  EXPECT_GE(optimal, kInstances * 3 / 4) << optimal << " of " << kInstances << " optimal";
}

TEST(TourCosts, TheFirstStopThatMakesTheWholeTourShortestIsCheapest)
{
  // A corridor: the robot at x = 0, frontiers at -2, +1.5 and +6. The nearest (+1.5) first means
  // going back past the robot to -2 and then all the way to +6: 1.5 + 3.5 + 8 = 13. The far end
  // behind first: 2 + 3.5 + 4.5 = 10.
  const std::vector<Pt> p{{-2, 0}, {1.5, 0}, {6, 0}};
  const auto c = euclidean(p);
  const std::vector<double> first{2.0, 1.5, 6.0};
  const auto cost = tourCosts(first, c, 3);
  ASSERT_EQ(cost.size(), 3u);
  EXPECT_NEAR(cost[0], 10.0, 1e-12);
  EXPECT_NEAR(cost[1], 13.0, 1e-12);
  EXPECT_NEAR(cost[2], 6.0 + 8.0, 1e-12);
  EXPECT_TRUE(tourCosts({}, {}, 0).empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
