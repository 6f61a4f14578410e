// Benchmark of CorrelativeScanMatcher on a real-size map: the office world (or the map_server YAML
// given) is mapped from 300 seeded free poses with ray-cast 360-beam scans (12 m, 0.01 m noise),
// then scans from other free poses are matched from a prediction off by up to 0.15 m and 0.15 rad.
// Prints medians [us] of the whole match (search + refinement), the search alone, and their
// difference per scan, and the share of matches within 0.05 m of the truth.
// Then the whole per-scan work of the mapper with scan_matching (MatchingMapper::addScan: motion
// filter, match, integration) for 720-beam scans into a fixed 4000 x 4000 map (200 m at 0.05 m)
// holding the office, from the same kind of predictions: slam_scan_ms, the median [ms].
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "explorer_core/map_io.h"
#include "explorer_core/ray_casting.h"
#include "explorer_mapping/matching_mapper.h"
#include "explorer_mapping/scan_matcher.h"

namespace
{
using Clock = std::chrono::steady_clock;
using explorer_core::Pose2D;

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: bench_scan_matcher WORLD.yaml [TRIALS]\n");
    return 2;
  }
  const int trials = argc > 2 ? std::max(1, std::atoi(argv[2])) : 300;
  explorer_core::LoadedMap world;
  std::string error;
  if (!explorer_core::loadMap(argv[1], world, error))
  {
    std::fprintf(stderr, "bench_scan_matcher: %s\n", error.c_str());
    return 1;
  }
  const auto& g = world.grid.geometry;
  const explorer_core::OccupancyThresholds th;
  auto blocked = [&](int cx, int cy) { return !th.isFree(world.grid.at(cx, cy)); };
  const unsigned seed = 42;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_int_distribution<int> ux(0, g.width - 1), uy(0, g.height - 1);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI), off(-0.15, 0.15);
  // Free poses at least 0.3 m from anything blocked.
  auto freePose = [&]() {
    for (;;)
    {
      const int cx = ux(rng), cy = uy(rng);
      bool ok = true;
      for (int dy = -6; dy <= 6 && ok; ++dy)
        for (int dx = -6; dx <= 6 && ok; ++dx)
          ok = g.contains(cx + dx, cy + dy) && !blocked(cx + dx, cy + dy);
      if (ok)
        return Pose2D{g.cellCenterX(cx), g.cellCenterY(cy), uyaw(rng)};
    }
  };
  explorer_mapping::RangeScan scan;
  auto setBeams = [&](int beams) {
    scan.angle_min = -M_PI;
    scan.angle_increment = 2.0 * M_PI / beams;
    scan.angle_max = scan.angle_min + (beams - 1) * scan.angle_increment;
    scan.range_min = 0.15;
    scan.range_max = 12.0;
    scan.ranges.resize(beams);
  };
  setBeams(360);
  auto scanAt = [&](const Pose2D& q) {
    for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    {
      const double a = q.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const auto hit = explorer_core::castRay(g, q.x, q.y, a, scan.range_max, blocked);
      scan.ranges[i] = hit.hit ? static_cast<float>(std::clamp(hit.range + noise(rng), 0.15, 11.99)) :
                                 std::numeric_limits<float>::infinity();
    }
  };

  explorer_mapping::MapperParams mp;
  explorer_mapping::LogOddsMapper map(mp);
  for (int k = 0; k < 300; ++k)
  {
    const Pose2D q = freePose();
    scanAt(q);
    map.integrate(q, scan);
  }
  explorer_mapping::ScanMatcherParams full, search_only;
  search_only.refine = false;
  explorer_mapping::CorrelativeScanMatcher a(full), b(search_only);
  std::vector<double> us_full, us_search;
  int close = 0, matched = 0;
  for (int t = 0; t < trials; ++t)
  {
    const Pose2D truth = freePose();
    scanAt(truth);
    const Pose2D predicted{truth.x + off(rng), truth.y + off(rng), truth.yaw + off(rng)};
    auto t0 = Clock::now();
    const auto ra = a.match(map, predicted, scan);
    us_full.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    t0 = Clock::now();
    b.match(map, predicted, scan);
    us_search.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    matched += ra.status == explorer_mapping::MatchStatus::kMatched;
    close += ra.status == explorer_mapping::MatchStatus::kMatched &&
             std::hypot(ra.pose.x - truth.x, ra.pose.y - truth.y) < 0.05;
  }
  const double full_us = median(us_full), search_us = median(us_search);
  std::printf("slam_match_us=%.0f\n", full_us);
  std::printf("slam_match_search_us=%.0f\n", search_us);
  std::printf("slam_match_refine_us=%.0f\n", full_us - search_us);
  std::printf("slam_match_within_5cm=%.3f\n", static_cast<double>(close) / trials);
  std::printf("slam_match_matched=%.3f\n", static_cast<double>(matched) / trials);

  // The mapper's whole step, 720 beams, a 4000 x 4000 map with the office at its centre.
  setBeams(720);
  explorer_mapping::MapperParams big;
  big.grow = false;
  big.width = big.height = 4000 * big.resolution;
  big.origin_x = g.origin_x + 0.5 * (g.width * g.resolution - big.width);
  big.origin_y = g.origin_y + 0.5 * (g.height * g.resolution - big.height);
  explorer_mapping::MatchingMapper mm(big, explorer_mapping::ScanMatcherParams{},
                                      explorer_mapping::MotionFilterParams{});
  double time = 0.0;
  for (int k = 0; k < 300; ++k)
  {
    const Pose2D q = freePose();
    scanAt(q);
    mm.setCorrection(Pose2D{0.0, 0.0, 0.0});
    mm.addScan(time += 1.0, q, scan);  // odometry exact: the map is built where the scans were taken
  }
  std::vector<double> ms_step;
  int integrated = 0;
  for (int t = 0; t < trials; ++t)
  {
    const Pose2D truth = freePose();
    scanAt(truth);
    // Odometry off by up to 0.15 m / 0.15 rad, the correction reset: the prediction is that far off.
    const Pose2D odom{truth.x + off(rng), truth.y + off(rng), truth.yaw + off(rng)};
    mm.setCorrection(Pose2D{0.0, 0.0, 0.0});
    const auto t0 = Clock::now();
    const auto u = mm.addScan(time += 1.0, odom, scan);
    ms_step.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    integrated += u.outcome == explorer_mapping::ScanUpdate::Outcome::kIntegrated;
  }
  std::printf("slam_scan_ms=%.2f\n", median(ms_step));
  std::printf("slam_scan_integrated=%.3f\n", static_cast<double>(integrated) / trials);
  return 0;
}
