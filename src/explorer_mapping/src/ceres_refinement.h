// Internal: the nonlinear refinement step of CorrelativeScanMatcher, on Ceres (its headers stay in
// one translation unit). No ROS here.
#pragma once

#include <utility>
#include <vector>

#include "explorer_core/types.h"

namespace explorer_mapping
{
namespace internal
{
/// A row-major grid of hit probabilities sampled at cell centres: cell (i, j) covers
/// [origin_x + i * res, origin_x + (i + 1) * res) x [origin_y + j * res, ...) [m].
struct SmoothGridView
{
  const float* data;
  int width, height;
  double origin_x, origin_y, resolution;
};

struct Refinement
{
  bool converged{false};
  explorer_core::Pose2D pose;  ///< refined sensor pose [m, rad], map frame
  double initial_cost{0.0}, final_cost{0.0};
  int iterations{0};
};

/**
 * Minimises sum_i (w / sqrt(N) (1 - M(T p_i)))^2 + (translation_weight |t - t0|)^2 +
 * (rotation_weight (yaw - yaw0))^2 over T = (x, y, yaw) from `start`, (t0, yaw0) = `prior` (the
 * prediction, as Cartographer's CeresScanMatcher2D's target translation), where M is the bicubic
 * (Catmull-Rom) interpolation of the grid and p_i the returns in the sensor frame (Hess et al. 2016,
 * as Cartographer's CeresScanMatcher2D). Levenberg-Marquardt, dense QR, automatic derivatives.
 */
Refinement refineOnSmoothGrid(const SmoothGridView& grid, const std::vector<std::pair<float, float>>& points,
                              const explorer_core::Pose2D& start, const explorer_core::Pose2D& prior,
                              double translation_weight, double rotation_weight,
                              int max_iterations);
}  // namespace internal
}  // namespace explorer_mapping
