#include "ceres_refinement.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <cmath>
#include <memory>

namespace explorer_mapping
{
namespace internal
{
namespace
{
using Grid = ceres::Grid2D<float, 1>;
using Interpolator = ceres::BiCubicInterpolator<Grid>;

// One residual per return: how far the interpolated hit probability under it is from 1.
class OccupiedSpaceCost
{
public:
  OccupiedSpaceCost(const SmoothGridView& g, const Interpolator& interp, const std::vector<std::pair<float, float>>& pts)
    : g_(g), interp_(interp), pts_(pts), scale_(1.0 / std::sqrt(static_cast<double>(pts.size())))
  {
  }

  template <typename T>
  bool operator()(const T* const pose, T* residual) const
  {
    const T c = cos(pose[2]), s = sin(pose[2]);
    for (std::size_t i = 0; i < pts_.size(); ++i)
    {
      const double px = pts_[i].first, py = pts_[i].second;
      const T wx = pose[0] + c * px - s * py;
      const T wy = pose[1] + s * px + c * py;
      // Samples sit at cell centres: sample k is at origin + (k + 0.5) * res.
      const T col = (wx - g_.origin_x) / g_.resolution - 0.5;
      const T row = (wy - g_.origin_y) / g_.resolution - 0.5;
      T m;
      interp_.Evaluate(row, col, &m);
      residual[i] = scale_ * (1.0 - m);
    }
    return true;
  }

private:
  const SmoothGridView& g_;
  const Interpolator& interp_;
  const std::vector<std::pair<float, float>>& pts_;
  double scale_;
};

// Pulls the pose towards the prediction (odometry since the last match): along directions the scan
// does not fix (a corridor) it keeps the odometry, elsewhere the map outweighs it.
struct PriorCost
{
  double x0, y0, yaw0, wt, wr;
  template <typename T>
  bool operator()(const T* const pose, T* residual) const
  {
    residual[0] = wt * (pose[0] - x0);
    residual[1] = wt * (pose[1] - y0);
    T d = pose[2] - yaw0;
    residual[2] = wr * d;
    return true;
  }
};
}  // namespace

Refinement refineOnSmoothGrid(const SmoothGridView& g, const std::vector<std::pair<float, float>>& points,
                              const explorer_core::Pose2D& start, const explorer_core::Pose2D& prior,
                              double translation_weight, double rotation_weight,
                              int max_iterations)
{
  Refinement out;
  out.pose = start;
  if (points.empty() || g.width < 4 || g.height < 4)
    return out;
  const Grid grid(g.data, 0, g.height, 0, g.width);
  const Interpolator interp(grid);
  double pose[3] = {start.x, start.y, start.yaw};
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
                               new OccupiedSpaceCost(g, interp, points), static_cast<int>(points.size())),
                           nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(new PriorCost{
                               prior.x, prior.y, start.yaw + explorer_core::normalizeAngle(prior.yaw - start.yaw),
                               translation_weight, rotation_weight}),
                           nullptr, pose);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.converged = summary.IsSolutionUsable() && std::isfinite(pose[0]) && std::isfinite(pose[1]) &&
                  std::isfinite(pose[2]);
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  if (out.converged)
    out.pose = explorer_core::Pose2D{pose[0], pose[1], explorer_core::normalizeAngle(pose[2])};
  return out;
}

}  // namespace internal
}  // namespace explorer_mapping
