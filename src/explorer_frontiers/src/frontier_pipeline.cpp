#include "explorer_frontiers/frontier_pipeline.h"

namespace explorer_frontiers
{
FrontierPipeline::FrontierPipeline(const FrontierParams& params)
  : params_(params), detector_(params), selector_(params)
{
}

bool FrontierPipeline::setMap(explorer_core::OccupancyGrid grid, std::string& error)
{
  grid_ = std::move(grid);
  has_map_ = detector_.detect(grid_, clusters_, error);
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
  detector_.computeGain(result.frontiers);
  result.selected = selector_.select(result.frontiers, robot, grid_.geometry.resolution, now);
  return result;
}

}  // namespace explorer_frontiers
