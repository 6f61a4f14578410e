#include "explorer_core/inflation.h"

#include <opencv2/imgproc.hpp>

namespace explorer_core
{
cv::Mat obstacleMask(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, bool unknown_is_obstacle)
{
  const GridGeometry& g = grid.geometry;
  cv::Mat mask(g.height, g.width, CV_8U);
  const int8_t* src = grid.data.data();
  for (int r = 0; r < g.height; ++r)
  {
    uint8_t* dst = mask.ptr<uint8_t>(r);
    const int8_t* row = src + static_cast<std::size_t>(r) * g.width;
    for (int c = 0; c < g.width; ++c)
    {
      const int8_t v = row[c];
      const bool blocked = thresholds.isOccupied(v) || (unknown_is_obstacle && thresholds.isUnknown(v));
      dst[c] = blocked ? 255 : 0;
    }
  }
  return mask;
}

cv::Mat distanceField(const cv::Mat& obstacle_mask, double resolution)
{
  CV_Assert(obstacle_mask.type() == CV_8U);
  // distanceTransform measures the distance to the nearest zero pixel: make obstacles zero.
  cv::Mat free_pixels;
  cv::compare(obstacle_mask, 0, free_pixels, cv::CMP_EQ);
  cv::Mat dist;
  if (cv::countNonZero(free_pixels) == static_cast<int>(free_pixels.total()))
  {
    const double far = std::hypot(obstacle_mask.cols, obstacle_mask.rows) + 1.0;
    dist = cv::Mat(obstacle_mask.size(), CV_32F, cv::Scalar(far * resolution));
    return dist;
  }
  cv::distanceTransform(free_pixels, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  dist *= resolution;
  return dist;
}

cv::Mat inflateFromDistance(const cv::Mat& distance_field, double radius)
{
  cv::Mat inflated;
  // A small tolerance keeps cells at exactly `radius` inside despite float rounding.
  cv::compare(distance_field, static_cast<float>(radius + 1e-6), inflated, cv::CMP_LE);
  return inflated;
}

cv::Mat inflate(const cv::Mat& obstacle_mask, double radius, double resolution)
{
  return inflateFromDistance(distanceField(obstacle_mask, resolution), radius);
}

}  // namespace explorer_core
