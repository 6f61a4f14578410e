// Goal selection: cost functions (table-driven), strategies, distance threshold, blacklist and
// hysteresis, on hand-made frontiers with known reachability and gain.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "explorer_frontiers/frontier_selection.h"

using explorer_core::Pose2D;
using namespace explorer_frontiers;

namespace
{
Frontier frontierAt(double x, double y, double path, double gain = 0.0, std::size_t size = 10)
{
  Frontier f;
  f.viewpoint = {x, y, 0.0};
  f.centroid_x = x;
  f.centroid_y = y;
  f.reachable = path >= 0.0;
  f.path_distance = path;
  f.information_gain = gain;
  f.cells.resize(size);
  return f;
}

FrontierParams withStrategy(const std::string& s)
{
  FrontierParams p;
  p.strategy = s;
  p.min_distance = 0.0;
  p.hysteresis_margin = 0.0;
  p.leftover_gain = 0.0;  // the paper's costs; the leftovers have tests of their own
  return p;
}

constexpr double kRes = 0.1;  // gain cells -> 0.01 m^2 each
}  // namespace

TEST(Cost, HeadingChangeTable)
{
  struct Row
  {
    Pose2D robot;
    double x, y, want;
  };
  const Row rows[] = {
      {{0, 0, 0}, 1, 0, 0.0},          {{0, 0, 0}, 0, 1, M_PI / 2},      {{0, 0, 0}, -1, 0, M_PI},
      {{0, 0, M_PI}, 1, 0, M_PI},      {{0, 0, 3.0}, -1, -0.01, 0.15},   {{1, 1, 0}, 1, 1, 0.0},
      {{0, 0, -M_PI / 2}, 0, 1, M_PI},
  };
  for (const Row& r : rows)
    EXPECT_NEAR(headingChange(r.robot, r.x, r.y), r.want, 0.01) << r.x << "," << r.y << " yaw " << r.robot.yaw;
}

TEST(Cost, CombinedCostTable)
{
  FrontierParams p;
  p.w_dist = 2.0;
  p.w_orient = 0.5;
  p.w_gain = 0.1;
  p.w_size = 0.3;
  EXPECT_NEAR(combinedCost(p, 3.0, 1.0, 10.0, 2.0), 6.0 + 0.5 - 1.0 - 0.6, 1e-12);
  EXPECT_NEAR(combinedCost(p, 0.0, 0.0, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(strategyCost(p, Strategy::kNearest, 3.0, 1.0, 10.0, 2.0), 3.0, 1e-12);
  EXPECT_NEAR(strategyCost(p, Strategy::kFarthest, 3.0, 1.0, 10.0, 2.0), -3.0, 1e-12);
}

TEST(Strategies, EachPicksTheExpectedFrontier)
{
  // Robot at the origin facing +x. A: near, behind the robot, little gain. B: far ahead, little
  // gain. C: middle distance, ahead, large gain.
  const Pose2D robot{0, 0, 0};
  auto make = [] {
    return std::vector<Frontier>{frontierAt(-2, 0, 2.0, 10), frontierAt(9, 0, 9.0, 10), frontierAt(4, 0, 4.0, 3000)};
  };
  struct Row
  {
    const char* strategy;
    double want_x;
  };
  for (const Row& r : {Row{"nearest", -2}, Row{"farthest", 9}, Row{"combined", 4}})
  {
    FrontierSelector sel(withStrategy(r.strategy));
    auto fs = make();
    const int i = sel.select(fs, robot, kRes, 0.0);
    ASSERT_EQ(i, 0) << r.strategy;
    EXPECT_NEAR(fs[0].viewpoint.x, r.want_x, 1e-12) << r.strategy;
    // Ranked by cost.
    for (std::size_t k = 1; k < fs.size(); ++k)
      EXPECT_LE(fs[k - 1].cost, fs[k].cost) << r.strategy;
  }
}

TEST(Strategies, UnreachableNeverSelected)
{
  FrontierSelector sel(withStrategy("nearest"));
  std::vector<Frontier> fs{frontierAt(1, 0, -1.0), frontierAt(5, 0, 5.0)};
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 5.0, 1e-12);
  EXPECT_FALSE(fs[1].reachable);
  std::vector<Frontier> none{frontierAt(1, 0, -1.0)};
  EXPECT_EQ(sel.select(none, Pose2D{}, kRes, 0.0), -1);
}

TEST(DistanceThreshold, FartherPreferredAllConsideredWhenNone)
{
  FrontierParams p = withStrategy("nearest");
  p.min_distance = 1.5;
  {
    FrontierSelector sel(p);
    std::vector<Frontier> fs{frontierAt(0.5, 0, 0.5), frontierAt(3, 0, 3.0), frontierAt(2, 0, 2.0)};
    ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].path_distance, 2.0, 1e-12);  // nearest beyond the threshold
    EXPECT_NEAR(fs[2].path_distance, 0.5, 1e-12);  // the close one ranks last
  }
  {
    FrontierSelector sel(p);
    std::vector<Frontier> fs{frontierAt(1.0, 0, 1.0), frontierAt(0.5, 0, 0.5)};
    ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].path_distance, 0.5, 1e-12);  // none beyond: all compete
  }
}

// A bag played in a loop (or a simulator reset) sends the clock back: an entry still lasts the time
// it had left, not that plus the jump, and an entry for ever stays for ever.
TEST(Blacklist, WhenTheClockGoesBackAnEntryKeepsTheTimeItHadLeft)
{
  FrontierSelector sel(withStrategy("nearest"));
  auto make = [] { return std::vector<Frontier>{frontierAt(2, 0, 2.0), frontierAt(5, 0, 5.0)}; };
  Blacklist& bl = sel.blacklist();
  bl.add(2.0, 0.0, 0.5, 30.0, 100.0);  // until t = 130
  bl.add(5.0, 0.0, 0.5, 0.0, 100.0);   // for ever
  EXPECT_EQ(bl.followClock(110.0), 0.0);  // 20 s left
  EXPECT_DOUBLE_EQ(bl.followClock(5.0), 105.0);
  EXPECT_EQ(bl.followClock(5.0), 0.0);  // told once
  EXPECT_TRUE(bl.contains(2.0, 0.0, 24.0));
  EXPECT_FALSE(bl.contains(2.0, 0.0, 25.5));
  auto fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 20.0), -1);  // both still blacklisted after the jump
  fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 26.0), 0);  // the first expired 20 s after the jump
  EXPECT_NEAR(fs[0].viewpoint.x, 2.0, 1e-12);
  ASSERT_EQ(bl.entries().size(), 1u);
  EXPECT_TRUE(std::isinf(bl.entries()[0].expiry));
  // A jump through add() itself: the older entries are moved back before the new one is added.
  bl.add(2.0, 0.0, 0.5, 10.0, 50.0);   // until 60
  bl.add(2.0, 3.0, 0.5, 10.0, 0.0);    // back 50 s: the first until 10, this one until 10
  EXPECT_TRUE(bl.contains(2.0, 0.0, 9.0));
  EXPECT_FALSE(bl.contains(2.0, 0.0, 11.0));
  EXPECT_FALSE(bl.contains(2.0, 3.0, 11.0));
}

TEST(Blacklist, HonouredUntilExpiryAndCleared)
{
  FrontierSelector sel(withStrategy("nearest"));
  auto make = [] { return std::vector<Frontier>{frontierAt(2, 0, 2.0), frontierAt(5, 0, 5.0)}; };
  sel.blacklist().add(2.1, 0.1, 0.5, 10.0, 100.0);  // until t = 110
  auto fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 105.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 5.0, 1e-12);
  EXPECT_TRUE(fs[1].blacklisted);
  sel.resetHysteresis();
  fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 111.0), 0);  // expired
  EXPECT_NEAR(fs[0].viewpoint.x, 2.0, 1e-12);
  EXPECT_TRUE(sel.blacklist().entries().empty());
  // Forever (duration 0), outside the radius does not count, clear() empties.
  sel.blacklist().add(2.0, 0.0, 0.5, 0.0, 0.0);
  sel.blacklist().add(5.0, 0.6, 0.5, 0.0, 0.0);
  sel.resetHysteresis();
  fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 1e9), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 5.0, 1e-12);
  // Everything blacklisted: no goal.
  sel.blacklist().add(5.0, 0.0, 0.1, 0.0, 0.0);
  fs = make();
  EXPECT_EQ(sel.select(fs, Pose2D{}, kRes, 1e9), -1);
  sel.blacklist().clear();
  sel.resetHysteresis();
  fs = make();
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 1e9), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 2.0, 1e-12);
}

TEST(Hysteresis, NearEqualFrontiersDoNotFlip)
{
  FrontierParams p = withStrategy("nearest");
  p.hysteresis_margin = 0.5;
  p.hysteresis_radius = 0.5;
  FrontierSelector sel(p);
  // Update 1: A (3.0) beats B (3.2).
  std::vector<Frontier> fs{frontierAt(3, 0, 3.0), frontierAt(0, 3.2, 3.2)};
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 3.0, 1e-12);
  // Update 2: the map moved A's viewpoint a little and B is now slightly cheaper: A stays.
  fs = {frontierAt(3.1, 0, 3.3), frontierAt(0, 3.2, 3.1)};
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 1.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 3.1, 1e-12);
  // Update 3: B is now much better (by more than the margin): switch.
  fs = {frontierAt(3.1, 0, 3.3), frontierAt(0, 2.5, 2.5)};
  ASSERT_EQ(sel.select(fs, Pose2D{}, kRes, 2.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.y, 2.5, 1e-12);
  // Without hysteresis the near-equal case flips.
  p.hysteresis_margin = 0.0;
  FrontierSelector plain(p);
  fs = {frontierAt(3, 0, 3.0), frontierAt(0, 3.2, 3.2)};
  plain.select(fs, Pose2D{}, kRes, 0.0);
  fs = {frontierAt(3.1, 0, 3.3), frontierAt(0, 3.2, 3.1)};
  plain.select(fs, Pose2D{}, kRes, 1.0);
  EXPECT_NEAR(fs[0].viewpoint.y, 3.2, 1e-12);
}

TEST(Strategies, TourPicksTheFirstStopOfTheShortestTourNotTheNearest)
{
  // A corridor along x with the robot at the origin: frontiers at -2, +1.5 and +6 (path distances
  // along the corridor). Nearest takes +1.5 and leaves -2 for a return trip past the robot; the
  // tour takes -2 first (2 + 3.5 + 4.5 = 10 m against 1.5 + 3.5 + 8 = 13 m).
  const Pose2D robot{0, 0, M_PI / 2};  // facing across the corridor: the same turn to each
  auto make = [] {
    return std::vector<Frontier>{frontierAt(1.5, 0, 1.5), frontierAt(-2, 0, 2.0), frontierAt(6, 0, 6.0)};
  };
  const FrontierParams p = withStrategy("tour");
  const double turn = p.w_orient * M_PI / 2;
  {
    FrontierSelector sel(p);
    auto fs = make();
    ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].viewpoint.x, -2.0, 1e-12);
    EXPECT_NEAR(fs[0].cost, 10.0 + turn, 1e-9);
    EXPECT_NEAR(fs[1].cost, 13.0 + turn, 1e-9);
  }
  {
    FrontierSelector nearest(withStrategy("nearest"));
    auto fs = make();
    ASSERT_EQ(nearest.select(fs, robot, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].viewpoint.x, 1.5, 1e-12);
  }
  // Beyond tour_max_frontiers (the nearest by path first), the rest rank after the tour.
  {
    FrontierParams q = p;
    q.tour_max_frontiers = 2;
    FrontierSelector sel(q);
    auto fs = make();
    ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].viewpoint.x, 1.5, 1e-12);
    EXPECT_NEAR(fs[0].cost, 1.5 + 3.5 + turn, 1e-9);
    EXPECT_NEAR(fs[1].cost, 2.0 + 3.5 + turn, 1e-9);
    EXPECT_NEAR(fs[2].viewpoint.x, 6.0, 1e-12);
    EXPECT_NEAR(fs[2].cost, 6.0 + 3.5 + turn, 1e-9);
  }
  // Blacklisted and unreachable frontiers are not in the tour.
  {
    FrontierSelector sel(p);
    auto fs = make();
    fs.push_back(frontierAt(3, 0, -1.0));
    sel.blacklist().add(6, 0, 0.3, 0.0, 0.0);
    ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].viewpoint.x, 1.5, 1e-12);
    EXPECT_NEAR(fs[0].cost, 1.5 + 3.5 + turn, 1e-9);
    EXPECT_TRUE(fs[2].blacklisted);
    EXPECT_FALSE(fs[3].reachable);
  }
}

TEST(Strategies, TourUsesTheLegsBetweenViewpointsItIsGiven)
{
  // A and B lie either side of a wall that starts at the robot, C behind the robot. A to B is 4 m
  // straight but 5.66 m round the wall's end (the caller's path distances), so from A the tour
  // goes to C next and B last. The robot faces A.
  const FrontierParams p = withStrategy("tour");
  const Pose2D robot{0, 0, M_PI / 4};
  const double to_a = std::hypot(2.0, 2.0), a_to_c = std::hypot(5.0, 2.0);
  auto make = [&] {
    return std::vector<Frontier>{frontierAt(2, 2, to_a), frontierAt(2, -2, to_a), frontierAt(-3, 0, 3.0)};
  };
  std::vector<Frontier> fs = make();
  std::vector<std::vector<int>> asked;
  const auto legs = [&](const std::vector<int>& nodes) {
    asked.push_back(nodes);
    const std::size_t m = nodes.size();
    std::vector<double> c(m * m, 0.0);
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
      {
        const Pose2D& va = fs[nodes[a]].viewpoint;
        const Pose2D& vb = fs[nodes[b]].viewpoint;
        const bool across = va.x > 0 && vb.x > 0 && va.y * vb.y < 0;
        c[a * m + b] = across ? 2.0 * to_a : std::hypot(va.x - vb.x, va.y - vb.y);
      }
    return c;
  };
  FrontierSelector sel(p);
  ASSERT_EQ(sel.select(fs, robot, kRes, 0.0, legs), 0);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0].size(), 3u);
  EXPECT_NEAR(fs[0].viewpoint.y, 2.0, 1e-12);
  EXPECT_NEAR(fs[0].cost, to_a + 2.0 * a_to_c, 1e-9);
  // Without them, the straight 4 m from A to B: A, B, then C.
  FrontierSelector bound(p);
  std::vector<Frontier> again = make();
  ASSERT_EQ(bound.select(again, robot, kRes, 0.0), 0);
  EXPECT_NEAR(again[0].viewpoint.y, 2.0, 1e-12);
  EXPECT_NEAR(again[0].cost, to_a + 4.0 + a_to_c, 1e-9);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace
{
FrontierParams withLeftovers()
{
  FrontierParams p = withStrategy("combined");
  p.leftover_gain = 4.0;
  p.leftover_detour = 4.0;
  return p;
}
}  // namespace

TEST(Leftovers, ASmallFrontierTheBestGoalLeavesBehindIsTakenFirst)
{
  // Robot at the origin facing +x. G: 4 m ahead, 30 m^2 to see. S: 1.5 m behind, 2 m^2 (a corner).
  // The paper's cost takes G (1.0 against 2.87) and leaves S behind: from G it is 5.5 m away.
  // Clearing S first costs 1.5 + 5.5 - 4 = 3 m more path, within the 4 m allowed.
  const Pose2D robot{0, 0, 0};
  auto make = [] { return std::vector<Frontier>{frontierAt(4, 0, 4.0, 3000), frontierAt(-1.5, 0, 1.5, 200)}; };
  {
    FrontierSelector paper(withStrategy("combined"));
    auto fs = make();
    ASSERT_EQ(paper.select(fs, robot, kRes, 0.0), 0);
    EXPECT_NEAR(fs[0].viewpoint.x, 4.0, 1e-12);
  }
  FrontierSelector sel(withLeftovers());
  EXPECT_TRUE(sel.wantsDistances());
  auto fs = make();
  ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, -1.5, 1e-12);
  // G's cost, 4 - 3 = 1, plus the detour less the allowance: 1 + (3 - 4) = 0.
  EXPECT_NEAR(fs[0].cost, 0.0, 1e-9);
  EXPECT_NEAR(fs[1].cost, 1.0, 1e-9);
}

TEST(Leftovers, TheLegsBetweenViewpointsDecideTheDetour)
{
  // S 2.4 m behind the robot (round a box), G 4 m ahead. Without legs, the lower bound of the way
  // from G to S, max(5.5 straight, 1.6), makes the detour 2.4 + 5.5 - 4 = 3.9 m: S first. The
  // caller's leg goes round a wall, 6.5 m: a detour of 4.9 m, more than the 4 m allowed, so G
  // stays first. The caller is asked for the legs from G to the candidates, G first.
  const Pose2D robot{0, 0, 0};
  auto make = [] { return std::vector<Frontier>{frontierAt(4, 0, 4.0, 3000), frontierAt(-1.5, 0, 2.4, 200)}; };
  std::vector<Frontier> fs = make();
  FrontierSelector sel(withLeftovers());
  ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, -1.5, 1e-12);

  fs = make();
  std::vector<std::vector<int>> asked;
  const auto legs = [&](const std::vector<int>& nodes) {
    asked.push_back(nodes);
    const std::size_t m = nodes.size();
    std::vector<double> c(m * m, 6.5);
    for (std::size_t a = 0; a < m; ++a)
      c[a * m + a] = 0.0;
    return c;
  };
  FrontierSelector with_legs(withLeftovers());
  ASSERT_EQ(with_legs.select(fs, robot, kRes, 0.0, legs), 0);
  ASSERT_EQ(asked.size(), 1u);
  ASSERT_EQ(asked[0].size(), 2u);
  EXPECT_EQ(asked[0][0], 0);  // G first: one wavefront from it reaches every candidate
  EXPECT_EQ(asked[0][1], 1);
  EXPECT_NEAR(fs[0].viewpoint.x, 4.0, 1e-12);
  EXPECT_NEAR(fs[1].viewpoint.x, -1.5, 1e-12);
}

TEST(Leftovers, OnlySmallFrontiersThatAreLeftBehindAndCheapToClearAreTakenFirst)
{
  const Pose2D robot{0, 0, 0};
  struct Row
  {
    const char* what;
    Frontier other;
    bool first;
  };
  const Row rows[] = {
      {"small, behind, 3 m detour", frontierAt(-1.5, 0, 1.5, 200), true},
      {"small at the gain limit", frontierAt(-1.5, 0, 1.5, 400), true},
      {"larger than leftover_gain: a room to explore, not a corner", frontierAt(-1.5, 0, 1.5, 401), false},
      {"small but 5 m of detour", frontierAt(-2.0, 0, 2.5, 200), false},
      {"small, beyond G on the way: G does not leave it behind", frontierAt(5.5, 0.5, 5.6, 200), false},
      {"small, beside the way to G: 1.8 m from G, 2.7 m from the robot", frontierAt(2.5, 1, 2.7, 200), false},
  };
  for (const Row& r : rows)
  {
    std::vector<Frontier> fs{frontierAt(4, 0, 4.0, 3000), r.other};
    FrontierSelector sel(withLeftovers());
    ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0) << r.what;
    EXPECT_EQ(fs[0].viewpoint.x == r.other.viewpoint.x, r.first) << r.what;
  }
}

TEST(Leftovers, TheSmallestDetourFirstAndOffWhenLeftoverGainIsZero)
{
  // Two corners behind the robot: A 1 m back (detour 1 + 5 - 4 = 2 m), B 1.5 m back (3 m).
  const Pose2D robot{0, 0, 0};
  auto make = [] {
    return std::vector<Frontier>{frontierAt(4, 0, 4.0, 3000), frontierAt(-1.5, 0, 1.5, 100),
                                 frontierAt(-1.0, 0, 1.0, 100)};
  };
  FrontierSelector sel(withLeftovers());
  auto fs = make();
  ASSERT_EQ(sel.select(fs, robot, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, -1.0, 1e-12);
  EXPECT_NEAR(fs[1].viewpoint.x, -1.5, 1e-12);
  EXPECT_NEAR(fs[2].viewpoint.x, 4.0, 1e-12);
  FrontierParams off = withLeftovers();
  off.leftover_gain = 0.0;
  FrontierSelector paper(off);
  EXPECT_FALSE(paper.wantsDistances());
  fs = make();
  ASSERT_EQ(paper.select(fs, robot, kRes, 0.0), 0);
  EXPECT_NEAR(fs[0].viewpoint.x, 4.0, 1e-12);
  // The nearest and farthest strategies never have leftovers.
  for (const char* s : {"nearest", "farthest"})
  {
    FrontierParams q = withLeftovers();
    q.strategy = s;
    FrontierSelector other(q);
    EXPECT_FALSE(other.wantsDistances()) << s;
  }
}
