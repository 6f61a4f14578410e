#include "explorer_frontiers/frontier_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <utility>
#include <sstream>
#include <stdexcept>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "explorer_core/bit_rows.h"
#include "explorer_core/ray_casting.h"

namespace explorer_frontiers
{
namespace detail
{
void* allocateHuge(std::size_t bytes)
{
  constexpr std::size_t kHuge = 2u << 20;
  const std::size_t size = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, std::max(size, kHuge));
  if (!p)
    throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, size, MADV_HUGEPAGE);  // a hint; failure only costs speed
#endif
  return p;
}
}  // namespace detail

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

void FrontierDetector::findFrontierCells()
{
  const GridGeometry& g = grid_->geometry;
  const int w = g.width;
  const int h = g.height;
  const int words = explorer_core::packedWords(w);
  frontier_cells_.clear();
  // One read of the grid: each row is packed (64 cells to a word) into free, unknown and occupied
  // bits. Occupied rows feed the disc dilation (explorer_core::InflatedRowStream), which needs R
  // rows of look-ahead, so row y is examined once row y + L (L = max(1, R)) is packed; free and
  // unknown rows wait in a ring of L + 2. For the 8-neighbourhood the unknown rows are also
  // dilated by one cell horizontally (the 3x3 kernel is separable).
  explorer_core::InflatedRowStream inflated(*grid_, thresholds_, disc_);
  const int lag = std::max(1, inflated.radius());
  const int ring_rows = lag + 2;
  std::vector<uint64_t> fre(ring_rows * words), unk(ring_rows * words), unk_h(ring_rows * words), occ(words);
  const std::vector<uint64_t> zero(words, 0);
  auto ring = [&](const std::vector<uint64_t>& v, int r) -> const uint64_t* {
    return r < 0 || r >= h ? zero.data() : v.data() + (r % ring_rows) * words;
  };
  const bool eight = params_.neighbourhood == 8;
  for (int r = 0; r < h + lag; ++r)
  {
    if (r < h)
    {
      const std::size_t slot = static_cast<std::size_t>(r % ring_rows) * words;
      explorer_core::packRow(grid_->data.data() + static_cast<std::size_t>(r) * w, w, thresholds_, &fre[slot],
                             &unk[slot], occ.data());
      explorer_core::dilateRowBits(&unk[slot], words, &unk_h[slot]);
      if (r <= h - 1)
        inflated.push(occ.data());
    }
    const int y = r - lag;
    if (y < 0)
      continue;
    const uint64_t* free_bits = ring(fre, y);
    const uint64_t* above = eight ? ring(unk_h, y + 1) : ring(unk, y + 1);
    const uint64_t* below = eight ? ring(unk_h, y - 1) : ring(unk, y - 1);
    const uint64_t* same = ring(unk_h, y);
    const uint64_t* blocked = nullptr;
    for (int k = 0; k < words; ++k)
    {
      // Free cells next to unknown ones; the dilated obstacles are only computed for rows that
      // have some.
      uint64_t cand = free_bits[k] & (above[k] | below[k] | same[k]);
      if (!cand)
        continue;
      if (!blocked)
        blocked = inflated.inflated(y);
      cand &= ~blocked[k];
      while (cand)
      {
        const int b = __builtin_ctzll(cand);
        cand &= cand - 1;
        frontier_cells_.push_back(Cell{k * 64 + b, y});
      }
    }
  }
}

namespace
{
/// Disjoint sets with path halving; the smaller index becomes the root, so each component's root
/// is its first cell in row-major order and components come out in a stable order.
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
  const std::vector<Cell>& fc = frontier_cells_;
  // Labelling on the row-major list: each cell meets its left neighbour (the previous entry) and
  // the cells of the previous row within one column (a pointer that only moves forward).
  UnionFind uf(n);
  std::size_t prev_begin = 0, prev_end = 0, cur_begin = 0, p = 0;
  int cur_row = n ? fc[0].y : 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Cell c = fc[i];
    if (c.y != cur_row)
    {
      const bool adjacent = c.y == cur_row + 1;
      prev_begin = adjacent ? cur_begin : i;
      prev_end = i;
      cur_begin = i;
      cur_row = c.y;
      p = prev_begin;
    }
    if (i > cur_begin && fc[i - 1].x + 1 == c.x)
      uf.unite(static_cast<uint32_t>(i - 1), static_cast<uint32_t>(i));
    while (p < prev_end && fc[p].x + 1 < c.x)
      ++p;
    for (std::size_t q = p; q < prev_end && fc[q].x <= c.x + 1; ++q)
      uf.unite(static_cast<uint32_t>(q), static_cast<uint32_t>(i));
  }
  // Gather the cells of each component (roots are the smallest member, so order is stable).
  std::vector<uint32_t> comp_of(n), count;
  for (std::size_t i = 0; i < n; ++i)
  {
    const uint32_t r = uf.find(static_cast<uint32_t>(i));
    if (r == i)
    {
      comp_of[i] = static_cast<uint32_t>(count.size());
      count.push_back(0);
    }
    else
      comp_of[i] = comp_of[r];
    ++count[comp_of[i]];
  }
  std::vector<std::vector<Cell>> comps(count.size());
  for (std::size_t k = 0; k < count.size(); ++k)
    comps[k].reserve(count[k]);
  for (std::size_t i = 0; i < n; ++i)
    comps[comp_of[i]].push_back(fc[i]);

  // The size threshold is a length: cells x resolution, independent of the map's resolution.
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
  // Orientation of the major axis of the 2x2 covariance [sxx sxy; sxy syy]:
  // tan(2 theta) = 2 sxy / (sxx - syy).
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
  auto along = [&](const Cell& c) { return static_cast<float>((c.x - mx) * ax + (c.y - my) * ay); };
  const double diagonal = std::hypot(hi.x - lo.x + 1, hi.y - lo.y + 1) * g.resolution;
  if (diagonal > params_.max_frontier_extent && cells.size() >= 2)
  {
    // Cut into k pieces of equal length along the principal axis (one pass); a piece that still
    // does not fit (a curved frontier) is cut again.
    float amin = along(cells[0]), amax = amin;
    for (const Cell& c : cells)
    {
      amin = std::min(amin, along(c));
      amax = std::max(amax, along(c));
    }
    const int k = std::max(2, static_cast<int>(std::ceil(diagonal / params_.max_frontier_extent)));
    const float scale = k / std::max(amax - amin, 1e-3f);
    std::vector<std::vector<Cell>> pieces(k);
    for (const Cell& c : cells)
      pieces[std::min(k - 1, static_cast<int>((along(c) - amin) * scale))].push_back(c);
    for (auto& piece : pieces)
      if (!piece.empty())
      {
        if (piece.size() == cells.size())  // degenerate projection: halve by count instead
        {
          std::vector<Cell> second(piece.begin() + piece.size() / 2, piece.end());
          piece.resize(piece.size() / 2);
          splitAndEmit(piece, out);
          splitAndEmit(second, out);
          return;
        }
        splitAndEmit(piece, out);
      }
    return;
  }
  // The median cell along the principal axis.
  std::vector<std::pair<float, uint32_t>> key(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    key[i] = {along(cells[i]), static_cast<uint32_t>(i)};
  const std::size_t mid = cells.size() / 2;
  std::nth_element(key.begin(), key.begin() + mid, key.end());
  Frontier f;
  f.id = static_cast<uint32_t>(out.size());
  f.bbox_min = lo;
  f.bbox_max = hi;
  f.centroid_x = g.origin_x + (mx + 0.5) * g.resolution;
  f.centroid_y = g.origin_y + (my + 0.5) * g.resolution;
  f.median_cell = cells[key[mid].second];
  f.cells = std::move(cells);
  f.viewpoint_cell = f.median_cell;
  f.viewpoint = {g.cellCenterX(f.median_cell.x), g.cellCenterY(f.median_cell.y), 0.0};
  f.viewpoint.yaw = frontierNormalYaw(f);
  out.push_back(std::move(f));
}

double FrontierDetector::frontierNormalYaw(const Frontier& f) const
{
  // Sum of the unit offsets towards unknown neighbours of the cluster's cells: the mean normal of
  // the frontier, pointing into the unknown.
  const GridGeometry& g = grid_->geometry;
  const uint8_t fm = static_cast<uint8_t>(params_.free_max);
  const int8_t om = static_cast<int8_t>(params_.occupied_min);
  constexpr double kD = 0.70710678118654752;
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const double kUx[8] = {1, -1, 0, 0, kD, kD, -kD, -kD};
  static const double kUy[8] = {0, 0, 1, -1, kD, -kD, kD, -kD};
  double nx = 0.0, ny = 0.0;
  for (const Cell& c : f.cells)
  {
    const bool interior = c.x > 0 && c.y > 0 && c.x + 1 < g.width && c.y + 1 < g.height;
    for (int j = 0; j < 8; ++j)
    {
      const int x = c.x + kDx[j], y = c.y + kDy[j];
      if (!interior && !g.contains(x, y))
        continue;
      const int8_t v = grid_->data[static_cast<std::size_t>(y) * g.width + x];
      if (static_cast<uint8_t>(v) > fm && v < om)
      {
        nx += kUx[j];
        ny += kUy[j];
      }
    }
  }
  if (std::hypot(nx, ny) < 1e-9)
    return 0.0;
  return std::atan2(ny, nx);
}

bool FrontierDetector::detect(const OccupancyGrid& grid, std::vector<Frontier>& frontiers, std::string& error)
{
  frontiers.clear();
  frontier_cells_.clear();
  reach_valid_ = false;
  grid_ = nullptr;
  if (!grid.valid(&error))
  {
    error = "frontiers: " + error;
    return false;
  }
  const GridGeometry& g = grid.geometry;
  // Cell indices are stored as uint32 in the wavefront and bucket queues.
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
  // Forget the previous map's dilated tiles and distances: only the tiles it touched, when the
  // grid keeps its size; otherwise everything.
  const int t = 1 << kTileShift;
  if (cache_width_ == g.width && cache_height_ == g.height)
  {
    for (int ty = 0; ty < tiles_y_; ++ty)
      for (int tx = 0; tx < tiles_x_; ++tx)
        if (tile_state_[static_cast<std::size_t>(ty) * tiles_x_ + tx])
          for (int y = ty * t; y < std::min(g.height, (ty + 1) * t); ++y)
          {
            uint32_t* row = dist_.data() + static_cast<std::size_t>(y) * g.width;
            std::fill(row + tx * t, row + std::min(g.width, (tx + 1) * t), kNotDilated);
          }
  }
  else
  {
    dist_.assign(g.size(), kNotDilated);
    clear_.create(g.height, g.width, CV_8U);
    cache_width_ = g.width;
    cache_height_ = g.height;
  }
  reached_.clear();
  tiles_x_ = (g.width + t - 1) >> kTileShift;
  tiles_y_ = (g.height + t - 1) >> kTileShift;
  tile_state_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y_, 0);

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
  // Turn the dilation (255 / 0) into the three traversal classes, and seed the wavefront state.
  // Border cells are blocked so that the wavefront never needs bounds checks on its neighbours.
  const uint8_t fm = static_cast<uint8_t>(params_.free_max);
  for (int y = roi.y; y < roi.y + roi.height; ++y)
  {
    uint8_t* c = clear_.ptr<uint8_t>(y);
    uint32_t* d = dist_.data() + static_cast<std::size_t>(y) * g.width;
    const int8_t* v = grid_->data.data() + static_cast<std::size_t>(y) * g.width;
    const bool border_row = y == 0 || y == g.height - 1;
    for (int x = roi.x; x < roi.x + roi.width; ++x)
    {
      const bool free = static_cast<uint8_t>(v[x]) <= fm;
      c[x] = !free || border_row || x == 0 || x == g.width - 1 ? 0 : (c[x] ? 2 : 1);
      d[x] = c[x] == 0 ? kBlocked : (c[x] == 2 ? kDilatedUnreached : kClearUnreached);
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
  // Only the cells the last wavefront wrote: cheaper than refilling the whole grid.
  const uint8_t* c = clear_.ptr<uint8_t>(0);
  for (uint32_t i : reached_)
    dist_[i] = c[i] == 2 ? kDilatedUnreached : kClearUnreached;
  reached_.clear();
}

void FrontierDetector::wavefront(std::size_t start)
{
  const GridGeometry& g = grid_->geometry;
  const int w = g.width;
  const std::ptrdiff_t off[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  const uint32_t step[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
  // Dial's bucket queue: edge costs are at most kDiagonal, so kDiagonal + 1 buckets in a ring hold
  // every pending distance.
  constexpr std::size_t kBuckets = kDiagonal + 1;
  auto& bucket = buckets_;  // a member, so that capacity survives between updates
  for (auto& b : bucket)
    b.clear();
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
      // Entries are not removed when a shorter distance is found later (no decrease-key); the stale
      // copy is recognised here by its distance.
      const uint32_t u = b[k];
      if (dist_[u] != d)
        continue;  // a shorter path reached it after it was queued
      for (int j = 0; j < 8; ++j)
      {
        const std::size_t v = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(u) + off[j]);
        const uint32_t nd = d + step[j];
        // One load decides: a distance (relax), blocked, or not yet reached.
        uint32_t dv = dist_[v];
        if (dv == kNotDilated)
        {
          ensureTile(static_cast<int>(v % static_cast<std::size_t>(w)) >> kTileShift,
                     static_cast<int>(v / static_cast<std::size_t>(w)) >> kTileShift);
          dv = dist_[v];
        }
        if (dv < kFirstSpecial)
        {
          if (nd < dv)
          {
            dist_[v] = nd;
            bucket[nd % kBuckets].push_back(static_cast<uint32_t>(v));
            ++pending;
          }
          continue;
        }
        // Clear cells always; dilated free cells only on the way out of a dilated start.
        if (dv == kBlocked || (dv == kDilatedUnreached && clear[u] != 2))
          continue;
        dist_[v] = nd;
        reached_.push_back(static_cast<uint32_t>(v));
        bucket[nd % kBuckets].push_back(static_cast<uint32_t>(v));
        ++pending;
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
  // free cell under the footprint instead. Clear cells are preferred over dilated ones, so that
  // a robot touching a wall starts from the clear side when there is one within its radius.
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
  if (dist_[g.index(best)] >= kFirstSpecial || clear_.at<uint8_t>(best.y, best.x) != 1)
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
        if (dist_[g.index(c)] < kFirstSpecial && clear_.at<uint8_t>(c.y, c.x) == 1)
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
  // (A heading towards unknown space is what a 360-degree lidar needs least, but the planner and
  // the paper's orientation cost both want one; facing the frontier also suits a forward camera.)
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
  return d >= kFirstSpecial ? -1.0 : d * (grid_->geometry.resolution / kStraight);
}

void FrontierDetector::computeGain(std::vector<Frontier>& frontiers)
{
  if (!grid_)
    return;
  const GridGeometry& g = grid_->geometry;
  // Distinct unknown cells: stamp a window of the sensor's reach around each viewpoint. Rays
  // overlap near the origin, so counting traversed cells would overweight the first metre; a
  // generation counter avoids clearing the window between viewpoints.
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
