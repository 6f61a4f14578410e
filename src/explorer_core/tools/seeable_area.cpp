#include "seeable_area.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "explorer_core/inflation.h"

namespace explorer_core
{
namespace seeable
{
cv::Mat blockedMask(const OccupancyGrid& world) { return obstacleMask(world, OccupancyThresholds(), true); }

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

std::vector<Cell> blockPoses(const Component& component, int k)
{
  std::vector<Cell> poses;
  const int height = component.centres.rows, width = component.centres.cols;
  for (int by = 0; by < height; by += k)
    for (int bx = 0; bx < width; bx += k)
    {
      const double mx = bx + 0.5 * (k - 1), my = by + 0.5 * (k - 1);
      int best_x = -1, best_y = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int cy = by; cy < std::min(by + k, height); ++cy)
      {
        const uint8_t* row = component.centres.ptr<uint8_t>(cy);
        for (int cx = bx; cx < std::min(bx + k, width); ++cx)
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
      if (best_x >= 0)
        poses.push_back(Cell{best_x, best_y});
    }
  return poses;
}

std::vector<double> denseAngles(double range, double resolution)
{
  // Rays close enough that neighbours are < 0.7 cell apart at full range: every cell in range on
  // an open line of sight is crossed by some ray (and by many, from neighbouring poses).
  const int beams = std::max(360, static_cast<int>(std::ceil(2.0 * M_PI * range / (0.7 * resolution))));
  std::vector<double> angles(beams);
  for (int i = 0; i < beams; ++i)
    angles[i] = std::atan2(std::sin(2.0 * M_PI * i / beams), std::cos(2.0 * M_PI * i / beams));
  return angles;
}

std::vector<double> lidarAngles(int beams, double fov_deg)
{
  std::vector<double> angles(std::max(0, beams));
  const double fov = fov_deg * M_PI / 180.0;
  const bool full_circle = fov >= 2.0 * M_PI - 1e-9;
  const double inc = full_circle ? 2.0 * M_PI / beams : (beams > 1 ? fov / (beams - 1) : 0.0);
  const double first = full_circle ? -M_PI : -0.5 * fov;
  for (int i = 0; i < beams; ++i)
    angles[i] = first + i * inc;
  return angles;
}

cv::Mat seeableMask(const OccupancyGrid& world, const Component& component, const Params& params, int* poses)
{
  const GridGeometry& g = world.geometry;
  const cv::Mat blocked = blockedMask(world);
  cv::Mat seen = cv::Mat::zeros(g.height, g.width, CV_8U);
  const std::vector<double> angles = denseAngles(params.range, g.resolution);
  const int k = std::max(1, static_cast<int>(std::lround(params.pose_step / g.resolution)));
  const std::vector<Cell> sampled = blockPoses(component, k);
  for (const Cell& c : sampled)
    scanFree(g, blocked, g.cellCenterX(c.x), g.cellCenterY(c.y), 0.0, angles, params.range,
             [&](int cx, int cy) { seen.at<uint8_t>(cy, cx) = 255; });
  if (poses)
    *poses = static_cast<int>(sampled.size());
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

bool readPathCsv(const std::string& file, std::vector<PathPose>& path, std::string& error)
{
  std::ifstream f(file);
  if (!f)
  {
    error = "cannot open " + file;
    return false;
  }
  path.clear();
  std::string line;
  int n = 0;
  while (std::getline(f, line))
  {
    ++n;
    PathPose p;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &p.t, &p.x, &p.y, &p.yaw) == 4)
      path.push_back(p);
    else if (n > 1 && !line.empty())
    {
      error = file + ":" + std::to_string(n) + ": not sim_time_s,x,y,yaw: '" + line + "'";
      return false;
    }
  }
  return true;
}

PathCoverage pathCoverage(const OccupancyGrid& world, const cv::Mat& seeable_mask, const std::vector<PathPose>& path,
                          const std::vector<double>& angles, double range, double share, double max_step)
{
  const GridGeometry& g = world.geometry;
  const cv::Mat blocked = blockedMask(world);
  cv::Mat seen = cv::Mat::zeros(g.height, g.width, CV_8U);
  PathCoverage r;
  r.seeable = cv::countNonZero(seeable_mask);
  const double needed = share * static_cast<double>(r.seeable);
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const PathPose& p = path[i];
    if (i > 0)
    {
      const double step = std::hypot(p.x - path[i - 1].x, p.y - path[i - 1].y);
      if (step <= max_step)
        r.distance += step;
    }
    if (!g.containsWorld(p.x, p.y))
      continue;
    scanFree(g, blocked, p.x, p.y, p.yaw, angles, range, [&](int cx, int cy) {
      uint8_t& s = seen.at<uint8_t>(cy, cx);
      if (!s)
      {
        s = 255;
        r.seen += seeable_mask.at<uint8_t>(cy, cx) != 0;
      }
    });
    if (r.t_share < 0.0 && r.seeable > 0 && static_cast<double>(r.seen) >= needed)
    {
      r.t_share = p.t;
      r.distance_share = r.distance;
    }
  }
  return r;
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
