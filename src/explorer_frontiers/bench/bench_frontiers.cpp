// Frontier benchmark on tiled real maps (issue 3). Prints key=value medians; not a test.
//
//   bench_frontiers MAP.yaml [--config frontiers.yaml]... [--trials N] [--scaling] [--cpu-time] [--size N]
//
// Builds N x N grids (N = 1000, 2000, 4000) by tiling the map's image and cropping, puts the robot
// on the clear cell nearest the centre of the first tile, and times (a) detection + clustering +
// viewpoints and (b) the whole update: (a) + wavefront reachability + gain + selection; at 4000,
// also (c) the incremental update for a scan-sized change (a 12 m x 12 m box revealed) as the
// nodelet runs it: diff against the last grid + FrontierDetector::update, and (c) + (b)'s rest.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "explorer_core/inflation.h"
#include "explorer_core/map_io.h"
#include "explorer_frontiers/frontier_detector.h"
#include "explorer_frontiers/frontier_pipeline.h"
#include "explorer_frontiers/frontier_selection.h"
#include "explorer_frontiers/params_yaml.h"

using explorer_core::Cell;
using explorer_core::OccupancyGrid;
using namespace explorer_frontiers;

namespace
{
bool g_cpu_time = false;  // --cpu-time: this thread's CPU time instead of wall time (shared machine)

double nowMs()
{
  if (g_cpu_time)
  {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

OccupancyGrid tile(const OccupancyGrid& src, int n)
{
  explorer_core::GridGeometry g = src.geometry;
  g.width = n;
  g.height = n;
  OccupancyGrid out(g, explorer_core::kUnknown);
  const int sw = src.geometry.width, sh = src.geometry.height;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      out.data[static_cast<std::size_t>(y) * n + x] = src.at(x % sw, y % sh);
  return out;
}

/// Clear (free, outside the dilated obstacles) cell nearest the given cell.
Cell nearestClear(const OccupancyGrid& grid, const FrontierParams& p, Cell c)
{
  const auto disc = explorer_core::CellDisc::make(p.inflationRadius(), grid.geometry.resolution);
  const auto t = p.thresholds();
  Cell best{-1, -1};
  long best_d = -1;
  const int n = std::max(grid.geometry.width, grid.geometry.height);
  for (int r = 0; r < n && best_d < 0; ++r)  // grow square rings until one holds a clear cell
    for (int y = c.y - r; y <= c.y + r; ++y)
      for (int x = c.x - r; x <= c.x + r; ++x)
      {
        if (std::max(std::abs(x - c.x), std::abs(y - c.y)) != r || !grid.geometry.contains(x, y))
          continue;
        if (!t.isFree(grid.at(x, y)) || explorer_core::nearObstacle(grid, t, disc, x, y))
          continue;
        const long d = static_cast<long>(x - c.x) * (x - c.x) + static_cast<long>(y - c.y) * (y - c.y);
        if (best_d < 0 || d < best_d)
        {
          best_d = d;
          best = Cell{x, y};
        }
      }
  return best;
}

struct Figures
{
  double detect_ms{0}, update_ms{0}, reach_ms{0};
  std::size_t clusters{0}, cells{0}, reachable{0}, reached{0};
};

Figures run(const OccupancyGrid& grid, const FrontierParams& p, const explorer_core::Pose2D& robot, int trials)
{
  FrontierDetector detector(p);
  FrontierSelector selector(p);
  std::vector<double> det, upd, reach;
  Figures f;
  std::vector<Frontier> frontiers;
  std::string error;
  for (int k = 0; k < trials + 1; ++k)  // the first run warms caches and allocations; not counted
  {
    const double t0 = nowMs();
    if (!detector.detect(grid, frontiers, error))
    {
      std::fprintf(stderr, "bench_frontiers: %s\n", error.c_str());
      std::exit(1);
    }
    const double t1 = nowMs();
    detector.computeReachability(robot, frontiers, error);
    const double t2 = nowMs();
    detector.computeGain(frontiers);
    selector.resetHysteresis();
    selector.select(frontiers, robot, grid.geometry.resolution, 0.0);
    const double t3 = nowMs();
    if (k == 0)
      continue;
    det.push_back(t1 - t0);
    reach.push_back(t2 - t1);
    upd.push_back(t3 - t0);
  }
  f.detect_ms = median(det);
  f.update_ms = median(upd);
  f.reach_ms = median(reach);
  f.clusters = frontiers.size();
  f.cells = detector.frontierCellCount();
  f.reached = detector.reachedCells();
  for (const Frontier& fr : frontiers)
    f.reachable += fr.reachable;
  return f;
}
struct Incremental
{
  double setmap_ms{0}, diff_ms{0}, update_ms{0};
  std::size_t clusters{0};
};

/// A scan-sized change on the N x N grid: each trial reveals a 12 m x 12 m box of the true map
/// that was unknown, centred 1 m further along x than the last (a robot driving). Timed: what the
/// nodelet does with the new grid, FrontierPipeline::setMap (diff against the last grid +
/// incremental update); then, for the whole update, reachability, gain and selection on top.
Incremental runIncremental(const OccupancyGrid& truth, const FrontierParams& p, const explorer_core::Pose2D& robot,
                           const Cell& start, int trials)
{
  const auto& g = truth.geometry;
  const int side = static_cast<int>(std::lround(12.0 / g.resolution));
  const int step = static_cast<int>(std::lround(1.0 / g.resolution));
  FrontierPipeline pipe(p);
  std::string error;
  std::vector<double> setmap, diff, update;
  OccupancyGrid before = truth;
  Incremental out;
  if (!pipe.setMap(truth, error))
  {
    std::fprintf(stderr, "bench_frontiers: %s\n", error.c_str());
    std::exit(1);
  }
  for (int k = 0; k < trials + 1; ++k)
  {
    const int cx = start.x + (k % 40) * step, cy = start.y;
    const cv::Rect box = cv::Rect(cx - side / 2, cy - side / 2, side, side) & cv::Rect(0, 0, g.width, g.height);
    for (int y = box.y; y < box.y + box.height; ++y)
      std::fill(before.data.begin() + static_cast<std::ptrdiff_t>(y) * g.width + box.x,
                before.data.begin() + static_cast<std::ptrdiff_t>(y) * g.width + box.x + box.width, explorer_core::kUnknown);
    if (!pipe.setMap(before, error))  // untimed: the map before the scan
      std::exit(1);
    OccupancyGrid after = truth;  // the copy the nodelet's message conversion makes
    const double t0 = nowMs();
    const cv::Rect changed = changedRegion(before, after);
    const double t1 = nowMs();
    if (!pipe.setMap(std::move(after), error) || !pipe.lastSetMapIncremental())
    {
      std::fprintf(stderr, "bench_frontiers: incremental setMap failed: %s\n", error.c_str());
      std::exit(1);
    }
    const double t2 = nowMs();
    const FrontierResult r = pipe.update(robot, 0.0);
    const double t3 = nowMs();
    for (int y = box.y; y < box.y + box.height; ++y)  // restore for the next trial
      std::copy(truth.data.begin() + static_cast<std::ptrdiff_t>(y) * g.width + box.x,
                truth.data.begin() + static_cast<std::ptrdiff_t>(y) * g.width + box.x + box.width,
                before.data.begin() + static_cast<std::ptrdiff_t>(y) * g.width + box.x);
    (void)changed;
    if (k == 0)
      continue;
    diff.push_back(t1 - t0);
    setmap.push_back(t2 - t1);
    update.push_back(t3 - t1);
    out.clusters = r.frontiers.size();
  }
  out.setmap_ms = median(setmap);
  out.diff_ms = median(diff);
  out.update_ms = median(update);
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string map_path;
  std::vector<std::string> configs;
  int trials = 15;
  bool scaling = false;
  int only_size = 0;  // --size N: just that size (profiling)
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc)
      configs.push_back(argv[++i]);
    else if (a == "--trials" && i + 1 < argc)
      trials = std::max(1, std::atoi(argv[++i]));
    else if (a == "--scaling")
      scaling = true;
    else if (a == "--cpu-time")
      g_cpu_time = true;
    else if (a == "--size" && i + 1 < argc)
      only_size = std::atoi(argv[++i]);
    else if (!a.empty() && a[0] != '-')
      map_path = a;
    else
    {
      std::fprintf(stderr, "usage: bench_frontiers MAP.yaml [--config F.yaml]... [--trials N] [--scaling] [--cpu-time] [--size N]\n");
      return 2;
    }
  }
  if (map_path.empty())
  {
    std::fprintf(stderr, "bench_frontiers: no map given\n");
    return 2;
  }
  FrontierParams params;
  std::string error;
  for (const auto& c : configs)
    if (!loadParamsYaml(c, params, error))
    {
      std::fprintf(stderr, "bench_frontiers: %s\n", error.c_str());
      return 1;
    }
  if (!params.validate(&error))
  {
    std::fprintf(stderr, "bench_frontiers: %s\n", error.c_str());
    return 1;
  }
  explorer_core::LoadedMap loaded;
  if (!explorer_core::loadMap(map_path, loaded, error))
  {
    std::fprintf(stderr, "bench_frontiers: %s\n", error.c_str());
    return 1;
  }
  const OccupancyGrid& src = loaded.grid;
  std::fprintf(stderr, "bench_frontiers: %s (%dx%d cells), %d trials, %s\n", map_path.c_str(), src.geometry.width,
               src.geometry.height, trials, g_cpu_time ? "thread CPU time" : "wall time");

  const std::vector<int> sizes = only_size > 0 ? std::vector<int>{only_size}
                                 : scaling    ? std::vector<int>{500, 1000, 1500, 2000, 3000, 4000}
                                              : std::vector<int>{1000, 2000, 4000};
  for (const int n : sizes)
  {
    const OccupancyGrid grid = tile(src, n);
    const Cell centre{std::min(n, src.geometry.width) / 2, std::min(n, src.geometry.height) / 2};
    const Cell rc = nearestClear(grid, params, centre);
    if (rc.x < 0)
    {
      std::fprintf(stderr, "bench_frontiers: no clear cell for the robot in the %dx%d grid\n", n, n);
      return 1;
    }
    const explorer_core::Pose2D robot{grid.geometry.cellCenterX(rc.x), grid.geometry.cellCenterY(rc.y), 0.0};
    const Figures f = run(grid, params, robot, trials);
    std::printf("frontiers_%d_ms=%.2f\n", n, f.detect_ms);
    if (n == 4000 || scaling)
      std::printf("frontiers_update_%d_ms=%.2f\n", n, f.update_ms);
    if (n == 4000)
    {
      const Incremental inc = runIncremental(grid, params, robot, rc, trials);
      std::printf("frontiers_incremental_%d_ms=%.2f\nfrontiers_incremental_update_%d_ms=%.2f\n", n, inc.setmap_ms, n,
                  inc.update_ms);
      if (scaling)
        std::printf("incremental_diff_%d_ms=%.2f\n", n, inc.diff_ms);
    }
    std::printf("clusters_%d=%zu\nfrontier_cells_%d=%zu\n", n, f.clusters, n, f.cells);
    if (scaling)
      std::printf("reach_%d_ms=%.2f\nreachable_clusters_%d=%zu\nreached_cells_%d=%zu\n", n, f.reach_ms, n, f.reachable,
                  n, f.reached);
  }

  if (scaling)
  {
    // Cost against the number of frontier cells at a fixed size: punch unknown discs of 1 m
    // radius into free space of the 4000 x 4000 grid (seeded), each adding a ring of frontier.
    OccupancyGrid grid = tile(src, 4000);
    const Cell rc = nearestClear(grid, params, {src.geometry.width / 2, src.geometry.height / 2});
    const explorer_core::Pose2D robot{grid.geometry.cellCenterX(rc.x), grid.geometry.cellCenterY(rc.y), 0.0};
    const unsigned seed = 7;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> coord(30, 3970);
    const int rad = static_cast<int>(1.0 / grid.geometry.resolution);
    int holes = 0;
    for (const int target : {0, 250, 1000, 4000})
    {
      while (holes < target)
      {
        const int cx = coord(rng), cy = coord(rng);
        if (!params.thresholds().isFree(grid.at(cx, cy)))
          continue;
        if (std::hypot(cx - rc.x, cy - rc.y) < 3 * rad)
          continue;
        for (int y = cy - rad; y <= cy + rad; ++y)
          for (int x = cx - rad; x <= cx + rad; ++x)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= rad * rad)
              grid.at(x, y) = explorer_core::kUnknown;
        ++holes;
      }
      const Figures f = run(grid, params, robot, trials);
      std::printf("holes_%d_frontier_cells=%zu\nholes_%d_clusters=%zu\nholes_%d_detect_ms=%.2f\nholes_%d_update_ms=%.2f\n",
                  target, f.cells, target, f.clusters, target, f.detect_ms, target, f.update_ms);
    }
  }
  return 0;
}
