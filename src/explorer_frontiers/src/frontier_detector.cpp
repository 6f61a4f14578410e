#include "explorer_frontiers/frontier_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "explorer_core/ray_casting.h"

namespace explorer_frontiers
{
using explorer_core::Cell;
using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;

const char* toString(ReachStatus s)
{
  switch (s)
  {
    case ReachStatus::kOk:
      return "ok";
    case ReachStatus::kNoMap:
      return "no map";
    case ReachStatus::kPoseNotFinite:
      return "robot pose is not finite";
    case ReachStatus::kPoseOutsideMap:
      return "robot pose is outside the map";
    case ReachStatus::kPoseInObstacle:
      return "robot pose is inside an obstacle";
  }
  return "?";
}

FrontierDetector::FrontierDetector(const FrontierParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("frontiers: " + why);
  thresholds_ = params_.thresholds();
}

namespace
{
/// Per-row classification flags (1/0), written so that the compiler vectorises the loops: a value
/// is free when (uint8)v <= free_max (negative values wrap above 127) and occupied when v >= occ.
inline void unknownRow(const int8_t* row, int width, int free_max, int occ, uint8_t* out)
{
  const uint8_t fm = static_cast<uint8_t>(free_max);
  const int8_t om = static_cast<int8_t>(occ);
  for (int c = 0; c < width; ++c)
  {
    const uint8_t free = static_cast<uint8_t>(row[c]) <= fm;
    const uint8_t occupied = row[c] >= om;
    out[c] = static_cast<uint8_t>(1 ^ (free | occupied));
  }
}

/// out[c] = in[c-1] | in[c] | in[c+1] on a row padded with one zero on each side.
inline void dilateRow3(const uint8_t* padded, int width, uint8_t* out)
{
  for (int c = 0; c < width; ++c)
    out[c] = padded[c] | padded[c + 1] | padded[c + 2];
}
}  // namespace

void FrontierDetector::findFrontierCells()
{
  const GridGeometry& g = grid_->geometry;
  const int w = g.width;
  const int h = g.height;
  frontier_cells_.clear();
  // Rolling unknown rows (r-1, r, r+1), padded by one zero cell at each end, and for the
  // 8-neighbourhood their horizontal 3-dilation: the separable form of the 3x3 kernel.
  std::vector<uint8_t> unk(3 * (w + 2), 0), hor(3 * w, 0), mark(w + 8, 0);
  auto unk_row = [&](int r) { return unk.data() + ((r + 3) % 3) * (w + 2); };
  auto hor_row = [&](int r) { return hor.data() + ((r + 3) % 3) * w; };
  auto load = [&](int r) {
    uint8_t* u = unk_row(r);
    if (r < 0 || r >= h)
      std::fill(u, u + w + 2, 0);
    else
      unknownRow(grid_->data.data() + static_cast<std::size_t>(r) * w, w, params_.free_max, params_.occupied_min,
                 u + 1);
    if (params_.neighbourhood == 8)
      dilateRow3(u, w, hor_row(r));
  };
  load(-1);
  load(0);
  const uint8_t fm = static_cast<uint8_t>(params_.free_max);
  for (int r = 0; r < h; ++r)
  {
    load(r + 1);
    const int8_t* row = grid_->data.data() + static_cast<std::size_t>(r) * w;
    uint8_t* m = mark.data();
    if (params_.neighbourhood == 8)
    {
      const uint8_t* a = hor_row(r - 1);
      const uint8_t* b = hor_row(r);
      const uint8_t* c = hor_row(r + 1);
      for (int x = 0; x < w; ++x)
        m[x] = static_cast<uint8_t>((static_cast<uint8_t>(row[x]) <= fm) & (a[x] | b[x] | c[x]));
    }
    else
    {
      const uint8_t* a = unk_row(r - 1) + 1;
      const uint8_t* b = unk_row(r) + 1;
      const uint8_t* c = unk_row(r + 1) + 1;
      for (int x = 0; x < w; ++x)
        m[x] = static_cast<uint8_t>((static_cast<uint8_t>(row[x]) <= fm) & (a[x] | c[x] | b[x - 1] | b[x + 1]));
    }
    // Candidates are rare: skip eight cells at a time, and test only candidates against the
    // dilated obstacles (a disc of row spans around the cell).
    for (int x = 0; x < w; x += 8)
    {
      uint64_t word;
      std::memcpy(&word, m + x, 8);  // mark has 8 spare zero bytes past the row
      if (word == 0)
        continue;
      for (int k = x; k < std::min(w, x + 8); ++k)
        if (m[k] && !explorer_core::nearObstacle(*grid_, thresholds_, disc_, k, r))
          frontier_cells_.push_back(static_cast<uint32_t>(static_cast<std::size_t>(r) * w + k));
    }
  }
}

namespace
{
struct UnionFind
{
  std::vector<uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a)
  {
    while (parent[a] != a)
    {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  void unite(uint32_t a, uint32_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent[std::max(a, b)] = std::min(a, b);
  }
};
}  // namespace

void FrontierDetector::cluster(std::vector<Frontier>& frontiers) const
{
  const GridGeometry& g = grid_->geometry;
  const std::size_t n = frontier_cells_.size();
  const std::size_t w = static_cast<std::size_t>(g.width);
  // Run-based labelling on the row-major list: each cell meets its left neighbour (previous entry)
  // and the cells of the previous row within one column (a pointer that only moves forward).
  UnionFind uf(n);
  std::size_t prev_begin = 0, prev_end = 0, cur_begin = 0;
  std::size_t cur_row = n ? frontier_cells_[0] / w : 0;
  std::size_t p = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t row = frontier_cells_[i] / w;
    const std::size_t col = frontier_cells_[i] % w;
    if (row != cur_row)
    {
      const bool adjacent = row == cur_row + 1;
      prev_begin = adjacent ? cur_begin : i;
      prev_end = adjacent ? i : i;
      cur_begin = i;
      cur_row = row;
      p = prev_begin;
    }
    if (i > cur_begin && frontier_cells_[i - 1] + 1 == frontier_cells_[i])
      uf.unite(static_cast<uint32_t>(i - 1), static_cast<uint32_t>(i));
    while (p < prev_end && frontier_cells_[p] % w + 1 < col)
      ++p;
    for (std::size_t q = p; q < prev_end && frontier_cells_[q] % w <= col + 1; ++q)
      uf.unite(static_cast<uint32_t>(q), static_cast<uint32_t>(i));
  }
  // Gather the cells of each component (roots are the smallest member, so order is stable).
  std::vector<uint32_t> comp_of(n), count;
  std::vector<uint32_t> root_id(n, 0xffffffffu);
  for (std::size_t i = 0; i < n; ++i)
  {
    const uint32_t r = uf.find(static_cast<uint32_t>(i));
    if (root_id[r] == 0xffffffffu)
    {
      root_id[r] = static_cast<uint32_t>(count.size());
      count.push_back(0);
    }
    comp_of[i] = root_id[r];
    ++count[comp_of[i]];
  }
  std::vector<std::vector<Cell>> comps(count.size());
  for (std::size_t k = 0; k < count.size(); ++k)
    comps[k].reserve(count[k]);
  for (std::size_t i = 0; i < n; ++i)
    comps[comp_of[i]].push_back(g.cellOf(frontier_cells_[i]));

  const double min_cells = params_.min_frontier_length / g.resolution;
  for (auto& cells : comps)
    if (static_cast<double>(cells.size()) >= min_cells - 1e-9)
      splitAndEmit(cells, frontiers);
}

namespace
{
/// Mean and principal axis (unit vector) of a set of cells.
void principalAxis(const std::vector<Cell>& cells, double& mx, double& my, double& ax, double& ay)
{
  mx = my = 0.0;
  for (const Cell& c : cells)
  {
    mx += c.x;
    my += c.y;
  }
  mx /= cells.size();
  my /= cells.size();
  double sxx = 0, syy = 0, sxy = 0;
  for (const Cell& c : cells)
  {
    const double dx = c.x - mx, dy = c.y - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  // Orientation of the major axis of the 2x2 covariance.
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  ax = std::cos(theta);
  ay = std::sin(theta);
}
}  // namespace

void FrontierDetector::splitAndEmit(std::vector<Cell>& cells, std::vector<Frontier>& out) const
{
  const GridGeometry& g = grid_->geometry;
  Cell lo{cells[0].x, cells[0].y}, hi = lo;
  for (const Cell& c : cells)
  {
    lo.x = std::min(lo.x, c.x);
    lo.y = std::min(lo.y, c.y);
    hi.x = std::max(hi.x, c.x);
    hi.y = std::max(hi.y, c.y);
  }
  double mx, my, ax, ay;
  principalAxis(cells, mx, my, ax, ay);
  auto along = [&](const Cell& c) { return (c.x - mx) * ax + (c.y - my) * ay; };
  const std::size_t mid = cells.size() / 2;
  std::nth_element(cells.begin(), cells.begin() + mid, cells.end(),
                   [&](const Cell& a, const Cell& b) { return along(a) < along(b); });
  const double diagonal = std::hypot(hi.x - lo.x + 1, hi.y - lo.y + 1) * g.resolution;
  if (diagonal > params_.max_frontier_extent && cells.size() >= 2)
  {
    // Bisect at the median along the principal axis; nth_element already partitioned the cells.
    std::vector<Cell> second(cells.begin() + mid, cells.end());
    cells.resize(mid);
    splitAndEmit(cells, out);
    splitAndEmit(second, out);
    return;
  }
  Frontier f;
  f.id = static_cast<uint32_t>(out.size());
  f.bbox_min = lo;
  f.bbox_max = hi;
  f.centroid_x = g.origin_x + (mx + 0.5) * g.resolution;
  f.centroid_y = g.origin_y + (my + 0.5) * g.resolution;
  f.median_cell = cells[mid];
  f.cells = std::move(cells);
  f.viewpoint_cell = f.median_cell;
  f.viewpoint = {g.cellCenterX(f.median_cell.x), g.cellCenterY(f.median_cell.y), 0.0};
  f.viewpoint.yaw = frontierNormalYaw(f);
  out.push_back(std::move(f));
}

double FrontierDetector::frontierNormalYaw(const Frontier& f) const
{
  // Sum of the offsets towards unknown neighbours of the cluster's cells: the mean normal of the
  // frontier, pointing into the unknown.
  const GridGeometry& g = grid_->geometry;
  double nx = 0.0, ny = 0.0;
  for (const Cell& c : f.cells)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy) && g.contains(c.x + dx, c.y + dy) && thresholds_.isUnknown(grid_->at(c.x + dx, c.y + dy)))
        {
          const double inv = 1.0 / std::hypot(dx, dy);
          nx += dx * inv;
          ny += dy * inv;
        }
  if (std::hypot(nx, ny) < 1e-9)
    return 0.0;
  return std::atan2(ny, nx);
}

bool FrontierDetector::detect(const OccupancyGrid& grid, std::vector<Frontier>& frontiers, std::string& error)
{
  frontiers.clear();
  frontier_cells_.clear();
  grid_ = nullptr;
  reach_valid_ = false;
  if (!grid.valid(&error))
  {
    error = "frontiers: " + error;
    return false;
  }
  const GridGeometry& g = grid.geometry;
  if (g.width > 65535 || g.height > 65535 || g.size() >= 0xffffffffu)
  {
    error = "frontiers: grid " + g.describe() + " is too large (at most 65535 cells a side, 2^32 cells)";
    return false;
  }
  grid_ = &grid;
  if (disc_.half_width.empty() || std::abs(disc_resolution_ - g.resolution) > 1e-12)
  {
    disc_ = explorer_core::CellDisc::make(params_.inflationRadius(), g.resolution);
    disc_resolution_ = g.resolution;
  }
  // Per-map caches for the lazy dilation and the wavefront.
  tiles_x_ = (g.width + (1 << kTileShift) - 1) >> kTileShift;
  tiles_y_ = (g.height + (1 << kTileShift) - 1) >> kTileShift;
  tile_state_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y_, 0);
  if (clear_.rows != g.height || clear_.cols != g.width)
    clear_.create(g.height, g.width, CV_8U);
  if (dist_.size() != g.size())
  {
    dist_.assign(g.size(), kUnreached);
    reached_.clear();
  }
  else
    resetWavefront();

  findFrontierCells();
  cluster(frontiers);
  return true;
}

void FrontierDetector::ensureTile(int tx, int ty)
{
  uint8_t& state = tile_state_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
  if (state)
    return;
  state = 1;
  const GridGeometry& g = grid_->geometry;
  const int t = 1 << kTileShift;
  const cv::Rect roi = cv::Rect(tx * t, ty * t, t, t) & cv::Rect(0, 0, g.width, g.height);
  explorer_core::inflateRegion(*grid_, thresholds_, disc_, roi, clear_);
  const uint8_t fm = static_cast<uint8_t>(params_.free_max);
  for (int y = roi.y; y < roi.y + roi.height; ++y)
  {
    uint8_t* c = clear_.ptr<uint8_t>(y);
    const int8_t* v = grid_->data.data() + static_cast<std::size_t>(y) * g.width;
    const bool border_row = y == 0 || y == g.height - 1;
    for (int x = roi.x; x < roi.x + roi.width; ++x)
    {
      const bool free = static_cast<uint8_t>(v[x]) <= fm;
      c[x] = !free || border_row || x == 0 || x == g.width - 1 ? 0 : (c[x] ? 2 : 1);
    }
  }
}

bool FrontierDetector::isClear(const Cell& c)
{
  if (!grid_ || !grid_->geometry.contains(c))
    return false;
  ensureTile(c.x >> kTileShift, c.y >> kTileShift);
  return clear_.at<uint8_t>(c.y, c.x) == 1;
}

void FrontierDetector::resetWavefront()
{
  for (uint32_t i : reached_)
    dist_[i] = kUnreached;
  reached_.clear();
}

void FrontierDetector::wavefront(std::size_t start)
{
  const GridGeometry& g = grid_->geometry;
  const int w = g.width;
  const int mask = (1 << kTileShift) - 1;
  const std::ptrdiff_t off[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  const uint32_t step[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
  // Dial's bucket queue: edge costs are at most kDiagonal, so kDiagonal + 1 buckets in a ring hold
  // every pending distance.
  constexpr std::size_t kBuckets = kDiagonal + 1;
  std::array<std::vector<uint32_t>, kBuckets> bucket;
  uint8_t* clear = clear_.ptr<uint8_t>(0);
  dist_[start] = 0;
  reached_.push_back(static_cast<uint32_t>(start));
  bucket[0].push_back(static_cast<uint32_t>(start));
  std::size_t pending = 1;
  for (uint32_t d = 0; pending > 0; ++d)
  {
    auto& b = bucket[d % kBuckets];
    for (std::size_t k = 0; k < b.size(); ++k)
    {
      const uint32_t u = b[k];
      if (dist_[u] != d)
        continue;  // a shorter path reached it after it was queued
      const int ux = static_cast<int>(u % static_cast<uint32_t>(w));
      const int uy = static_cast<int>(u / static_cast<uint32_t>(w));
      // Neighbours may lie in an adjacent tile only when u is on its tile's edge.
      const int lx = ux & mask, ly = uy & mask;
      if (lx == 0 || lx == mask || ly == 0 || ly == mask)
      {
        const int tx = ux >> kTileShift, ty = uy >> kTileShift;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = ((ux + dx) >> kTileShift), ny = ((uy + dy) >> kTileShift);
            if ((nx != tx || ny != ty) && ux + dx >= 0 && uy + dy >= 0 && nx < tiles_x_ && ny < tiles_y_)
              ensureTile(nx, ny);
          }
      }
      const uint8_t from = clear[u];
      for (int j = 0; j < 8; ++j)
      {
        const std::size_t v = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(u) + off[j]);
        const uint8_t c = clear[v];
        // Clear cells always; dilated free cells only on the way out of a dilated start.
        if (c == 0 || (c == 2 && from != 2))
          continue;
        const uint32_t nd = d + step[j];
        if (nd < dist_[v])
        {
          if (dist_[v] == kUnreached)
            reached_.push_back(static_cast<uint32_t>(v));
          dist_[v] = nd;
          bucket[nd % kBuckets].push_back(static_cast<uint32_t>(v));
          ++pending;
        }
      }
    }
    pending -= b.size();
    b.clear();
  }
}

ReachStatus FrontierDetector::computeReachability(const explorer_core::Pose2D& robot, std::vector<Frontier>& frontiers,
                                                  std::string& error)
{
  for (Frontier& f : frontiers)
  {
    f.reachable = false;
    f.path_distance = -1.0;
  }
  reach_valid_ = false;
  if (!grid_)
  {
    error = "frontiers: no valid map yet";
    return ReachStatus::kNoMap;
  }
  resetWavefront();
  const GridGeometry& g = grid_->geometry;
  std::ostringstream s;
  if (!explorer_core::isFinite(robot))
  {
    s << "frontiers: robot pose (" << robot.x << ", " << robot.y << ", " << robot.yaw << ") is not finite";
    error = s.str();
    return ReachStatus::kPoseNotFinite;
  }
  const Cell rc = g.worldToCell(robot.x, robot.y);
  if (!g.containsWorld(robot.x, robot.y))
  {
    s << "frontiers: robot (" << robot.x << ", " << robot.y << ") is outside the map (" << g.describe() << ")";
    error = s.str();
    return ReachStatus::kPoseOutsideMap;
  }
  // The robot's own cell may be unknown (a fresh map) or marked by noise: start from the nearest
  // free cell under the footprint instead.
  Cell start{-1, -1};
  const int r = std::max(1, static_cast<int>(std::ceil(params_.robot_radius / g.resolution)));
  double best = 1e300;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
    {
      const Cell c{rc.x + dx, rc.y + dy};
      if (dx * dx + dy * dy > r * r || !g.contains(c))
        continue;
      ensureTile(c.x >> kTileShift, c.y >> kTileShift);
      const uint8_t v = clear_.at<uint8_t>(c.y, c.x);
      // Prefer clear cells, then dilated ones, then distance.
      const double score = (v == 1 ? 0.0 : 1e6) + dx * dx + dy * dy;
      if (v != 0 && score < best)
      {
        best = score;
        start = c;
      }
    }
  if (start.x < 0)
  {
    s << "frontiers: robot (" << robot.x << ", " << robot.y << ") in cell (" << rc.x << ", " << rc.y
      << ") has no free cell within its radius " << params_.robot_radius << " m";
    error = s.str();
    return ReachStatus::kPoseInObstacle;
  }
  wavefront(g.index(start));
  reach_valid_ = true;
  for (Frontier& f : frontiers)
    placeViewpoint(f);
  error.clear();
  return ReachStatus::kOk;
}

void FrontierDetector::placeViewpoint(Frontier& f)
{
  const GridGeometry& g = grid_->geometry;
  Cell best = f.median_cell;
  if (dist_[g.index(best)] == kUnreached || clear_.at<uint8_t>(best.y, best.x) != 1)
  {
    // Nearest reachable clear cell to the median cell (Euclidean), within the search radius.
    const int r = static_cast<int>(std::ceil(params_.viewpoint_search_radius / g.resolution));
    // The wavefront dilates every tile it enters: no dilated tile near the cluster, no reached cell.
    bool any_tile = false;
    const int tx0 = std::max(0, f.median_cell.x - r) >> kTileShift, tx1 = std::min(g.width - 1, f.median_cell.x + r) >> kTileShift;
    const int ty0 = std::max(0, f.median_cell.y - r) >> kTileShift, ty1 = std::min(g.height - 1, f.median_cell.y + r) >> kTileShift;
    for (int ty = ty0; ty <= ty1 && !any_tile; ++ty)
      for (int tx = tx0; tx <= tx1 && !any_tile; ++tx)
        any_tile = tile_state_[static_cast<std::size_t>(ty) * tiles_x_ + tx] != 0;
    if (!any_tile)
      return;
    long best_d2 = -1;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
      {
        const Cell c{f.median_cell.x + dx, f.median_cell.y + dy};
        const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
        if (d2 > static_cast<long>(r) * r || !g.contains(c) || (best_d2 >= 0 && d2 >= best_d2))
          continue;
        if (dist_[g.index(c)] != kUnreached && clear_.at<uint8_t>(c.y, c.x) == 1)
        {
          best_d2 = d2;
          best = c;
        }
      }
    if (best_d2 < 0)
      return;  // unreachable
  }
  f.reachable = true;
  f.viewpoint_cell = best;
  f.path_distance = dist_[g.index(best)] * (g.resolution / kStraight);
  f.viewpoint.x = g.cellCenterX(best.x);
  f.viewpoint.y = g.cellCenterY(best.y);
  // Face the frontier: along its normal when standing on it, else towards its median cell.
  if (best == f.median_cell)
    f.viewpoint.yaw = frontierNormalYaw(f);
  else
    f.viewpoint.yaw = std::atan2(f.median_cell.y - best.y, f.median_cell.x - best.x);
}

double FrontierDetector::pathDistance(const Cell& c) const
{
  if (!reach_valid_ || !grid_ || !grid_->geometry.contains(c))
    return -1.0;
  const uint32_t d = dist_[grid_->geometry.index(c)];
  return d == kUnreached ? -1.0 : d * (grid_->geometry.resolution / kStraight);
}

void FrontierDetector::computeGain(std::vector<Frontier>& frontiers)
{
  if (!grid_)
    return;
  const GridGeometry& g = grid_->geometry;
  // Distinct unknown cells: stamp a window of the sensor's reach around each viewpoint.
  const int r = static_cast<int>(std::ceil(params_.sensor_range / g.resolution)) + 1;
  const int side = 2 * r + 1;
  gain_stamp_.assign(static_cast<std::size_t>(side) * side, 0);
  gain_generation_ = 0;
  for (Frontier& f : frontiers)
  {
    f.information_gain = 0.0;
    if (!f.reachable)
      continue;
    const uint32_t gen = ++gain_generation_;
    const Cell o = f.viewpoint_cell;
    std::size_t count = 0;
    for (int k = 0; k < params_.gain_rays; ++k)
    {
      const double angle = 2.0 * M_PI * k / params_.gain_rays;
      explorer_core::castRay(g, f.viewpoint.x, f.viewpoint.y, angle, params_.sensor_range, [&](int cx, int cy) {
        const int8_t v = grid_->at(cx, cy);
        if (thresholds_.isOccupied(v))
          return true;
        if (thresholds_.isUnknown(v))
        {
          const int wx = cx - o.x + r, wy = cy - o.y + r;
          if (wx >= 0 && wy >= 0 && wx < side && wy < side)
          {
            uint32_t& stamp = gain_stamp_[static_cast<std::size_t>(wy) * side + wx];
            if (stamp != gen)
            {
              stamp = gen;
              ++count;
            }
          }
        }
        return false;
      });
    }
    f.information_gain = static_cast<double>(count);
  }
}

}  // namespace explorer_frontiers
