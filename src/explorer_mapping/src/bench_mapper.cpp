// Benchmark of LogOddsMapper: one 360-beam scan integrated into a 4000 x 4000 grid (0.05 m cells),
// from a different pose each trial so that the grid is not cache-hot. Prints key=value medians.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "explorer_mapping/log_odds_mapper.h"

namespace
{
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median time [us] of integrating `scans` (one per pose).
double timeScans(explorer_mapping::LogOddsMapper& m, const std::vector<explorer_core::Pose2D>& poses,
                 const std::vector<explorer_mapping::RangeScan>& scans)
{
  std::vector<double> us;
  us.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    const auto t0 = Clock::now();
    m.integrate(poses[i], scans[i]);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  return median(us);
}
}  // namespace

int main(int argc, char** argv)
{
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 500;
  const unsigned seed = 42;
  explorer_mapping::MapperParams p;
  p.grow = false;
  p.origin_x = 0.0;
  p.origin_y = 0.0;
  p.width = 200.0;  // 4000 cells
  p.height = 200.0;
  explorer_mapping::LogOddsMapper m(p);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(15.0, 185.0), yaw(-M_PI, M_PI), range(0.5, 12.0);
  explorer_mapping::RangeScan base;
  base.angle_min = -M_PI;
  base.angle_increment = 2.0 * M_PI / 360.0;
  base.angle_max = base.angle_min + 359 * base.angle_increment;
  base.range_min = 0.15;
  base.range_max = 12.0;
  std::vector<explorer_core::Pose2D> poses;
  std::vector<explorer_mapping::RangeScan> mixed, far;
  for (int i = 0; i < trials; ++i)
  {
    poses.push_back({pos(rng), pos(rng), yaw(rng)});
    explorer_mapping::RangeScan s = base;
    s.ranges.resize(360);
    for (float& r : s.ranges)
      r = static_cast<float>(range(rng));
    mixed.push_back(s);
    std::fill(s.ranges.begin(), s.ranges.end(), 11.9f);
    far.push_back(s);
  }
  // Returns uniform in [0.5, 12) m (mean 6.25 m, 125 cells per beam), and every beam at 11.9 m.
  const double mixed_us = timeScans(m, poses, mixed);
  const double far_us = timeScans(m, poses, far);

  std::vector<double> export_ms;
  explorer_core::OccupancyGrid out;
  for (int i = 0; i < 5; ++i)
  {
    m.integrate(poses[static_cast<std::size_t>(i)], mixed[static_cast<std::size_t>(i)]);
    out = explorer_core::OccupancyGrid{};  // full export each time
    const auto t0 = Clock::now();
    m.exportInto(out);
    export_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::vector<double> dirty_ms;
  for (int i = 0; i < 20; ++i)
  {
    m.integrate(poses[static_cast<std::size_t>(i)], mixed[static_cast<std::size_t>(i)]);
    const auto t0 = Clock::now();
    m.exportInto(out);  // dirty box of one scan only
    dirty_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::printf("mapper_scan_us=%.1f\n", mixed_us);
  std::printf("mapper_scan_12m_us=%.1f\n", far_us);
  std::printf("mapper_export_full_ms=%.2f\n", median(export_ms));
  std::printf("mapper_export_dirty_ms=%.3f\n", median(dirty_ms));
  std::printf("mapper_grid_cells=%d\n", m.geometry().width * m.geometry().height);
  std::printf("mapper_trials=%d\n", trials);
  return 0;
}
