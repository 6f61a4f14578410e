// libFuzzer harness: frontier detection, incremental update, reachability, gain and selection
// (FrontierPipeline) on random grids (any int8 cell values, sizes up to 96 x 96, any resolution
// in [0.01, 0.5] m) from arbitrary robot poses (NaN, inf, outside the map, in an obstacle).
#include <string>
#include <vector>

#include "explorer_core/fuzz_input.h"
#include "explorer_frontiers/frontier_pipeline.h"

namespace
{
void fail(const std::string& what) { explorer_core::fuzz::fail("fuzz_frontiers", what); }

void check(const explorer_core::OccupancyGrid& grid, const explorer_frontiers::FrontierResult& r)
{
  if (r.status != explorer_frontiers::ReachStatus::kOk && r.message.empty())
    fail(std::string("status ") + explorer_frontiers::toString(r.status) + " without a message");
  if (r.selected >= static_cast<int>(r.frontiers.size()) || r.selected < -1)
    fail("selected index " + std::to_string(r.selected) + " of " + std::to_string(r.frontiers.size()));
  for (const auto& f : r.frontiers)
  {
    if (f.cells.empty())
      fail("a frontier without cells");
    for (const auto& c : f.cells)
      if (!grid.geometry.contains(c))
        fail("frontier cell (" + std::to_string(c.x) + "," + std::to_string(c.y) + ") outside the grid");
    if (!grid.geometry.contains(f.viewpoint_cell))
      fail("viewpoint cell outside the grid");
    if (!explorer_core::isFinite(f.viewpoint))
      fail("viewpoint not finite");
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  explorer_frontiers::FrontierParams params;
  params.neighbourhood = in.ConsumeBool() ? 8 : 4;
  params.robot_radius = in.ConsumeFloatingPointInRange(0.0, 0.4);
  params.min_frontier_length = in.ConsumeFloatingPointInRange(0.0, 1.0);
  params.max_frontier_extent = in.ConsumeFloatingPointInRange(0.1, 5.0);
  params.gain_rays = in.ConsumeIntegralInRange<int>(1, 120);
  std::string error;
  if (!params.validate(&error))
    return 0;
  explorer_frontiers::FrontierPipeline pipeline(params);

  explorer_core::OccupancyGrid grid = explorer_core::fuzz::someGrid(in, 96);
  const explorer_core::Pose2D robot = explorer_core::fuzz::somePose(in, -25.0, 25.0);
  if (!pipeline.setMap(grid, error))
    fail("setMap refused a valid grid: " + error);
  check(grid, pipeline.update(robot, 0.0));

  // The same geometry with some cells changed: the incremental path, which must equal a full one.
  const int edits = in.ConsumeIntegralInRange<int>(0, 64);
  for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i)
    grid.data[in.ConsumeIntegralInRange<std::size_t>(0, grid.data.size() - 1)] = in.ConsumeIntegral<int8_t>();
  if (!pipeline.setMap(grid, error))
    fail("setMap refused a valid grid: " + error);
  const explorer_frontiers::FrontierResult incremental = pipeline.update(robot, 1.0);
  check(grid, incremental);
  explorer_frontiers::FrontierPipeline fresh(params);
  if (!fresh.setMap(grid, error))
    fail("setMap refused a valid grid: " + error);
  if (fresh.frontierCellCount() != pipeline.frontierCellCount())
    fail("incremental detection found " + std::to_string(pipeline.frontierCellCount()) + " frontier cells, a full one " +
         std::to_string(fresh.frontierCellCount()));
  return 0;
}
