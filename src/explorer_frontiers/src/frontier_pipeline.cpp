#include "explorer_frontiers/frontier_pipeline.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace explorer_frontiers
{
namespace
{
bool sameGeometry(const explorer_core::GridGeometry& a, const explorer_core::GridGeometry& b)
{
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution && a.origin_x == b.origin_x &&
         a.origin_y == b.origin_y;
}
}  // namespace

cv::Rect changedRegion(const explorer_core::OccupancyGrid& before, const explorer_core::OccupancyGrid& after)
{
  const explorer_core::GridGeometry& g = before.geometry;
  if (!sameGeometry(g, after.geometry) || before.data.size() != g.size() || after.data.size() != g.size())
    throw std::invalid_argument("frontiers: changedRegion of grids " + g.describe() + " and " +
                                after.geometry.describe() + " of different geometry");
  const std::size_t w = static_cast<std::size_t>(g.width);
  const int8_t* a = before.data.data();
  const int8_t* b = after.data.data();
  int x0 = g.width, x1 = -1, y0 = -1, y1 = -1;
  for (int y = 0; y < g.height; ++y)
  {
    const int8_t* ra = a + y * w;
    const int8_t* rb = b + y * w;
    if (std::memcmp(ra, rb, w) == 0)
      continue;
    if (y0 < 0)
      y0 = y;
    y1 = y;
    // Columns: only what can still widen the box is compared.
    int x = 0;
    while (x < x0 && ra[x] == rb[x])
      ++x;
    x0 = std::min(x0, x);
    int e = g.width - 1;
    while (e > x1 && ra[e] == rb[e])
      --e;
    x1 = std::max(x1, e);
  }
  if (y0 < 0)
    return cv::Rect();
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

FrontierPipeline::FrontierPipeline(const FrontierParams& params)
  : params_(params), detector_(params), selector_(params)
{
}

bool FrontierPipeline::setMap(explorer_core::OccupancyGrid grid, std::string& error)
{
  last_incremental_ = false;
  if (has_map_ && grid.valid() && sameGeometry(grid.geometry, grid_.geometry))
  {
    const cv::Rect changed = changedRegion(grid_, grid);
    grid_ = std::move(grid);
    has_map_ = detector_.update(grid_, changed, clusters_, error);
    last_incremental_ = has_map_;
  }
  else
  {
    grid_ = std::move(grid);
    has_map_ = detector_.detect(grid_, clusters_, error);
  }
  if (!has_map_)
    clusters_.clear();
  return has_map_;
}

FrontierResult FrontierPipeline::update(const explorer_core::Pose2D& robot, double now)
{
  FrontierResult result;
  if (!has_map_)
  {
    result.message = "frontiers: no valid map yet";
    return result;
  }
  result.frontier_cells = detector_.frontierCellCount();
  if (clusters_.empty())
  {
    // Nothing to reach (e.g. an all-unknown map, or exploration finished): an empty answer, not a
    // complaint about the robot's pose.
    result.status = ReachStatus::kOk;
    return result;
  }
  result.frontiers = clusters_;
  result.status = detector_.computeReachability(robot, result.frontiers, result.message);
  if (result.status != ReachStatus::kOk)
    return result;
  result.reachable_cells = detector_.reachedCells();
  detector_.computeGain(result.frontiers);
  // A narrow frontier (a door the dilation nearly closes) is a goal only when the robot can get
  // there and it shows enough unknown area; the same few clear cells beside a wall or a block
  // that the lidar only grazed show little.
  const double cell_area = grid_.geometry.resolution * grid_.geometry.resolution;
  result.frontiers.erase(std::remove_if(result.frontiers.begin(), result.frontiers.end(),
                                        [&](const Frontier& f) {
                                          return f.narrow && (!f.reachable || f.information_gain * cell_area <
                                                                                  params_.min_narrow_gain);
                                        }),
                         result.frontiers.end());
  // The legs between viewpoints: one wavefront per frontier the tour runs through, or from the
  // best goal and each leftover near it (combined).
  FrontierSelector::ViewpointDistances distances;
  if (selector_.wantsDistances())
    distances = [&](const std::vector<int>& nodes) { return detector_.viewpointDistances(result.frontiers, nodes); };
  result.selected = selector_.select(result.frontiers, robot, grid_.geometry.resolution, now, distances);
  return result;
}

}  // namespace explorer_frontiers
