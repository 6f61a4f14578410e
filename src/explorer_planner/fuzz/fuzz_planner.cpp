// libFuzzer harness: the planner's validity checker (MapSnapshot + ValidityRule), Dubins distances
// and sampling, a short seeded RRT* query and the blocked-path check, on random grids (up to
// 64 x 64, any int8 values) with arbitrary poses (NaN, inf, huge, outside the map).
#include <cmath>
#include <string>
#include <vector>

#include "explorer_core/fuzz_input.h"
#include "explorer_planner/dubins_planner.h"
#include "explorer_planner/map_snapshot.h"

using explorer_core::Pose2D;
using explorer_core::fuzz::somePose;

namespace
{
void fail(const std::string& what) { explorer_core::fuzz::fail("fuzz_planner", what); }

std::string str(const Pose2D& p)
{
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.yaw) + ")";
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  static const bool quiet = [] {
    explorer_planner::setOmplLogSink([](int, const std::string&) {});
    return true;
  }();
  (void)quiet;
  FuzzedDataProvider in(data, size);
  explorer_planner::PlannerParams params;
  params.turning_radius = in.ConsumeFloatingPointInRange(0.05, 1.0);
  params.robot_radius = in.ConsumeFloatingPointInRange(0.05, 0.4);
  params.unknown_policy = in.PickValueInArray({"free", "forbidden", "near_start"});
  params.goal_search_radius = in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange(0.0, 1.0);
  params.max_iterations = in.ConsumeIntegralInRange<int>(1, 60);
  params.time_budget = 0.01;  // [s] a few iterations: the checks, not the search, are under test
  params.shortcut_attempts = in.ConsumeIntegralInRange<int>(0, 20);
  params.seed = in.ConsumeIntegralInRange<int>(0, 1000);
  std::string why;
  if (!params.validate(&why))
    return 0;

  const explorer_core::OccupancyGrid grid = explorer_core::fuzz::someGrid(in, 64);
  // Poses mostly on or near the map (64 cells of 0.05 m: 3.2 m), sometimes any bit pattern.
  const auto pose = [&in, &grid] {
    Pose2D p = somePose(in, -2.0, 6.0);
    p.x += grid.geometry.origin_x;
    p.y += grid.geometry.origin_y;
    return p;
  };
  const Pose2D start = pose();
  const Pose2D goal = pose();

  // Validity checker on an immutable snapshot.
  explorer_core::OccupancyThresholds thresholds;
  thresholds.free_max = params.free_max;
  thresholds.occupied_min = params.occupied_min;
  const explorer_planner::MapSnapshot snapshot(grid, thresholds);
  const explorer_planner::ValidityRule rule(snapshot, params, start);
  for (int i = 0; i < 4; ++i)
  {
    const Pose2D p = pose();
    const bool ok = rule.valid(p.x, p.y);
    if (ok && !grid.geometry.containsWorld(p.x, p.y))
      fail("valid position outside the map " + str(p));
    const double safe = rule.safeRadius(p.x, p.y);
    if (!(safe >= 0.0) || (!ok && safe > 0.0))
      fail("safeRadius " + std::to_string(safe) + " at " + str(p));
  }

  // Dubins sampling between arbitrary poses.
  const double spacing = in.ConsumeFloatingPointInRange(0.01, 0.5);
  const std::vector<Pose2D> samples = explorer_planner::sampleDubins(start, goal, params.turning_radius, spacing);
  for (const auto& s : samples)
    if (!explorer_core::isFinite(s))
      fail("sampleDubins gave a non-finite pose between " + str(start) + " and " + str(goal));
  const double d = explorer_planner::dubinsDistance(start, goal, params.turning_radius);
  if (explorer_core::isFinite(start) && explorer_core::isFinite(goal) && std::isfinite(d) &&
      d * (1.0 + 1e-9) + 1e-6 < std::hypot(goal.x - start.x, goal.y - start.y))
    fail("Dubins distance below the straight line");

  // A short, seeded query, then the path check the nodelet runs on every map.
  explorer_planner::DubinsPlanner planner(params);
  planner.setMap(grid);
  explorer_planner::PlanRequest req;
  req.start = start;
  req.goal = goal;
  req.use_goal_heading = in.ConsumeBool();
  req.seed = params.seed;
  const explorer_planner::PlanResult r = planner.plan(req);
  if (r.status != explorer_planner::PlanStatus::kSuccess && r.status != explorer_planner::PlanStatus::kNoSolution &&
      r.message.empty())
    fail(std::string("status ") + explorer_planner::toString(r.status) + " without a message");
  for (const auto& p : r.path)
    if (!explorer_core::isFinite(p))
      fail("non-finite pose in a planned path");
  if (r.status == explorer_planner::PlanStatus::kSuccess && r.path.empty())
    fail("success with an empty path");
  std::vector<Pose2D> path = r.path;
  const int extra = in.ConsumeIntegralInRange<int>(0, 4);
  for (int i = 0; i < extra; ++i)
    path.push_back(pose());
  const int blocked = planner.firstBlockedIndex(path, start, in.ConsumeIntegralInRange<std::size_t>(0, path.size() + 1));
  if (blocked < -1 || blocked >= static_cast<int>(path.size()))
    fail("firstBlockedIndex " + std::to_string(blocked) + " of " + std::to_string(path.size()));
  return 0;
}
