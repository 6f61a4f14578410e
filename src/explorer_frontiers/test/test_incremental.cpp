// Incremental frontier detection (FrontierDetector::update, FrontierPipeline::setMap on a grid of
// the same geometry) against a full detection, on real maps under seeded random edits.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

#include "explorer_core/map_io.h"
#include "explorer_frontiers/frontier_detector.h"
#include "explorer_frontiers/frontier_pipeline.h"

using explorer_core::Cell;
using explorer_core::kFree;
using explorer_core::kUnknown;
using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using namespace explorer_frontiers;

namespace
{
OccupancyGrid loadMap(const std::string& name)
{
  explorer_core::LoadedMap m;
  std::string error;
  const std::string path = std::string(FRONTIERS_MAPS_DIR) + "/" + name;
  if (!explorer_core::loadMap(path, m, error))
    ADD_FAILURE() << "cannot load " << path << ": " << error;
  return m.grid;
}

/// Every field of two frontier lists, compared exactly: the incremental result must be the full
/// one, not an approximation of it (so doubles are compared with ==, on purpose). Empty when
/// equal, else the first difference.
std::string difference(const std::vector<Frontier>& a, const std::vector<Frontier>& b)
{
  std::ostringstream s;
  if (a.size() != b.size())
  {
    s << "sizes " << a.size() << " vs " << b.size();
    return s.str();
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const Frontier& p = a[i];
    const Frontier& q = b[i];
    const bool same = p.id == q.id && p.cells == q.cells && p.bbox_min == q.bbox_min && p.bbox_max == q.bbox_max &&
                      p.centroid_x == q.centroid_x && p.centroid_y == q.centroid_y && p.median_cell == q.median_cell &&
                      p.viewpoint_cell == q.viewpoint_cell && p.viewpoint.x == q.viewpoint.x &&
                      p.viewpoint.y == q.viewpoint.y && p.viewpoint.yaw == q.viewpoint.yaw &&
                      p.reachable == q.reachable && p.path_distance == q.path_distance &&
                      p.information_gain == q.information_gain && p.narrow == q.narrow;
    if (!same)
    {
      s << "frontier " << i << ": id " << p.id << "/" << q.id << ", " << p.cells.size() << "/" << q.cells.size()
        << " cells from (" << p.bbox_min.x << "," << p.bbox_min.y << ")/(" << q.bbox_min.x << "," << q.bbox_min.y
        << "), viewpoint (" << p.viewpoint_cell.x << "," << p.viewpoint_cell.y << ")/(" << q.viewpoint_cell.x << ","
        << q.viewpoint_cell.y << ")";
      return s.str();
    }
  }
  return "";
}

/// One seeded edit of the kind a scan or a SLAM correction makes, inside a random box; returns
/// the box it may have touched (a superset of the changed cells, clipped to the grid).
cv::Rect randomEdit(OccupancyGrid& g, const OccupancyGrid& truth, std::mt19937& rng)
{
  const int w = g.geometry.width, h = g.geometry.height;
  std::uniform_int_distribution<int> kind(0, 5), side(1, 80), value(-1, 100);
  const int bw = kind(rng) == 0 ? 240 : side(rng), bh = kind(rng) == 0 ? 240 : side(rng);
  // Some boxes hug the grid's border (clipping, border rows and columns).
  std::uniform_int_distribution<int> ux(-bw / 2, w - bw / 2), uy(-bh / 2, h - bh / 2);
  const cv::Rect box = cv::Rect(ux(rng), uy(rng), bw, bh) & cv::Rect(0, 0, w, h);
  switch (kind(rng))
  {
    case 0:  // a scan reveals the true map
    case 1:
      for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x)
          g.at(x, y) = truth.at(x, y);
      break;
    case 2:  // forget a region (unknown)
      for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x)
          g.at(x, y) = kUnknown;
      break;
    case 3:  // a wall appears along the box's diagonal
      for (int t = 0; t < std::max(box.width, box.height); ++t)
      {
        const int x = box.x + t * box.width / std::max(box.width, box.height);
        const int y = box.y + t * box.height / std::max(box.width, box.height);
        g.at(x, y) = 100;
      }
      break;
    default:  // noise: SLAM probabilities anywhere in the box
    {
      std::uniform_int_distribution<int> px(box.x, box.x + box.width - 1), py(box.y, box.y + box.height - 1);
      const int n = std::max(1, box.area() / 20);
      for (int i = 0; i < n; ++i)
        g.at(px(rng), py(rng)) = static_cast<int8_t>(value(rng));
    }
  }
  return box;
}

/// Starting map: the real map with seeded unknown discs punched into it (and the map's own
/// unknown), so that there are frontiers all over.
OccupancyGrid withHoles(const OccupancyGrid& truth, std::mt19937& rng, int holes)
{
  OccupancyGrid g = truth;
  std::uniform_int_distribution<int> ux(0, g.geometry.width - 1), uy(0, g.geometry.height - 1), ur(3, 40);
  for (int i = 0; i < holes; ++i)
  {
    const int cx = ux(rng), cy = uy(rng), r = ur(rng);
    for (int y = std::max(0, cy - r); y <= std::min(g.geometry.height - 1, cy + r); ++y)
      for (int x = std::max(0, cx - r); x <= std::min(g.geometry.width - 1, cx + r); ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
          g.at(x, y) = kUnknown;
  }
  return g;
}

Pose2D clearPose(FrontierDetector& d, const OccupancyGrid& g, std::mt19937& rng)
{
  std::uniform_int_distribution<int> ux(0, g.geometry.width - 1), uy(0, g.geometry.height - 1);
  for (int i = 0; i < 100000; ++i)
  {
    const Cell c{ux(rng), uy(rng)};
    if (d.isClear(c))
      return {g.geometry.cellCenterX(c.x), g.geometry.cellCenterY(c.y), 0.3};
  }
  return {g.geometry.cellCenterX(g.geometry.width / 2), g.geometry.cellCenterY(g.geometry.height / 2), 0.0};
}

/// The parameters these tests were written with: the struct defaults of then (min_frontier_length
/// 0.3 m; the default is now config/frontiers.yaml's 0.5 m), so that they keep checking as many
/// short clusters as before.
FrontierParams testParams()
{
  FrontierParams p;
  p.min_frontier_length = 0.3;
  return p;
}

void checkRandomEdits(const std::string& map, int neighbourhood, unsigned seed, int steps,
                      FrontierParams p = testParams())
{
  SCOPED_TRACE("map " + map + ", seed " + std::to_string(seed) + ", neighbourhood " + std::to_string(neighbourhood) +
               ", dilation " + std::to_string(p.inflationRadius()) + " m");
  const OccupancyGrid truth = loadMap(map);
  ASSERT_FALSE(truth.data.empty());
  std::mt19937 rng(seed);
  p.neighbourhood = neighbourhood;
  FrontierDetector inc(p), full(p);
  OccupancyGrid grid = withHoles(truth, rng, 60);
  OccupancyGrid previous;
  std::vector<Frontier> fi, ff;
  std::string error;
  ASSERT_TRUE(inc.detect(grid, fi, error)) << error;
  std::uniform_int_distribution<int> edits(1, 4), grow(0, 3);
  std::size_t narrow_seen = 0;  // narrow frontiers met, so that their update is checked too
  for (int step = 0; step < steps; ++step)
  {
    SCOPED_TRACE("step " + std::to_string(step));
    previous = grid;
    cv::Rect touched;
    for (int e = edits(rng); e > 0; --e)
      touched |= randomEdit(grid, truth, rng);
    // The incremental update is exact for any box that holds the change: the diffed box (what
    // the pipeline passes), or a larger one (what a mapper reporting its scan window passes).
    const cv::Rect diffed = changedRegion(previous, grid);
    if (!diffed.empty())
    {
      ASSERT_TRUE((diffed & touched) == diffed) << "changedRegion outside the edited box";
    }
    const int g = grow(rng);
    const cv::Rect box = step % 3 == 0 ? cv::Rect(touched.x - g, touched.y - g, touched.width + 2 * g,
                                                  touched.height + 2 * g)
                                       : diffed;
    ASSERT_TRUE(inc.update(grid, box, fi, error)) << error;
    ASSERT_TRUE(full.detect(grid, ff, error)) << error;
    ASSERT_EQ(inc.frontierCellCount(), full.frontierCellCount());
    ASSERT_EQ(difference(fi, ff), "");
    narrow_seen += std::count_if(ff.begin(), ff.end(), [](const Frontier& f) { return f.narrow; });
    if (step % 5 == 0)
    {
      // The masks the wavefront reads were updated too: same reachability, viewpoints and gain.
      const Pose2D robot = clearPose(full, grid, rng);
      std::vector<Frontier> ri = fi, rf = ff;
      ASSERT_EQ(inc.computeReachability(robot, ri, error), full.computeReachability(robot, rf, error));
      inc.computeGain(ri);
      full.computeGain(rf);
      ASSERT_EQ(inc.reachedCells(), full.reachedCells());
      ASSERT_EQ(difference(ri, rf), "");
    }
  }
  if (p.narrow_frontiers && p.min_frontier_length > 0.0 && p.inflationRadius() > p.min_frontier_length / 2)
  {
    EXPECT_GT(narrow_seen, 0u) << "no narrow frontier met: the test does not check their update";
  }
}
}  // namespace

TEST(IncrementalUpdate, EqualsFullDetectionOnTheOfficeUnderRandomEdits)
{
  checkRandomEdits("office.yaml", 8, 11, 60);
}

TEST(IncrementalUpdate, EqualsFullDetectionOnARealSlamMapUnderRandomEdits)
{
  checkRandomEdits("utexas_gdc_3.yaml", 8, 23, 40);
}

TEST(IncrementalUpdate, EqualsFullDetectionWithTheFourNeighbourhood)
{
  checkRandomEdits("willow_2010.yaml", 4, 37, 40);
}

TEST(IncrementalUpdate, EqualsFullDetectionWithOtherDilationRadii)
{
  FrontierParams wide = testParams();  // 0.277 m: 5 cells at 0.05 m, and longer minimum clusters
  wide.inflation_margin = 0.10;
  wide.min_frontier_length = 0.5;
  checkRandomEdits("office.yaml", 8, 41, 30, wide);
  FrontierParams none = testParams();  // a dilation radius of 0 cells
  none.robot_radius = 0.01;
  none.inflation_margin = 0.0;
  checkRandomEdits("office.yaml", 8, 43, 30, none);
}

TEST(IncrementalUpdate, EqualsFullDetectionAroundNarrowDoorsUnderSmallEdits)
{
  // Whether a short cluster is a narrow frontier depends on dilated frontier cells up to
  // min_frontier_length away, beyond what a change of its own cells reaches: small edits near
  // doors of 0.45-0.75 m (the shipped parameters), where such clusters live.
  FrontierParams p;  // shipped: 0.217 m dilation, 0.5 m minimum, narrow frontiers on
  OccupancyGrid truth(explorer_core::GridGeometry{200, 120, 0.05, 0.0, 0.0}, kFree);
  for (int x : {40, 80, 120, 160})
  {
    for (int y = 0; y < 120; ++y)
      truth.at(x, y) = 100;
    for (int d = 0; d < 3; ++d)  // three doors in each wall, 9 to 15 cells wide
    {
      const int y0 = 10 + 38 * d + (x / 40) % 3, width = 9 + (x / 40 + 2 * d) % 7;
      for (int y = y0; y < y0 + width; ++y)
        truth.at(x, y) = kFree;
    }
  }
  std::mt19937 rng(61);
  OccupancyGrid grid = truth;
  for (int y = 0; y < 120; ++y)  // the rooms behind each wall unknown at first, in part
    for (int x = 0; x < 200; ++x)
      if ((x / 40) % 2 == 1 && x % 40 > 3)
        grid.at(x, y) = kUnknown;
  FrontierDetector inc(p), full(p);
  std::vector<Frontier> fi, ff;
  std::string error;
  ASSERT_TRUE(inc.detect(grid, fi, error)) << error;
  std::uniform_int_distribution<int> ux(0, 199), uy(0, 119), side(1, 6), kind(0, 2);
  std::size_t narrow_seen = 0;
  for (int step = 0; step < 3000; ++step)
  {
    SCOPED_TRACE("step " + std::to_string(step));
    const OccupancyGrid previous = grid;
    const cv::Rect box = cv::Rect(ux(rng), uy(rng), side(rng), side(rng)) & cv::Rect(0, 0, 200, 120);
    const int k = kind(rng);
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x)
        grid.at(x, y) = k == 0 ? truth.at(x, y) : (k == 1 ? kUnknown : grid.at(x, y));
    if (k == 2)
      grid.at(box.x, box.y) = 100;  // a speck of noise
    ASSERT_TRUE(inc.update(grid, changedRegion(previous, grid), fi, error)) << error;
    ASSERT_TRUE(full.detect(grid, ff, error)) << error;
    ASSERT_EQ(difference(fi, ff), "");
    narrow_seen += std::count_if(ff.begin(), ff.end(), [](const Frontier& f) { return f.narrow; });
  }
  EXPECT_GT(narrow_seen, 0u);
}

TEST(IncrementalUpdate, NoChangeKeepsTheResult)
{
  std::mt19937 rng(5);
  const OccupancyGrid g = withHoles(loadMap("office.yaml"), rng, 20);
  FrontierDetector d{testParams()};
  std::vector<Frontier> a, b;
  std::string error;
  ASSERT_TRUE(d.detect(g, a, error));
  b = a;
  ASSERT_TRUE(d.update(g, cv::Rect(), b, error));
  EXPECT_EQ(difference(a, b), "");
}

TEST(IncrementalUpdate, APipelineDiffsSameGeometryAndRedoesAGrownOrShiftedMap)
{
  const unsigned seed = 3;
  std::mt19937 rng(seed);
  const OccupancyGrid truth = loadMap("office.yaml");
  OccupancyGrid grid = withHoles(truth, rng, 30);
  FrontierPipeline pipe{testParams()};
  FrontierDetector full{testParams()};
  std::vector<Frontier> ff;
  std::string error;
  ASSERT_TRUE(pipe.setMap(grid, error)) << error;
  EXPECT_FALSE(pipe.lastSetMapIncremental());

  randomEdit(grid, truth, rng);
  ASSERT_TRUE(pipe.setMap(grid, error)) << error;
  EXPECT_TRUE(pipe.lastSetMapIncremental());
  ASSERT_TRUE(full.detect(grid, ff, error));
  EXPECT_EQ(difference(pipe.clusters(), ff), "") << "seed " << seed;

  // The map grows by 50 cells on the left and bottom (origin moves): a full detection.
  explorer_core::GridGeometry gg = grid.geometry;
  gg.width += 50;
  gg.height += 50;
  gg.origin_x -= 50 * gg.resolution;
  gg.origin_y -= 50 * gg.resolution;
  OccupancyGrid grown(gg, kUnknown);
  for (int y = 0; y < grid.geometry.height; ++y)
    for (int x = 0; x < grid.geometry.width; ++x)
      grown.at(x + 50, y + 50) = grid.at(x, y);
  ASSERT_TRUE(pipe.setMap(grown, error)) << error;
  EXPECT_FALSE(pipe.lastSetMapIncremental());
  ASSERT_TRUE(full.detect(grown, ff, error));
  EXPECT_EQ(difference(pipe.clusters(), ff), "");

  // Same size, shifted origin: also a full detection (cells mean other places now).
  OccupancyGrid shifted = grown;
  shifted.geometry.origin_x += shifted.geometry.resolution;
  ASSERT_TRUE(pipe.setMap(shifted, error)) << error;
  EXPECT_FALSE(pipe.lastSetMapIncremental());

  // Then incremental again, and still exact.
  randomEdit(shifted, grown, rng);
  ASSERT_TRUE(pipe.setMap(shifted, error)) << error;
  EXPECT_TRUE(pipe.lastSetMapIncremental());
  ASSERT_TRUE(full.detect(shifted, ff, error));
  EXPECT_EQ(difference(pipe.clusters(), ff), "");

  // A bad grid leaves no map; the next good one is detected in full.
  OccupancyGrid bad = shifted;
  bad.data.pop_back();
  EXPECT_FALSE(pipe.setMap(bad, error));
  EXPECT_FALSE(pipe.hasMap());
  ASSERT_TRUE(pipe.setMap(shifted, error)) << error;
  EXPECT_FALSE(pipe.lastSetMapIncremental());
  EXPECT_EQ(difference(pipe.clusters(), ff), "");
}

TEST(ChangedRegion, BoundsExactlyTheChangedCells)
{
  explorer_core::GridGeometry g;
  g.width = 130;
  g.height = 40;
  OccupancyGrid a(g, 0);
  OccupancyGrid b = a;
  EXPECT_TRUE(changedRegion(a, b).empty());
  b.at(7, 30) = 100;
  b.at(120, 3) = kUnknown;
  b.at(64, 12) = 5;
  EXPECT_EQ(changedRegion(a, b), cv::Rect(7, 3, 114, 28));
  OccupancyGrid other(explorer_core::GridGeometry{131, 40, 0.05, 0.0, 0.0}, 0);
  EXPECT_THROW(changedRegion(a, other), std::invalid_argument);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
