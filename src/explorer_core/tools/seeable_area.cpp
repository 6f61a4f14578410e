#include "seeable_area.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "explorer_core/inflation.h"
#include "explorer_core/ray_casting.h"

namespace explorer_core
{
namespace seeable
{
namespace
{
/// Blocked cells as the simulator sees them: occupied, or unknown (unknown_is_obstacle).
cv::Mat blockedMask(const OccupancyGrid& world) { return obstacleMask(world, OccupancyThresholds(), true); }
}  // namespace

bool reachableComponent(const OccupancyGrid& world, double x, double y, double robot_radius, Component& out,
                        std::string& error)
{
  const GridGeometry& g = world.geometry;
  const Cell start = g.worldToCell(x, y);
  if (!g.contains(start))
  {
    std::ostringstream s;
    s << "start (" << x << ", " << y << ") is outside the world (" << g.describe() << ")";
    error = s.str();
    return false;
  }
  // A one-cell solid ring round the grid: the robot's disc must stay inside the image, as the
  // simulator's clearance counts the border as solid.
  cv::Mat padded;
  cv::copyMakeBorder(blockedMask(world), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat clear = ~inflate(padded, robot_radius, g.resolution);
  clear = clear(cv::Rect(1, 1, g.width, g.height)).clone();
  if (!clear.at<uint8_t>(start.y, start.x))
  {
    std::ostringstream s;
    s << "start (" << x << ", " << y << ") has less than " << robot_radius << " m clearance (cell " << start.x << ", "
      << start.y << ")";
    error = s.str();
    return false;
  }
  cv::floodFill(clear, cv::Point(start.x, start.y), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 8);
  out.centres = clear == 128;
  out.cells = cv::countNonZero(out.centres);
  out.key = -1;
  for (int r = 0; r < g.height && out.key < 0; ++r)
  {
    const uint8_t* row = out.centres.ptr<uint8_t>(r);
    for (int c = 0; c < g.width; ++c)
      if (row[c])
      {
        out.key = static_cast<long>(g.index(c, r));
        break;
      }
  }
  return true;
}

long reachableFootprintCells(const OccupancyGrid& world, const Component& component, double robot_radius)
{
  const cv::Mat footprint = inflate(component.centres, robot_radius, world.geometry.resolution);
  return cv::countNonZero(footprint & ~blockedMask(world));
}

cv::Mat seeableMask(const OccupancyGrid& world, const Component& component, const Params& params, int* poses)
{
  const GridGeometry& g = world.geometry;
  const cv::Mat blocked = blockedMask(world);
  cv::Mat seen = cv::Mat::zeros(g.height, g.width, CV_8U);
  // Rays close enough that neighbours are < 0.7 cell apart at full range: every cell in range on
  // an open line of sight is crossed by some ray (and by many, from neighbouring poses).
  const int beams = std::max(360, static_cast<int>(std::ceil(2.0 * M_PI * params.range / (0.7 * g.resolution))));
  std::vector<double> cs(beams), sn(beams);
  for (int i = 0; i < beams; ++i)
  {
    cs[i] = std::cos(2.0 * M_PI * i / beams);
    sn[i] = std::sin(2.0 * M_PI * i / beams);
  }
  const int k = std::max(1, static_cast<int>(std::lround(params.pose_step / g.resolution)));
  int n = 0;
  for (int by = 0; by < g.height; by += k)
    for (int bx = 0; bx < g.width; bx += k)
    {
      // The reachable centre nearest the block's middle, if the block holds one.
      const double mx = bx + 0.5 * (k - 1), my = by + 0.5 * (k - 1);
      int best_x = -1, best_y = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int cy = by; cy < std::min(by + k, g.height); ++cy)
      {
        const uint8_t* row = component.centres.ptr<uint8_t>(cy);
        for (int cx = bx; cx < std::min(bx + k, g.width); ++cx)
        {
          const double d = (cx - mx) * (cx - mx) + (cy - my) * (cy - my);
          if (row[cx] && d < best_d)
          {
            best_d = d;
            best_x = cx;
            best_y = cy;
          }
        }
      }
      if (best_x < 0)
        continue;
      ++n;
      const double x = g.cellCenterX(best_x), y = g.cellCenterY(best_y);
      for (int i = 0; i < beams; ++i)
      {
        // explorer_core's exact traversal; every free cell it passes before the first blocked one
        // is seen (the blocked one is a wall, not free area).
        castRay(g, x, y, std::atan2(sn[i], cs[i]), params.range, [&](int cx, int cy) {
          if (blocked.at<uint8_t>(cy, cx))
            return true;
          seen.at<uint8_t>(cy, cx) = 255;
          return false;
        });
      }
    }
  if (poses)
    *poses = n;
  return seen;
}

Coverage coverage(const OccupancyGrid& world, const cv::Mat& seeable_mask, const OccupancyGrid& map)
{
  const OccupancyThresholds th;
  const GridGeometry& wg = world.geometry;
  const GridGeometry& mg = map.geometry;
  Coverage c;
  for (int cy = 0; cy < wg.height; ++cy)
  {
    const uint8_t* row = seeable_mask.ptr<uint8_t>(cy);
    for (int cx = 0; cx < wg.width; ++cx)
    {
      if (!row[cx])
        continue;
      ++c.seeable;
      const Cell m = mg.worldToCell(wg.cellCenterX(cx), wg.cellCenterY(cy));
      if (mg.contains(m))
      {
        const int8_t v = map.at(m.x, m.y);
        c.known += th.isFree(v) || th.isOccupied(v);
      }
    }
  }
  return c;
}

uint64_t fnv1a(const void* data, std::size_t size, uint64_t h)
{
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i)
  {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace seeable
}  // namespace explorer_core
