#include "explorer_core/inflation.h"

#include "explorer_core/bit_rows.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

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

CellDisc CellDisc::make(double radius, double resolution)
{
  CV_Assert(radius >= 0.0 && resolution > 0.0);
  CellDisc d;
  // Same tolerance as inflateFromDistance(): a centre at exactly `radius` is inside.
  const double r = radius + 1e-6;
  d.radius_cells = static_cast<int>(std::floor(r / resolution));
  d.half_width.resize(2 * d.radius_cells + 1);
  for (int dy = -d.radius_cells; dy <= d.radius_cells; ++dy)
  {
    const double ry = dy * resolution;
    int w = 0;
    while ((w + 1) * resolution * ((w + 1) * resolution) + ry * ry <= r * r)
      ++w;
    d.half_width[dy + d.radius_cells] = w;
  }
  return d;
}

cv::Mat CellDisc::kernel() const
{
  const int n = 2 * radius_cells + 1;
  cv::Mat k = cv::Mat::zeros(n, n, CV_8U);
  for (int dy = -radius_cells; dy <= radius_cells; ++dy)
  {
    const int w = half_width[dy + radius_cells];
    k.row(dy + radius_cells).colRange(radius_cells - w, radius_cells + w + 1).setTo(1);
  }
  return k;
}

bool nearObstacle(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, const CellDisc& disc, int cx,
                  int cy)
{
  const GridGeometry& g = grid.geometry;
  const int8_t occ = static_cast<int8_t>(thresholds.occupied_min);
  const int r = disc.radius_cells;
  for (int dy = -r; dy <= r; ++dy)
  {
    const int y = cy + dy;
    if (y < 0 || y >= g.height)
      continue;
    const int w = disc.half_width[dy + r];
    const int x0 = std::max(0, cx - w);
    const int x1 = std::min(g.width - 1, cx + w);
    const int8_t* row = grid.data.data() + static_cast<std::size_t>(y) * g.width;
    for (int x = x0; x <= x1; ++x)
      if (row[x] >= occ)
        return true;
  }
  return false;
}

void inflateRegion(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, const CellDisc& disc,
                   const cv::Rect& roi, cv::Mat& inflated)
{
  const GridGeometry& g = grid.geometry;
  CV_Assert(inflated.type() == CV_8U && inflated.rows == g.height && inflated.cols == g.width);
  const cv::Rect area = roi & cv::Rect(0, 0, g.width, g.height);
  if (area.empty())
    return;
  const int r = disc.radius_cells;
  // The region grown by the radius (clipped to the grid), packed 64 cells to a word: each row's
  // occupied bits dilated horizontally by 0..R cells; a disc is the union of its row spans, so an
  // output row is the OR over dy of row y + dy dilated by half_width[dy].
  const int x0 = std::max(0, area.x - r), x1 = std::min(g.width, area.x + area.width + r);
  const int y0 = std::max(0, area.y - r), y1 = std::min(g.height, area.y + area.height + r);
  const int words = packedWords(x1 - x0);
  const int rows = y1 - y0;
  std::vector<uint64_t> dil(static_cast<std::size_t>(rows) * (r + 1) * words);
  auto at = [&](int y, int w) { return dil.data() + (static_cast<std::size_t>(y - y0) * (r + 1) + w) * words; };
  for (int y = y0; y < y1; ++y)
  {
    packRow(grid.data.data() + static_cast<std::size_t>(y) * g.width + x0, x1 - x0, thresholds, nullptr, nullptr,
            at(y, 0));
    for (int w = 1; w <= r; ++w)
      dilateRowBits(at(y, w - 1), words, at(y, w));
  }
  std::vector<uint64_t> out(words);
  for (int y = area.y; y < area.y + area.height; ++y)
  {
    std::fill(out.begin(), out.end(), 0);
    for (int dy = -r; dy <= r; ++dy)
    {
      if (y + dy < y0 || y + dy >= y1)
        continue;
      const uint64_t* src = at(y + dy, disc.half_width[dy + r]);
      for (int k = 0; k < words; ++k)
        out[k] |= src[k];
    }
    uint8_t* dst = inflated.ptr<uint8_t>(y);
    for (int x = area.x; x < area.x + area.width; ++x)
    {
      const int b = x - x0;
      dst[x] = (out[b >> 6] >> (b & 63)) & 1u ? 255 : 0;
    }
  }
}

}  // namespace explorer_core
