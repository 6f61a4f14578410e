#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "explorer_mapping/log_odds_mapper.h"

using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using explorer_mapping::CellBox;
using explorer_mapping::checkScan;
using explorer_mapping::IntegrationStats;
using explorer_mapping::LogOddsMapper;
using explorer_mapping::MapperParams;
using explorer_mapping::RangeScan;

namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol = 1e-3;  // storage quantum of the log-odds

// 4 m x 2 m fixed map of 0.05 m cells with its origin at (0, 0); hit 0.85, miss -0.4.
MapperParams smallParams()
{
  MapperParams p;
  p.log_odds_hit = 0.85;
  p.log_odds_miss = -0.4;
  p.grow = false;
  p.origin_x = 0.0;
  p.origin_y = 0.0;
  p.width = 4.0;
  p.height = 2.0;
  return p;
}

// A scan of `ranges.size()` beams starting at `angle_min`, `increment` apart.
RangeScan makeScan(std::vector<float> ranges, double angle_min = 0.0, double increment = 1e-6,
                   double range_max = 10.0)
{
  RangeScan s;
  s.angle_min = angle_min;
  s.angle_increment = increment;
  s.angle_max = angle_min + increment * static_cast<double>(ranges.size() - 1);
  s.range_min = 0.1;
  s.range_max = range_max;
  s.ranges = std::move(ranges);
  return s;
}

// Distance from (ox, oy) along (dx, dy) to the boundary of the box [bx0, bx1] x [by0, by1] (slab
// method): from inside, where the ray leaves it; from outside, where it enters (inf: never).
double rayBox(double ox, double oy, double dx, double dy, double bx0, double by0, double bx1, double by1, bool inside)
{
  double tn = -kInf, tf = kInf;
  const double o[2] = {ox, oy}, d[2] = {dx, dy}, lo[2] = {bx0, by0}, hi[2] = {bx1, by1};
  for (int i = 0; i < 2; ++i)
  {
    if (d[i] == 0.0)
    {
      if (o[i] < lo[i] || o[i] > hi[i])
        return inside ? 0.0 : kInf;
      continue;
    }
    double ta = (lo[i] - o[i]) / d[i], tb = (hi[i] - o[i]) / d[i];
    if (ta > tb)
      std::swap(ta, tb);
    tn = std::max(tn, ta);
    tf = std::min(tf, tb);
  }
  if (inside)
    return tf;
  return (tn <= tf && tn > 0.0) ? tn : kInf;
}

// Sensor at the centre of cell (0, 20) of smallParams(), i.e. (0.025, 1.025).
const Pose2D kSensor{0.025, 1.025, 0.0};
}  // namespace

TEST(MapperParams, DefaultsAreValidAndBadValuesAreNamed)
{
  std::string why;
  EXPECT_TRUE(MapperParams{}.validate(&why)) << why;
  struct Case
  {
    const char* name;
    void (*apply)(MapperParams&);
  };
  const Case cases[] = {
      {"resolution", [](MapperParams& p) { p.resolution = 0.0; }},
      {"log_odds_hit", [](MapperParams& p) { p.log_odds_hit = -0.1; }},
      {"log_odds_miss", [](MapperParams& p) { p.log_odds_miss = 0.2; }},
      {"log_odds_min", [](MapperParams& p) { p.log_odds_min = -1.0; }},  // above log_odds_free
      {"log_odds_free", [](MapperParams& p) { p.log_odds_free = 0.1; }},
      {"log_odds_occupied", [](MapperParams& p) { p.log_odds_occupied = kNaN; }},
      {"log_odds_max", [](MapperParams& p) { p.log_odds_max = 0.5; }},  // below log_odds_occupied
      {"origin", [](MapperParams& p) { p.origin_x = kInf; }},
      {"width", [](MapperParams& p) { p.width = 0.01; }},
      {"height", [](MapperParams& p) { p.height = -3.0; }},
      {"grow_margin", [](MapperParams& p) { p.grow_margin = -1.0; }},
      {"max_size", [](MapperParams& p) { p.max_size = 10.0; }},  // below width 20
      {"max_range", [](MapperParams& p) { p.max_range = -1.0; }},
      {"no_return_clear_range", [](MapperParams& p) { p.no_return_clear_range = 0.0; }},
      {"grazing_margin", [](MapperParams& p) { p.grazing_margin = -1.0; }},
  };
  for (const Case& c : cases)
  {
    MapperParams p;
    c.apply(p);
    EXPECT_FALSE(p.validate(&why)) << c.name;
    EXPECT_NE(why.find(c.name), std::string::npos) << "'" << why << "' should name " << c.name;
    EXPECT_THROW(LogOddsMapper{p}, std::invalid_argument) << c.name;
  }
}

TEST(MapperParams, LogOddsHelpers)
{
  EXPECT_NEAR(explorer_mapping::logOdds(0.5), 0.0, 1e-12);
  EXPECT_NEAR(explorer_mapping::logOdds(0.7), 0.8473, 1e-4);
  EXPECT_NEAR(explorer_mapping::probability(explorer_mapping::logOdds(0.12)), 0.12, 1e-12);
}

TEST(CheckScan, AcceptsBothAngleMaxConventionsAndNamesBadFields)
{
  RangeScan s = makeScan(std::vector<float>(360, 1.0f), -M_PI, 2.0 * M_PI / 360.0);
  std::string why;
  EXPECT_TRUE(checkScan(s, &why)) << why;  // angle_max = last beam
  s.angle_max = M_PI;                      // angle_max = end of the field of view
  EXPECT_TRUE(checkScan(s, &why)) << why;
  s.ranges.resize(300);
  EXPECT_FALSE(checkScan(s, &why));
  EXPECT_NE(why.find("300 ranges"), std::string::npos) << why;

  RangeScan bad = makeScan({1.0f, 1.0f});
  bad.angle_increment = 0.0;
  EXPECT_FALSE(checkScan(bad, &why));
  EXPECT_NE(why.find("angle_increment"), std::string::npos) << why;
  bad = makeScan({1.0f, 1.0f});
  bad.angle_min = kNaN;
  EXPECT_FALSE(checkScan(bad, &why));
  EXPECT_NE(why.find("angle_min"), std::string::npos) << why;
  bad = makeScan({1.0f, 1.0f});
  bad.range_max = 0.05;
  EXPECT_FALSE(checkScan(bad, &why));
  EXPECT_NE(why.find("range_max"), std::string::npos) << why;
  bad = makeScan({1.0f, 1.0f});
  bad.ranges.clear();
  EXPECT_FALSE(checkScan(bad, &why));
}

TEST(LogOddsMapper, HitMarksTheReturnCellAndClearsTheCellsBefore)
{
  LogOddsMapper m(smallParams());
  // End point x = 0.025 + 1.0 = 1.025: cell 20.
  const IntegrationStats st = m.integrate(kSensor, makeScan({1.0f}));
  EXPECT_EQ(st.hits, 1);
  EXPECT_FALSE(st.clipped);
  for (int x = 0; x < 20; ++x)
    EXPECT_NEAR(m.logOddsAt(x, 20), -0.4, kTol) << "cell " << x;
  EXPECT_NEAR(m.logOddsAt(20, 20), 0.85, kTol);
  EXPECT_NEAR(m.logOddsAt(21, 20), 0.0, kTol);
  EXPECT_NEAR(m.logOddsAt(5, 21), 0.0, kTol);  // the row above is untouched
  EXPECT_EQ(m.valueAt(20, 20), explorer_core::kOccupied);
  EXPECT_EQ(m.valueAt(5, 20), explorer_core::kUnknown);  // one miss is not enough for free
}

TEST(LogOddsMapper, RepeatedUpdatesClampAndClassify)
{
  LogOddsMapper m(smallParams());
  for (int i = 0; i < 20; ++i)
    m.integrate(kSensor, makeScan({1.0f}));
  EXPECT_NEAR(m.logOddsAt(3, 20), -2.0, kTol);
  EXPECT_NEAR(m.logOddsAt(20, 20), 3.5, kTol);
  EXPECT_EQ(m.valueAt(3, 20), explorer_core::kFree);
  EXPECT_EQ(m.valueAt(20, 20), explorer_core::kOccupied);
  // The obstacle moves away: the clamp lets the old hit cell turn free within a few scans.
  for (int i = 0; i < 20; ++i)
    m.integrate(kSensor, makeScan({2.0f}));
  EXPECT_EQ(m.valueAt(20, 20), explorer_core::kFree);
  EXPECT_EQ(m.valueAt(40, 20), explorer_core::kOccupied);
}

TEST(LogOddsMapper, ReturnOnACellBorderBelongsToTheCellBeyond)
{
  LogOddsMapper m(smallParams());
  m.integrate(kSensor, makeScan({0.975f}));  // end point x = 1.0, the border of cells 19 and 20
  EXPECT_NEAR(m.logOddsAt(19, 20), -0.4, kTol);
  EXPECT_NEAR(m.logOddsAt(20, 20), 0.85, kTol);
}

TEST(LogOddsMapper, HitCellIsNotClearedByAGrazingBeamOfTheSameScan)
{
  LogOddsMapper m(smallParams());
  // Two (nearly) parallel beams: the first returns in cell 10, the second passes it and returns in 30.
  m.integrate(kSensor, makeScan({0.5f, 1.5f}));
  EXPECT_NEAR(m.logOddsAt(10, 20), 0.85, kTol);
  EXPECT_NEAR(m.logOddsAt(30, 20), 0.85, kTol);
  EXPECT_NEAR(m.logOddsAt(5, 20), -0.8, kTol);  // both beams cleared it
  EXPECT_NEAR(m.logOddsAt(20, 20), -0.4, kTol);
  // Two returns in the same cell count once.
  LogOddsMapper m2(smallParams());
  m2.integrate(kSensor, makeScan({0.5f, 0.51f}));
  EXPECT_NEAR(m2.logOddsAt(10, 20), 0.85, kTol);
}

TEST(LogOddsMapper, NaNNegativeInfinityAndShortRangesAreSkipped)
{
  LogOddsMapper m(smallParams());
  const IntegrationStats st = m.integrate(
      kSensor, makeScan({static_cast<float>(kNaN), static_cast<float>(-kInf), 0.05f, 0.0f}));
  EXPECT_EQ(st.invalid, 4);
  EXPECT_EQ(st.hits, 0);
  EXPECT_TRUE(m.dirtyBox().empty());
  const OccupancyGrid g = m.exportGrid();
  for (int8_t v : g.data)
    ASSERT_EQ(v, explorer_core::kUnknown);
}

TEST(LogOddsMapper, NoReturnBeamsClearOnlyWhenAskedAndNeverMarkAHit)
{
  // +inf and r >= range_max both mean "no return".
  const RangeScan scan = makeScan({static_cast<float>(kInf), 10.0f, 25.0f}, 0.0, 1e-6, 10.0);
  {
    LogOddsMapper m(smallParams());
    const IntegrationStats st = m.integrate(kSensor, scan);
    EXPECT_EQ(st.no_return_skipped, 3);
    EXPECT_TRUE(m.dirtyBox().empty());
    EXPECT_NEAR(m.logOddsAt(5, 20), 0.0, kTol);
  }
  {
    MapperParams p = smallParams();
    p.clear_no_return = true;
    p.no_return_clear_range = 1.0;  // end point x = 1.025: cells 0..20 cleared
    LogOddsMapper m(p);
    const IntegrationStats st = m.integrate(kSensor, scan);
    EXPECT_EQ(st.no_return_cleared, 3);
    EXPECT_EQ(st.hits, 0);
    EXPECT_NEAR(m.logOddsAt(21, 20), 0.0, kTol);
    for (int x = 0; x <= 20; ++x)
      EXPECT_NEAR(m.logOddsAt(x, 20), -1.2, kTol) << "cell " << x;  // a miss from each of the 3 beams
  }
}

TEST(LogOddsMapper, ReturnsBeyondMaxRangeClearUpToItWithoutAHit)
{
  MapperParams p = smallParams();
  p.max_range = 1.0;
  LogOddsMapper m(p);
  const IntegrationStats st = m.integrate(kSensor, makeScan({3.0f}));
  EXPECT_EQ(st.truncated, 1);
  EXPECT_EQ(st.hits, 0);
  for (int x = 0; x <= 20; ++x)
    EXPECT_NEAR(m.logOddsAt(x, 20), -0.4, kTol) << "cell " << x;
  EXPECT_NEAR(m.logOddsAt(21, 20), 0.0, kTol);
  EXPECT_NEAR(m.logOddsAt(60, 20), 0.0, kTol);  // where the return was
}

TEST(LogOddsMapper, SensorYawRotatesTheBeams)
{
  LogOddsMapper m(smallParams());
  // Facing +y, beam at +90 degrees in the sensor frame: it points along -x.
  const Pose2D pose{2.025, 0.025, M_PI / 2};
  m.integrate(pose, makeScan({1.0f}, M_PI / 2));
  EXPECT_NEAR(m.logOddsAt(20, 0), 0.85, kTol);
  EXPECT_NEAR(m.logOddsAt(30, 0), -0.4, kTol);
  EXPECT_NEAR(m.logOddsAt(40, 0), -0.4, kTol);
  EXPECT_NEAR(m.logOddsAt(41, 0), 0.0, kTol);
}

TEST(LogOddsMapper, NonFinitePoseOrBadScanChangesNothing)
{
  LogOddsMapper m(smallParams());
  IntegrationStats st = m.integrate(Pose2D{kNaN, 1.0, 0.0}, makeScan({1.0f}));
  EXPECT_EQ(st.invalid, 1);
  RangeScan bad = makeScan({1.0f, 1.0f});
  bad.ranges.push_back(1.0f);
  bad.ranges.push_back(1.0f);  // 4 ranges for 2 angles
  st = m.integrate(kSensor, bad);
  EXPECT_EQ(st.invalid, 4);
  EXPECT_TRUE(m.dirtyBox().empty());
}

TEST(LogOddsMapper, FixedBoundsClipBeamsAndDropReturnsOutside)
{
  LogOddsMapper m(smallParams());  // x in [0, 4)
  const IntegrationStats st = m.integrate(Pose2D{3.025, 1.025, 0.0}, makeScan({2.0f}));
  EXPECT_TRUE(st.clipped);
  EXPECT_FALSE(st.grew);
  EXPECT_EQ(m.geometry().width, 80);
  for (int x = 60; x < 80; ++x)
    EXPECT_NEAR(m.logOddsAt(x, 20), -0.4, kTol) << "cell " << x;
  // A sensor outside the map still clears the part of the beam inside it.
  LogOddsMapper m2(smallParams());
  const IntegrationStats st2 = m2.integrate(Pose2D{-1.0, 1.025, 0.0}, makeScan({2.0f}));
  EXPECT_TRUE(st2.clipped);
  EXPECT_NEAR(m2.logOddsAt(0, 20), -0.4, kTol);
  EXPECT_NEAR(m2.logOddsAt(19, 20), -0.4, kTol);
  EXPECT_NEAR(m2.logOddsAt(20, 20), 0.85, kTol);  // x = 1.0 is the border: the cell beyond
  // Entirely outside: nothing.
  LogOddsMapper m3(smallParams());
  EXPECT_TRUE(m3.integrate(Pose2D{-5.0, -5.0, 0.0}, makeScan({1.0f})).clipped);
  EXPECT_TRUE(m3.dirtyBox().empty());
}

TEST(LogOddsMapper, GrowsInChunksKeepingTheLatticeAndTheCells)
{
  MapperParams p = smallParams();
  p.grow = true;
  p.origin_x = 0.01;  // a lattice that is not aligned with 0
  p.grow_margin = 1.0;
  LogOddsMapper m(p);
  const Pose2D pose{1.035, 1.035, 0.0};
  m.integrate(pose, makeScan({0.5f}));
  const auto before = m.geometry();
  const auto old_hit = before.worldToCell(1.535, 1.035);
  ASSERT_NEAR(m.logOddsAt(old_hit.x, old_hit.y), 0.85, kTol);

  // Beams to x = 1.035 + 5 and x = 1.035 - 3, y = 1.035 + 2.
  const IntegrationStats st = m.integrate(pose, makeScan({5.0f, 2.0f, 3.0f}, 0.0, M_PI / 2));
  EXPECT_TRUE(st.grew);
  EXPECT_FALSE(st.clipped);
  EXPECT_EQ(st.hits, 3);
  const auto& g = m.geometry();
  // Grown by what was needed plus the margin (20 cells) on the sides that needed it.
  EXPECT_GE(g.origin_x + g.width * g.resolution, 6.035 + 1.0 - 1e-9);
  EXPECT_LE(g.origin_x, 1.035 - 3.0 - 1.0 + 1e-9);
  EXPECT_GE(g.origin_y + g.height * g.resolution, 3.035 + 1.0 - 1e-9);
  EXPECT_NEAR(g.origin_y, 0.0, 1e-9);  // nothing needed below
  // Origin still on the configured lattice.
  const double kx = (g.origin_x - p.origin_x) / p.resolution;
  EXPECT_NEAR(kx, std::round(kx), 1e-9);
  // The old cells moved with the origin: the first hit is still at its world position (since then
  // passed once by the 5 m beam).
  const auto moved = g.worldToCell(1.535, 1.035);
  EXPECT_NEAR(m.logOddsAt(moved.x, moved.y), 0.85 - 0.4, kTol);
  const auto far = g.worldToCell(6.035, 1.035);
  EXPECT_NEAR(m.logOddsAt(far.x, far.y), 0.85, kTol);
  const auto left = g.worldToCell(1.035 - 3.0, 1.035);
  EXPECT_NEAR(m.logOddsAt(left.x, left.y), 0.85, kTol);
  // The dirty box (nothing exported yet) covers every update, in the new cell coordinates.
  const CellBox& d = m.dirtyBox();
  EXPECT_LE(d.min_x, left.x);
  EXPECT_GE(d.max_x, far.x);
  EXPECT_LE(d.min_y, moved.y);
  EXPECT_GE(d.max_y, g.worldToCell(1.035, 3.035).y);
}

TEST(LogOddsMapper, GrowthStopsAtMaxSize)
{
  MapperParams p = smallParams();
  p.grow = true;
  p.max_size = 6.0;  // 120 cells
  LogOddsMapper m(p);
  const IntegrationStats st = m.integrate(kSensor, makeScan({9.0f}, 0.0, 1e-6, 20.0));
  EXPECT_TRUE(st.grew);
  EXPECT_TRUE(st.clipped);
  EXPECT_EQ(m.geometry().width, 120);
  EXPECT_NEAR(m.logOddsAt(119, 20), -0.4, kTol);
  // A wild pose far away cannot make it allocate more.
  m.integrate(Pose2D{1e12, -1e12, 0.3}, makeScan({9.0f}, 0.0, 1e-6, 20.0));
  EXPECT_LE(m.geometry().width, 120);
  EXPECT_LE(m.geometry().height, 120);
}

TEST(LogOddsMapper, DirtyBoxAndIncrementalExport)
{
  LogOddsMapper m(smallParams());
  OccupancyGrid out;
  CellBox box = m.exportInto(out);  // first export: everything
  EXPECT_EQ(box.min_x, 0);
  EXPECT_EQ(box.max_x, 79);
  EXPECT_EQ(box.max_y, 39);
  EXPECT_TRUE(m.dirtyBox().empty());

  for (int i = 0; i < 5; ++i)
    m.integrate(kSensor, makeScan({1.0f}));
  box = m.dirtyBox();
  EXPECT_EQ(box.min_x, 0);
  EXPECT_EQ(box.max_x, 20);
  EXPECT_EQ(box.min_y, 20);
  EXPECT_EQ(box.max_y, 20);

  out.at(50, 30) = 42;  // outside the dirty box: an incremental export must not touch it
  const CellBox written = m.exportInto(out);
  EXPECT_EQ(written.max_x, 20);
  EXPECT_EQ(out.at(50, 30), 42);
  EXPECT_EQ(out.at(3, 20), explorer_core::kFree);
  EXPECT_EQ(out.at(20, 20), explorer_core::kOccupied);
  EXPECT_EQ(out.at(21, 20), explorer_core::kUnknown);
  // Full export agrees with valueAt() everywhere.
  const OccupancyGrid full = m.exportGrid();
  ASSERT_TRUE(full.valid());
  for (int y = 0; y < full.geometry.height; ++y)
    for (int x = 0; x < full.geometry.width; ++x)
      ASSERT_EQ(full.at(x, y), m.valueAt(x, y)) << x << "," << y;
  m.reset();
  EXPECT_EQ(m.exportGrid().at(20, 20), explorer_core::kUnknown);
}

// A 6 m x 4 m room (walls 0.1 m thick, inner faces on cell borders) with a 0.5 m pillar, scanned
// with 360 beams from a loop of poses with seeded noise; the map must match the room.
TEST(LogOddsMapper, RectangularRoomAgreesWithTheTruth)
{
  const double x0 = 0.0, y0 = 0.0, x1 = 6.0, y1 = 4.0;  // inner faces
  const double px0 = 3.0, py0 = 1.5, px1 = 3.5, py1 = 2.0;  // pillar
  MapperParams p;  // growing, default model
  p.origin_x = -1.0;
  p.origin_y = -1.0;
  p.width = 2.0;
  p.height = 2.0;
  LogOddsMapper m(p);
  const unsigned seed = 20261214;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  RangeScan scan = makeScan(std::vector<float>(360, 0.0f), -M_PI, 2.0 * M_PI / 360.0, 12.0);
  for (int k = 0; k < 200; ++k)
  {
    const double a = 2.0 * M_PI * k / 200.0;
    const Pose2D pose{3.0 + 2.0 * std::cos(a), 2.0 + 1.2 * std::sin(a), a + M_PI / 2};
    for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    {
      const double b = pose.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const double dx = std::cos(b), dy = std::sin(b);
      const double r = std::min(rayBox(pose.x, pose.y, dx, dy, x0, y0, x1, y1, true),
                                rayBox(pose.x, pose.y, dx, dy, px0, py0, px1, py1, false));
      scan.ranges[i] = static_cast<float>(r + noise(rng));
    }
    m.integrate(pose, scan);
  }
  const OccupancyGrid g = m.exportGrid();
  int known = 0, agree = 0, free_truth = 0, free_known = 0;
  for (int cy = 0; cy < g.geometry.height; ++cy)
    for (int cx = 0; cx < g.geometry.width; ++cx)
    {
      const double x = g.geometry.cellCenterX(cx), y = g.geometry.cellCenterY(cy);
      const bool in_room = x > x0 && x < x1 && y > y0 && y < y1;
      const bool in_pillar = x > px0 && x < px1 && y > py0 && y < py1;
      const bool in_wall = !in_room && x > x0 - 0.1 && x < x1 + 0.1 && y > y0 - 0.1 && y < y1 + 0.1;
      if (!in_room && !in_wall)
        continue;  // outside the building: never seen, must stay unknown
      const bool truth_free = in_room && !in_pillar;
      free_truth += truth_free;
      const int8_t v = g.at(cx, cy);
      if (v == explorer_core::kUnknown)
        continue;
      ++known;
      free_known += truth_free && v == explorer_core::kFree;
      agree += (v == explorer_core::kFree) == truth_free;
    }
  for (int cy = 0; cy < g.geometry.height; ++cy)
    for (int cx = 0; cx < g.geometry.width; ++cx)
    {
      const double x = g.geometry.cellCenterX(cx), y = g.geometry.cellCenterY(cy);
      if (x < x0 - 0.1 || x > x1 + 0.1 || y < y0 - 0.1 || y > y1 + 0.1)
      {
        ASSERT_EQ(g.at(cx, cy), explorer_core::kUnknown) << "seed " << seed << " cell " << cx << "," << cy;
      }
    }
  ASSERT_GT(known, 0);
  EXPECT_GE(static_cast<double>(agree) / known, 0.99) << "seed " << seed << ": " << agree << " of " << known;
  EXPECT_GE(static_cast<double>(free_known) / free_truth, 0.95) << "seed " << seed;
}

// A wall 0.03 m thick whose face lies 0.01 m into a row of 0.05 m cells (a one-pixel wall of a
// 0.03 m world image, as in the corpus's thin_walls), seen by a robot driving along it 0.8 m away:
// most of the beams that hit it skim it, and each runs through the 0.04 m of free space in that row
// before its return. Cleared up to their returns (grazing_margin 0), they erase the wall in places
// (the free cells found next to unknown space there are frontiers that never go away); sparing the
// cells that the wall's face crosses over the last cell's distance from it, the row stays a wall.
// The row in front stays free.
TEST(LogOddsMapper, AThinWallSkimmedByTheBeamsStaysAWall)
{
  const double wall_y0 = -0.02, wall_y1 = 0.01;  // the wall [m]; its face at y = 0.01
  auto run = [&](double grazing_margin, int* wall_free, int* wall_occupied, int* front_free) {
    MapperParams p;  // the default model, 0.05 m cells on a lattice through (0, 0)
    p.grow = false;
    p.origin_x = 0.0;
    p.origin_y = -0.5;
    p.width = 12.0;
    p.height = 2.0;
    p.grazing_margin = grazing_margin;
    LogOddsMapper m(p);
    const unsigned seed = 20261224;
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01);  // the simulator's default
    RangeScan scan = makeScan(std::vector<float>(360, 0.0f), -M_PI, 2.0 * M_PI / 360.0, 12.0);
    for (double x = 0.5; x <= 11.5; x += 0.05)
    {
      const Pose2D pose{x, 0.8, 0.0};
      for (std::size_t i = 0; i < scan.ranges.size(); ++i)
      {
        const double b = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        const double r = rayBox(pose.x, pose.y, std::cos(b), std::sin(b), 0.0, wall_y0, 12.0, wall_y1, false);
        scan.ranges[i] = std::isfinite(r) ? static_cast<float>(r + noise(rng)) : std::numeric_limits<float>::infinity();
      }
      m.integrate(pose, scan);
    }
    const OccupancyGrid g = m.exportGrid();
    *wall_free = *wall_occupied = *front_free = 0;
    const int wall_row = g.geometry.worldToCell(1.0, 0.025).y;  // y in [0, 0.05]
    for (int cx = g.geometry.worldToCell(2.0, 0.0).x; cx <= g.geometry.worldToCell(10.0, 0.0).x; ++cx)
    {
      *wall_free += g.at(cx, wall_row) == explorer_core::kFree;
      *wall_occupied += g.at(cx, wall_row) == explorer_core::kOccupied;
      *front_free += g.at(cx, wall_row + 1) == explorer_core::kFree;
    }
  };
  const int cells = 161;  // x in [2, 10]
  int wall_free, wall_occupied, front_free;
  run(MapperParams{}.grazing_margin, &wall_free, &wall_occupied, &front_free);
  std::printf("margin default: wall free %d occupied %d, front free %d\n", wall_free, wall_occupied, front_free);
  EXPECT_EQ(wall_free, 0) << "wall cells mapped free";
  EXPECT_GE(wall_occupied, 0.95 * cells) << "the wall row known occupied (the rest stays unknown)";
  EXPECT_EQ(front_free, cells) << "the free row in front of the wall";
  run(0.0, &wall_free, &wall_occupied, &front_free);
  std::printf("margin 0: wall free %d occupied %d, front free %d\n", wall_free, wall_occupied, front_free);
  EXPECT_GT(wall_free, 0) << "clearing up to every return no longer erases the wall: the test proves nothing";
}

TEST(LogOddsMapper, APriorMapExportsAsSavedAndNewScansCanOverturnIt)
{
  // The map of a first run: a room mapped from (1, 1) in a growing map.
  MapperParams p = smallParams();
  p.grow = true;
  p.grow_margin = 1.0;
  LogOddsMapper first(p);
  for (int i = 0; i < 5; ++i)
    first.integrate(Pose2D{1.0, 1.0, 0.0}, makeScan({2.0f, 0.6f, 3.0f, 0.6f}, 0.0, M_PI / 2));
  const OccupancyGrid saved = first.exportGrid();

  // A resumed run starts from it: every known cell exports as saved, whatever the lattice offset.
  MapperParams q = p;
  q.origin_x = -3.0;  // another initial box, so the prior must be placed, not copied
  LogOddsMapper resumed(q);
  std::string why;
  long long dropped = -1;
  ASSERT_TRUE(resumed.loadPrior(saved, &why, &dropped)) << why;
  EXPECT_EQ(dropped, 0);
  const OccupancyGrid back = resumed.exportGrid();
  int known = 0;
  for (int y = 0; y < saved.geometry.height; ++y)
    for (int x = 0; x < saved.geometry.width; ++x)
    {
      const int8_t v = saved.at(x, y);
      if (v == explorer_core::kUnknown)
        continue;
      ++known;
      const double wx = saved.geometry.cellCenterX(x), wy = saved.geometry.cellCenterY(y);
      const auto c = back.geometry.worldToCell(wx, wy);
      ASSERT_TRUE(back.geometry.contains(c.x, c.y));
      EXPECT_EQ(back.at(c.x, c.y), v) << "cell at (" << wx << ", " << wy << ")";
    }
  EXPECT_GT(known, 50);

  // The prior's wall at x = 3 is not final: misses through it turn it free, as they would a scan's.
  const auto wall = back.geometry.worldToCell(3.025, 1.0);
  ASSERT_EQ(back.at(wall.x, wall.y), explorer_core::kOccupied);
  int misses = 0;
  for (; misses < 20 && resumed.valueAt(wall.x, wall.y) != explorer_core::kFree; ++misses)
    resumed.integrate(Pose2D{1.0, 1.0, 0.0}, makeScan({3.0f}));
  EXPECT_GT(misses, 3) << "a prior wall should not vanish in a few scans";
  EXPECT_LT(misses, 20) << "a prior wall must not be final";

  // Another resolution is refused, naming both, and changes nothing.
  MapperParams r = p;
  r.resolution = 0.1;
  LogOddsMapper coarse(r);
  const auto before = coarse.geometry();
  EXPECT_FALSE(coarse.loadPrior(saved, &why));
  EXPECT_NE(why.find("resolution 0.05"), std::string::npos) << why;
  EXPECT_NE(why.find("0.1"), std::string::npos) << why;
  EXPECT_EQ(coarse.geometry().width, before.width);
  EXPECT_TRUE(coarse.dirtyBox().empty());

  // Fixed bounds that hold only part of the prior: the rest is dropped and counted.
  MapperParams f = smallParams();
  f.width = 2.0;
  LogOddsMapper fixed(f);
  ASSERT_TRUE(fixed.loadPrior(saved, &why, &dropped)) << why;
  EXPECT_GT(dropped, 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
