// CorrelativeScanMatcher, MotionFilter and MatchingMapper on a synthetic room, with seeded noise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "explorer_core/ray_casting.h"
#include "explorer_mapping/matching_mapper.h"
#include "explorer_mapping/motion_filter.h"
#include "explorer_mapping/scan_matcher.h"

using explorer_core::Pose2D;
using namespace explorer_mapping;

namespace
{
// A 12 x 8 m room (0.05 m cells, origin 0) with a wall stub, two boxes and a pillar, so that every
// pose is fixed by the walls it sees.
explorer_core::OccupancyGrid makeRoom()
{
  explorer_core::GridGeometry g;
  g.resolution = 0.05;
  g.width = 240;
  g.height = 160;
  explorer_core::OccupancyGrid w(g, explorer_core::kFree);
  auto fill = [&](double x0, double y0, double x1, double y1) {
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
      {
        const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
          w.at(cx, cy) = explorer_core::kOccupied;
      }
  };
  fill(0.0, 0.0, 12.0, 0.1);
  fill(0.0, 7.9, 12.0, 8.0);
  fill(0.0, 0.0, 0.1, 8.0);
  fill(11.9, 0.0, 12.0, 8.0);
  fill(6.0, 0.0, 6.1, 1.0);   // wall stub
  fill(2.0, 5.0, 2.8, 5.6);   // box
  fill(9.0, 2.0, 9.4, 3.2);   // box
  fill(4.0, 3.5, 4.2, 3.7);   // pillar
  return w;
}

RangeScan emptyScan(int beams = 360)
{
  RangeScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / beams;
  s.angle_max = s.angle_min + (beams - 1) * s.angle_increment;
  s.range_min = 0.15;
  s.range_max = 12.0;
  s.ranges.assign(static_cast<std::size_t>(beams), std::numeric_limits<float>::infinity());
  return s;
}

// A scan of the room from `q` (sensor pose, world frame) with Gaussian range noise.
RangeScan scanAt(const explorer_core::OccupancyGrid& w, const Pose2D& q, std::mt19937& rng, double sigma = 0.01)
{
  std::normal_distribution<double> noise(0.0, sigma);
  RangeScan s = emptyScan();
  auto blocked = [&](int cx, int cy) { return w.at(cx, cy) == explorer_core::kOccupied; };
  for (std::size_t i = 0; i < s.ranges.size(); ++i)
  {
    const double a = q.yaw + s.angle_min + static_cast<double>(i) * s.angle_increment;
    const auto hit = explorer_core::castRay(w.geometry, q.x, q.y, a, s.range_max, blocked);
    if (hit.hit)
      s.ranges[i] = static_cast<float>(std::clamp(hit.range + noise(rng), s.range_min, s.range_max - 1e-3));
  }
  return s;
}

MapperParams roomMapperParams()
{
  MapperParams p;
  p.origin_x = -1.0;
  p.origin_y = -1.0;
  p.width = 14.0;
  p.height = 10.0;
  return p;
}

// The room mapped from a few true poses.
void mapRoom(LogOddsMapper& m, const explorer_core::OccupancyGrid& w, std::mt19937& rng)
{
  for (const Pose2D& q : {Pose2D{3.0, 2.0, 0.0}, Pose2D{8.0, 5.0, 1.0}, Pose2D{5.0, 6.0, -2.0}, Pose2D{10.5, 1.5, 2.5},
                          Pose2D{1.5, 3.5, 0.3}})
    for (int k = 0; k < 3; ++k)
      m.integrate(q, scanAt(w, q, rng));
}

double dist(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

TEST(ScanMatcherParams, RefusesBadValuesByName)
{
  std::string why;
  EXPECT_TRUE(ScanMatcherParams{}.validate(&why)) << why;
  ScanMatcherParams p;
  p.linear_window = -0.1;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("match_linear_window -0.1"), std::string::npos) << why;
  p = ScanMatcherParams{};
  p.levels = 0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("match_levels 0"), std::string::npos) << why;
  p = ScanMatcherParams{};
  p.min_score = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("match_min_score"), std::string::npos) << why;
  p = ScanMatcherParams{};
  p.unknown_probability = 1.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_THROW(CorrelativeScanMatcher{p}, std::invalid_argument);
}

// A known offset of the prediction, within the window, is undone to within one cell and one angular step.
TEST(CorrelativeScanMatcher, RecoversAKnownOffset)
{
  const auto world = makeRoom();
  const unsigned seed = 3;
  std::mt19937 rng(seed);
  LogOddsMapper m(roomMapperParams());
  mapRoom(m, world, rng);
  ScanMatcherParams p;
  p.linear_window = 0.3;
  p.angular_window = 0.25;
  CorrelativeScanMatcher matcher(p);
  std::uniform_real_distribution<double> ux(1.0, 11.0), uy(1.0, 7.0), uyaw(-M_PI, M_PI), off(-0.25, 0.25),
      offyaw(-0.2, 0.2);
  int tried = 0;
  for (int trial = 0; trial < 20; ++trial)
  {
    const Pose2D truth{ux(rng), uy(rng), uyaw(rng)};
    if (world.at(world.geometry.worldToCell(truth.x, truth.y).x, world.geometry.worldToCell(truth.x, truth.y).y) ==
        explorer_core::kOccupied)
      continue;
    ++tried;
    const RangeScan scan = scanAt(world, truth, rng);
    const Pose2D predicted{truth.x + off(rng), truth.y + off(rng), explorer_core::normalizeAngle(truth.yaw + offyaw(rng))};
    const MatchResult r = matcher.match(m, predicted, scan);
    ASSERT_EQ(r.status, MatchStatus::kMatched) << "seed " << seed << " trial " << trial << " score " << r.score;
    EXPECT_LT(dist(r.pose, truth), 0.06) << "seed " << seed << " trial " << trial << ": (" << r.pose.x << ", "
                                         << r.pose.y << ") vs (" << truth.x << ", " << truth.y << ")";
    EXPECT_LT(std::abs(explorer_core::normalizeAngle(r.pose.yaw - truth.yaw)), 0.015)
        << "seed " << seed << " trial " << trial;
    EXPECT_GE(r.score, p.min_score);
    EXPECT_GE(r.points, 350);
  }
  EXPECT_GE(tried, 15);
}

// Branch and bound returns the maximum of the exhaustive search (levels = 1) and scores fewer poses.
TEST(CorrelativeScanMatcher, BranchAndBoundEqualsExhaustiveSearch)
{
  const auto world = makeRoom();
  const unsigned seed = 11;
  std::mt19937 rng(seed);
  LogOddsMapper m(roomMapperParams());
  mapRoom(m, world, rng);
  ScanMatcherParams fast, slow;
  fast.levels = 5;
  slow.levels = 1;
  CorrelativeScanMatcher a(fast), b(slow);
  for (int trial = 0; trial < 5; ++trial)
  {
    const Pose2D truth{3.5 + trial, 2.5 + 0.5 * trial, 0.4 * trial};
    const RangeScan scan = scanAt(world, truth, rng);
    const Pose2D predicted{truth.x + 0.13, truth.y - 0.09, truth.yaw + 0.07};
    const MatchResult ra = a.match(m, predicted, scan);
    const MatchResult rb = b.match(m, predicted, scan);
    ASSERT_EQ(ra.status, MatchStatus::kMatched) << "seed " << seed << " trial " << trial;
    ASSERT_EQ(rb.status, MatchStatus::kMatched) << "seed " << seed << " trial " << trial;
    EXPECT_NEAR(ra.score, rb.score, 1e-4) << "seed " << seed << " trial " << trial;
    EXPECT_NEAR(ra.pose.x, rb.pose.x, 1e-9);
    EXPECT_NEAR(ra.pose.y, rb.pose.y, 1e-9);
    EXPECT_NEAR(ra.pose.yaw, rb.pose.yaw, 1e-9);
    EXPECT_LT(ra.candidates * 5, rb.candidates) << "branch and bound pruned too little";
  }
}

TEST(CorrelativeScanMatcher, DegenerateScansGiveAStatusAndThePrediction)
{
  const auto world = makeRoom();
  std::mt19937 rng(5);
  LogOddsMapper m(roomMapperParams());
  mapRoom(m, world, rng);
  CorrelativeScanMatcher matcher{ScanMatcherParams{}};
  const Pose2D predicted{4.0, 2.0, 0.5};

  RangeScan nan = emptyScan();
  std::fill(nan.ranges.begin(), nan.ranges.end(), std::numeric_limits<float>::quiet_NaN());
  MatchResult r = matcher.match(m, predicted, nan);
  EXPECT_EQ(r.status, MatchStatus::kTooFewPoints);
  EXPECT_EQ(r.points, 0);
  EXPECT_NE(r.why.find("0 usable returns of 360 beams"), std::string::npos) << r.why;
  EXPECT_EQ(r.pose.x, predicted.x);
  EXPECT_EQ(r.pose.yaw, predicted.yaw);

  const RangeScan inf = emptyScan();  // every beam +inf: no return
  r = matcher.match(m, predicted, inf);
  EXPECT_EQ(r.status, MatchStatus::kTooFewPoints);

  RangeScan none = emptyScan();
  none.ranges.clear();
  r = matcher.match(m, predicted, none);
  EXPECT_EQ(r.status, MatchStatus::kInvalidInput);
  EXPECT_NE(r.why.find("no ranges"), std::string::npos) << r.why;

  RangeScan bad = scanAt(world, predicted, rng);
  bad.angle_increment = std::numeric_limits<double>::infinity();
  r = matcher.match(m, predicted, bad);
  EXPECT_EQ(r.status, MatchStatus::kInvalidInput);
  EXPECT_NE(r.why.find("angle_increment inf"), std::string::npos) << r.why;

  r = matcher.match(m, Pose2D{std::nan(""), 1.0, 0.0}, scanAt(world, predicted, rng));
  EXPECT_EQ(r.status, MatchStatus::kInvalidInput);
  EXPECT_NE(r.why.find("predicted pose (nan"), std::string::npos) << r.why;

  // Nothing mapped yet: no match, the prediction stays.
  LogOddsMapper empty(roomMapperParams());
  r = matcher.match(empty, predicted, scanAt(world, predicted, rng));
  EXPECT_EQ(r.status, MatchStatus::kLowScore);
  EXPECT_EQ(r.pose.x, predicted.x);
}

// Far from the truth (outside the window) the matcher does not claim a match on a wrong pose.
TEST(CorrelativeScanMatcher, NoClaimOutsideTheWindow)
{
  const auto world = makeRoom();
  std::mt19937 rng(9);
  LogOddsMapper m(roomMapperParams());
  mapRoom(m, world, rng);
  ScanMatcherParams p;
  p.min_score = 0.6;
  CorrelativeScanMatcher matcher(p);
  const Pose2D truth{3.0, 4.0, 0.2};
  const MatchResult r = matcher.match(m, Pose2D{4.5, 5.0, 1.4}, scanAt(world, truth, rng));
  EXPECT_EQ(r.status, MatchStatus::kLowScore) << "score " << r.score;
}

TEST(MotionFilter, PassesOnlyAfterMotionOrTime)
{
  MotionFilterParams p;
  p.min_translation = 0.1;
  p.min_rotation = 0.1;
  p.max_interval = 5.0;
  MotionFilter f(p);
  EXPECT_FALSE(f.similar(0.0, Pose2D{}));  // the first scan always passes
  f.accept(0.0, Pose2D{});
  EXPECT_TRUE(f.similar(1.0, Pose2D{0.05, 0.05, 0.05}));
  EXPECT_FALSE(f.similar(1.0, Pose2D{0.11, 0.0, 0.0}));
  EXPECT_FALSE(f.similar(1.0, Pose2D{0.0, 0.0, -0.11}));
  EXPECT_TRUE(f.similar(1.0, Pose2D{0.0, 0.0, 2.0 * M_PI - 0.05}));  // angles wrap
  EXPECT_FALSE(f.similar(5.1, Pose2D{}));   // too long ago
  EXPECT_FALSE(f.similar(-1.0, Pose2D{}));  // clock went back
  f.reset();
  EXPECT_FALSE(f.similar(0.0, Pose2D{}));

  std::string why;
  p.min_translation = -1.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("motion_min_translation -1"), std::string::npos) << why;
  p = MotionFilterParams{};
  p.max_interval = 0.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("motion_max_interval 0"), std::string::npos) << why;
  EXPECT_THROW(MotionFilter{p}, std::invalid_argument);
}

// A standing robot integrates its scan once per max_interval, not once per scan.
TEST(MatchingMapper, StandingRobotIntegratesOnce)
{
  const auto world = makeRoom();
  std::mt19937 rng(2);
  MotionFilterParams mf;
  mf.max_interval = 5.0;
  MatchingMapper mm(roomMapperParams(), ScanMatcherParams{}, mf);
  const Pose2D q{3.0, 3.0, 0.1};
  int integrated = 0;
  for (int k = 0; k < 1000; ++k)  // 10 Hz for 100 s
  {
    const ScanUpdate u = mm.addScan(0.1 * k, q, scanAt(world, q, rng));
    integrated += u.outcome == ScanUpdate::Outcome::kIntegrated;
  }
  EXPECT_EQ(mm.mapper().scansIntegrated(), integrated);
  EXPECT_GE(integrated, 19);
  EXPECT_LE(integrated, 21);
  EXPECT_LT(std::hypot(mm.correction().x, mm.correction().y), 0.06);
}

// An unusable scan first does not hold back the good scan that follows at the same pose.
TEST(MatchingMapper, UnusableScanDoesNotBlockTheNext)
{
  const auto world = makeRoom();
  std::mt19937 rng(4);
  MatchingMapper mm(roomMapperParams(), ScanMatcherParams{}, MotionFilterParams{});
  RangeScan nan = emptyScan();
  std::fill(nan.ranges.begin(), nan.ranges.end(), std::numeric_limits<float>::quiet_NaN());
  const Pose2D q{3.0, 3.0, 0.0};
  ScanUpdate u = mm.addScan(0.0, q, nan);
  EXPECT_EQ(u.outcome, ScanUpdate::Outcome::kIntegrated);
  EXPECT_EQ(u.match.status, MatchStatus::kTooFewPoints);
  EXPECT_EQ(mm.mapper().scansIntegrated(), 0);
  u = mm.addScan(0.1, q, scanAt(world, q, rng));
  EXPECT_EQ(u.outcome, ScanUpdate::Outcome::kIntegrated);
  EXPECT_EQ(mm.mapper().scansIntegrated(), 1);

  RangeScan none = emptyScan();
  none.ranges.clear();
  u = mm.addScan(0.2, Pose2D{4.0, 3.0, 0.0}, none);
  EXPECT_EQ(u.outcome, ScanUpdate::Outcome::kInvalid);
  EXPECT_NE(u.why.find("no ranges"), std::string::npos) << u.why;
  u = mm.addScan(0.3, Pose2D{0.0, std::numeric_limits<double>::infinity(), 0.0}, scanAt(world, q, rng));
  EXPECT_EQ(u.outcome, ScanUpdate::Outcome::kInvalid);
  EXPECT_NE(u.why.find("odometry pose (0, inf"), std::string::npos) << u.why;
}

// Odometry with a Kobuki's heading drift (0.02 rad/m) and a 2 % scale error along a loop through the
// room: the matched poses stay near the truth, the odometry ones do not. (Measured here, seed 8:
// ATE 0.029 m; 0.10 m with the search alone, match_refine false; odometry 1.41 m.)
TEST(MatchingMapper, CorrectsDriftingOdometry)
{
  const auto world = makeRoom();
  const unsigned seed = 8;
  std::mt19937 rng(seed);
  MatchingMapper mm(roomMapperParams(), ScanMatcherParams{}, MotionFilterParams{});
  std::vector<Pose2D> route{{1.5, 1.5, 0}, {10.5, 1.5, 0}, {10.5, 6.5, 0}, {1.5, 6.5, 0}, {1.5, 2.0, 0}};
  Pose2D truth = route[0], odom = route[0];
  double sq_matched = 0.0, sq_odom = 0.0, worst = 0.0;
  int n = 0;
  auto step = [&](const Pose2D& next) {
    // Odometry: the true motion in the robot frame, scaled, with a heading drift per metre.
    Pose2D d = explorer_core::compose(explorer_core::inverse(truth), next);
    const double len = std::hypot(d.x, d.y);
    d.x *= 1.02;
    d.y *= 1.02;
    d.yaw += 0.02 * len;
    odom = explorer_core::compose(odom, d);
    truth = next;
    const ScanUpdate u = mm.addScan(0.1 * n, odom, scanAt(world, truth, rng));
    ASSERT_NE(u.outcome, ScanUpdate::Outcome::kInvalid) << u.why;
    const Pose2D est = explorer_core::compose(mm.correction(), odom);
    sq_matched += std::pow(dist(est, truth), 2);
    sq_odom += std::pow(dist(odom, truth), 2);
    worst = std::max(worst, dist(est, truth));
    ++n;
  };
  for (std::size_t k = 1; k < route.size(); ++k)
  {
    const double heading = std::atan2(route[k].y - truth.y, route[k].x - truth.x);
    while (std::abs(explorer_core::normalizeAngle(heading - truth.yaw)) > 1e-9)
    {
      const double dd = explorer_core::normalizeAngle(heading - truth.yaw);
      step(Pose2D{truth.x, truth.y, explorer_core::normalizeAngle(truth.yaw + std::clamp(dd, -0.15, 0.15))});
    }
    while (dist(truth, route[k]) > 1e-9)
    {
      const double dd = std::min(0.05, dist(truth, route[k]));
      step(Pose2D{truth.x + dd * std::cos(heading), truth.y + dd * std::sin(heading), truth.yaw});
    }
  }
  const double ate = std::sqrt(sq_matched / n), ate_odom = std::sqrt(sq_odom / n);
  std::printf("drift loop: %d scans, ATE matched %.4f m (worst %.3f), odometry %.3f m\n", n, ate, worst, ate_odom);
  EXPECT_LT(ate, 0.05) << "seed " << seed;
  EXPECT_LT(worst, 0.1) << "seed " << seed;
  EXPECT_GT(ate_odom, 0.3) << "the drift is too small to test anything";
}

// A corridor 2 m wide whose ends are beyond the lidar's range, mapped from poses all along it: a
// scan fixes the pose across the corridor and in heading, never along it. There the search must
// keep the prediction (odometry) rather than any of the nearly equal poses of its window.
// Returns the largest distance along the corridor between the match and the prediction [m].
double alongCorridor(const ScanMatcherParams& params, unsigned seed, double* worst_across)
{
  explorer_core::GridGeometry g;
  g.resolution = 0.05;
  g.width = 820;  // 41 m
  g.height = 60;  // 3 m
  explorer_core::OccupancyGrid w(g, explorer_core::kFree);
  for (int cx = 0; cx < g.width; ++cx)
    for (int cy : { 9, 10, 50, 51 })  // walls at y = 0.45..0.55 and 2.5..2.6
      w.at(cx, cy) = explorer_core::kOccupied;
  std::mt19937 rng(seed);
  MapperParams mp;
  mp.origin_x = -1.0;
  mp.origin_y = -1.0;
  mp.width = 43.0;
  mp.height = 5.0;
  LogOddsMapper m(mp);
  for (double x = 1.0; x <= 40.0; x += 0.05)
    m.integrate(Pose2D{x, 1.5, 0.0}, scanAt(w, Pose2D{x, 1.5, 0.0}, rng));
  CorrelativeScanMatcher matcher(params);
  std::uniform_real_distribution<double> ux(14.0, 26.0), along(-0.15, 0.15), across(-0.05, 0.05), turn(-0.03, 0.03);
  double worst_along = 0.0;
  *worst_across = 0.0;
  for (int trial = 0; trial < 20; ++trial)
  {
    const Pose2D truth{ux(rng), 1.5, 0.0};
    const Pose2D predicted{truth.x + along(rng), truth.y + across(rng), turn(rng)};
    const MatchResult r = matcher.match(m, predicted, scanAt(w, truth, rng));
    EXPECT_EQ(r.status, MatchStatus::kMatched) << "seed " << seed << " trial " << trial;
    worst_along = std::max(worst_along, std::abs(r.pose.x - predicted.x));
    *worst_across = std::max(*worst_across, std::abs(r.pose.y - truth.y));
  }
  return worst_along;
}

TEST(CorrelativeScanMatcher, KeepsTheOdometryAlongACorridor)
{
  for (unsigned seed : { 1u, 2u })
  {
    double across = 0.0;
    const double along = alongCorridor(ScanMatcherParams{}, seed, &across);
    std::printf("corridor, seed %u: the match within %.3f m of the prediction along, %.3f m of the truth across\n", seed,
                along, across);
    EXPECT_LT(along, 0.051) << "seed " << seed;
    EXPECT_LT(across, 0.03) << "seed " << seed;
  }
  // Without the motion prior the same scans slide along: the test can tell.
  ScanMatcherParams flat;
  flat.translation_prior_weight = flat.rotation_prior_weight = 0.0;
  flat.refine_translation_weight = flat.refine_rotation_weight = 0.1;
  double across = 0.0;
  const double along = alongCorridor(flat, 1u, &across);
  std::printf("corridor without the prior: within %.3f m of the prediction along\n", along);
  EXPECT_GT(along, 0.051);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
