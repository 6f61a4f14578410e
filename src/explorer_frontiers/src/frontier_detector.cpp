#include "explorer_frontiers/frontier_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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
void CellQueue::grow() { data.resize(std::max<std::size_t>(1024, 2 * data.size())); }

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

const uint64_t* FrontierDetector::dilatedUnknown(int y)
{
  // Rows are asked for in increasing order (y - 1, y, y + 1 for row y), so a ring of three
  // dilates each row once.
  const int slot = y % 3;
  uint64_t* out = unknown_h_.data() + static_cast<std::size_t>(slot) * words_;
  if (unknown_h_row_[slot] != y)
  {
    explorer_core::dilateRowBits(unknown_.data() + static_cast<std::size_t>(y) * words_, words_, out);
    unknown_h_row_[slot] = y;
  }
  return out;
}

void FrontierDetector::maskRow(int y, const uint64_t* inflated, bool collect)
{
  const int w = geometry_.width;
  const int h = geometry_.height;
  const int words = words_;
  const std::size_t o = static_cast<std::size_t>(y) * words;
  // A free cell with an unknown cell in its 3x3 (8) or cross (4) neighbourhood: the 3x3 kernel is
  // separable, so it is the OR of the three rows' 1x3 dilations.
  const bool eight = params_.neighbourhood == 8;
  const uint64_t* zero = zero_row_.data();
  const uint64_t* same = dilatedUnknown(y);
  const uint64_t* above = y + 1 >= h ? zero : (eight ? dilatedUnknown(y + 1) : unknown_.data() + o + words);
  const uint64_t* below = y == 0 ? zero : (eight ? dilatedUnknown(y - 1) : unknown_.data() + o - words);
  const uint64_t* __restrict fr = free_.data() + o;
  uint64_t* __restrict fo = frontier_.data() + o;
  uint64_t* __restrict co = clear_.data() + o;
  uint64_t* __restrict dout = dilated_.data() + o;
  uint64_t* __restrict eo = edge_.data() + o;
  long count = 0;
  if (!collect)  // update(): the frontier count follows the rows that are redone
    for (int k = 0; k < words; ++k)
      count -= __builtin_popcountll(fo[k]);
  for (int k = 0; k < words; ++k)
  {
    const uint64_t f = fr[k];
    const uint64_t infl = inflated[k];
    const uint64_t near_unknown = f & (same[k] | above[k] | below[k]);
    fo[k] = near_unknown & ~infl;
    eo[k] = near_unknown & infl;
    co[k] = f & ~infl;
    dout[k] = f & infl;
  }
  // Border cells are never traversed: the wavefront's neighbours then need no bounds checks.
  if (y == 0 || y == h - 1)
  {
    std::fill(co, co + words, 0);
    std::fill(dout, dout + words, 0);
    std::fill(eo, eo + words, 0);
  }
  const uint64_t last_bit = 1ull << ((w - 1) & 63);
  co[0] &= ~1ull;
  dout[0] &= ~1ull;
  eo[0] &= ~1ull;
  co[(w - 1) >> 6] &= ~last_bit;
  dout[(w - 1) >> 6] &= ~last_bit;
  eo[(w - 1) >> 6] &= ~last_bit;
  if (collect)
  {
    for (int k = 0; k < words; ++k)
      for (uint64_t m = fo[k]; m; m &= m - 1)
        frontier_cells_.push_back(Cell{k * 64 + __builtin_ctzll(m), y});
  }
  else
  {
    for (int k = 0; k < words; ++k)
      count += __builtin_popcountll(fo[k]);
    frontier_count_ = static_cast<std::size_t>(static_cast<long>(frontier_count_) + count);
  }
}

void FrontierDetector::findFrontierCells()
{
  const int w = geometry_.width;
  const int h = geometry_.height;
  frontier_cells_.clear();
  // One read of the grid: each row is packed (64 cells to a word) into free, unknown and occupied
  // bits. Occupied rows feed the disc dilation (explorer_core::InflatedRowStream), which needs R
  // rows of look-ahead, so row y is masked once row y + L (L = max(1, R)) is packed (the unknown
  // test needs row y + 1).
  explorer_core::InflatedRowStream inflated(*grid_, thresholds_, disc_);
  const int lag = std::max(1, inflated.radius());
  unknown_h_row_.fill(-1);
  std::vector<uint64_t> occ(words_);
  for (int r = 0; r < h + lag; ++r)
  {
    if (r < h)
    {
      const std::size_t o = static_cast<std::size_t>(r) * words_;
      explorer_core::packRow(grid_->data.data() + static_cast<std::size_t>(r) * w, w, thresholds_, &free_[o],
                             &unknown_[o], occ.data());
      inflated.push(occ.data());
    }
    const int y = r - lag;
    if (y >= 0)
      maskRow(y, inflated.inflated(y), true);
  }
  frontier_count_ = frontier_cells_.size();
}

namespace
{
/// Disjoint sets with path halving; the smaller index becomes the root, so each component's root
/// is its first cell in row-major order and components come out in a stable order.
struct UnionFind
{
  std::vector<uint32_t>& parent;  ///< the caller's buffer, so that its capacity survives
  UnionFind(std::vector<uint32_t>& buffer, std::size_t n) : parent(buffer)
  {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0u);
  }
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

namespace
{
/// The bits of a row's word k (columns 64k .. 64k + 63 of the packed masks) that lie in the
/// columns x0 .. x1, for a word k between x0 >> 6 and x1 >> 6.
inline uint64_t columnSpan(int k, int x0, int x1)
{
  uint64_t m = ~0ull;
  if (k == x0 >> 6)
    m &= ~0ull << (x0 & 63);
  if (k == x1 >> 6 && (x1 & 63) != 63)
    m &= (2ull << (x1 & 63)) - 1;
  return m;
}

/// Inclusive bounding box of a non-empty set of cells.
void cellBox(const std::vector<Cell>& cells, Cell& lo, Cell& hi)
{
  lo = hi = cells[0];
  for (const Cell& c : cells)
  {
    lo.x = std::min(lo.x, c.x);
    lo.y = std::min(lo.y, c.y);
    hi.x = std::max(hi.x, c.x);
    hi.y = std::max(hi.y, c.y);
  }
}
}  // namespace

void FrontierDetector::emitComponent(std::vector<Cell>& cells, uint32_t key, std::vector<Frontier>& out,
                                     std::vector<uint32_t>& keys) const
{
  // The size threshold is a length: cells x resolution, independent of the map's resolution.
  const double min_cells = params_.min_frontier_length / geometry_.resolution;
  bool narrow = false;
  if (static_cast<double>(cells.size()) < min_cells - 1e-9)
  {
    if (!params_.narrow_frontiers || cells.empty() ||
        static_cast<double>(narrowExtent(cells, narrowReach())) < min_cells - 1e-9)
      return;
    narrow = true;
  }
  const std::size_t first = out.size();
  splitAndEmit(cells, out);  // a narrow cluster is shorter than max_frontier_extent: one frontier
  for (std::size_t i = first; i < out.size(); ++i)
    out[i].narrow = narrow;
  keys.resize(out.size(), key);
}

int FrontierDetector::narrowReach() const
{
  return static_cast<int>(std::ceil(params_.min_frontier_length / geometry_.resolution - 1e-9));
}

std::size_t FrontierDetector::narrowExtent(const std::vector<Cell>& cells, int reach) const
{
  // A flood over a small window (the cluster's box grown by `reach`): the cluster's own cells,
  // then the dilated frontier cells connected to them. Bounded to the window, so that the answer
  // depends on the map near the cluster only (update() relies on that).
  Cell lo, hi;
  cellBox(cells, lo, hi);
  const int x0 = std::max(0, lo.x - reach), y0 = std::max(0, lo.y - reach);
  const int x1 = std::min(geometry_.width - 1, hi.x + reach), y1 = std::min(geometry_.height - 1, hi.y + reach);
  const int ww = x1 - x0 + 1;
  std::vector<uint8_t> seen(static_cast<std::size_t>(ww) * (y1 - y0 + 1), 0);
  std::vector<Cell> stack;
  stack.reserve(cells.size() * 4);
  for (const Cell& c : cells)
  {
    seen[static_cast<std::size_t>(c.y - y0) * ww + (c.x - x0)] = 1;
    stack.push_back(c);
  }
  std::size_t count = cells.size();
  while (!stack.empty())
  {
    const Cell u = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int vx = u.x + dx, vy = u.y + dy;
        if (vx < x0 || vy < y0 || vx > x1 || vy > y1)
          continue;
        uint8_t& s = seen[static_cast<std::size_t>(vy - y0) * ww + (vx - x0)];
        if (s || !test(edge_, bit(vx, vy)))
          continue;
        s = 1;
        ++count;
        stack.push_back(Cell{vx, vy});
      }
  }
  return count;
}

void FrontierDetector::cluster(std::vector<Frontier>& frontiers)
{
  const std::size_t n = frontier_cells_.size();
  const std::vector<Cell>& fc = frontier_cells_;
  // Labelling on the row-major list: each cell meets its left neighbour (the previous entry) and
  // the cells of the previous row within one column (a pointer that only moves forward).
  UnionFind uf(scratch_parent_, n);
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
  std::vector<uint32_t>& comp_of = scratch_comp_;
  std::vector<uint32_t>& count = scratch_count_;
  std::vector<uint32_t>& first = scratch_first_;
  comp_of.resize(n);
  count.clear();
  first.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    const uint32_t r = uf.find(static_cast<uint32_t>(i));
    if (r == i)
    {
      comp_of[i] = static_cast<uint32_t>(count.size());
      count.push_back(0);
      first.push_back(static_cast<uint32_t>(i));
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
  keys_.clear();
  for (std::size_t k = 0; k < comps.size(); ++k)
  {
    const Cell c0 = fc[first[k]];
    emitComponent(comps[k], static_cast<uint32_t>(bit(c0.x, c0.y)), frontiers, keys_);
  }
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
  Cell lo, hi;
  cellBox(cells, lo, hi);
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

bool FrontierDetector::prepare(const OccupancyGrid& grid, std::string& error)
{
  reach_valid_ = false;
  grid_ = nullptr;
  if (!grid.valid(&error))
  {
    error = "frontiers: " + error;
    masks_valid_ = false;
    return false;
  }
  const GridGeometry& g = grid.geometry;
  // Cell (bit) indices are stored as uint32 in the wavefront and bucket queues.
  const std::size_t row_bits = static_cast<std::size_t>(explorer_core::packedWords(g.width)) * 64;
  if (g.width > 65535 || g.height > 65535 || static_cast<uint64_t>(row_bits) * g.height >= 0xffffffffu)
  {
    error = "frontiers: grid " + g.describe() + " is too large (at most 65535 cells a side, 2^32 cells)";
    masks_valid_ = false;
    return false;
  }
  grid_ = &grid;
  if (disc_.half_width.empty() || std::abs(disc_resolution_ - g.resolution) > 1e-12)
  {
    disc_ = explorer_core::CellDisc::make(params_.inflationRadius(), g.resolution);
    roomy_disc_ = params_.viewpoint_margin > 0.0
                      ? explorer_core::CellDisc::make(params_.robot_radius + params_.viewpoint_margin, g.resolution)
                      : explorer_core::CellDisc{};
    disc_resolution_ = g.resolution;
  }
  if (g.width != geometry_.width || g.height != geometry_.height || !masks_valid_)
  {
    resetWavefront();
    words_ = explorer_core::packedWords(g.width);
    row_bits_ = row_bits;
    const std::size_t n = static_cast<std::size_t>(words_) * g.height;
    for (auto* m : {&free_, &unknown_, &frontier_, &clear_, &dilated_, &edge_, &visited_, &flood_})
      m->assign(n, 0);
    dist_.resize(row_bits_ * g.height);  // left unwritten (see HugePageAllocator::construct)
    unknown_h_.assign(3 * static_cast<std::size_t>(words_), 0);
    zero_row_.assign(words_, 0);
  }
  geometry_ = g;
  return true;
}

bool FrontierDetector::detect(const OccupancyGrid& grid, std::vector<Frontier>& frontiers, std::string& error)
{
  frontiers.clear();
  keys_.clear();
  if (!prepare(grid, error))
  {
    frontier_count_ = 0;
    return false;
  }
  findFrontierCells();
  cluster(frontiers);
  masks_valid_ = true;
  return true;
}

bool FrontierDetector::update(const OccupancyGrid& grid, const cv::Rect& changed, std::vector<Frontier>& frontiers,
                              std::string& error)
{
  const GridGeometry& g = grid.geometry;
  const bool same = masks_valid_ && g.width == geometry_.width && g.height == geometry_.height &&
                    g.resolution == geometry_.resolution && g.origin_x == geometry_.origin_x &&
                    g.origin_y == geometry_.origin_y;
  if (!same || frontiers.size() != keys_.size())
    return detect(grid, frontiers, error);
  if (!prepare(grid, error))
  {
    frontiers.clear();
    keys_.clear();
    frontier_count_ = 0;
    return false;
  }
  const int w = g.width, h = g.height;
  const cv::Rect box = changed & cv::Rect(0, 0, w, h);
  if (box.empty())
    return true;
  // Free and unknown bits change only in the changed rows; the dilated obstacles within R of them,
  // the frontier bits within max(R, 1): the masks of rows y0..y1 are redone (whole rows: a row is
  // a few dozen words, and the result must not depend on where the change was cut).
  const int R = disc_.radius_cells;
  for (int y = box.y; y < box.y + box.height; ++y)
  {
    const std::size_t o = static_cast<std::size_t>(y) * words_;
    explorer_core::packRow(grid.data.data() + static_cast<std::size_t>(y) * w, w, thresholds_, &free_[o],
                           &unknown_[o], nullptr);
  }
  const int grow = R + 1;
  const int y0 = std::max(0, box.y - grow), y1 = std::min(h - 1, box.y + box.height - 1 + grow);
  const int x0 = std::max(0, box.x - grow), x1 = std::min(w - 1, box.x + box.width - 1 + grow);
  {
    explorer_core::InflatedRowStream inflated(grid, thresholds_, disc_);
    unknown_h_row_.fill(-1);
    for (int y = y0; y <= y1; ++y)
      maskRow(y, inflated.row(y), false);
  }
  // Frontier bits changed only inside [x0, x1] x [y0, y1]; a component is affected when it has a
  // cell in that region grown by one (8-connectivity), either before or after the change.
  // Whether a short component is narrow depends on the dilated frontier cells within
  // narrowReach() of it: with narrow frontiers, components that near the region are redone too.
  const int near = 1 + (params_.narrow_frontiers ? narrowReach() : 0);
  const int ax0 = std::max(0, x0 - near), ax1 = std::min(w - 1, x1 + near);
  const int ay0 = std::max(0, y0 - near), ay1 = std::min(h - 1, y1 + near);
  auto inRegion = [&](const Cell& c) { return c.x >= ax0 && c.x <= ax1 && c.y >= ay0 && c.y <= ay1; };
  std::vector<uint32_t> affected;
  for (std::size_t i = 0; i < frontiers.size(); ++i)
  {
    const Frontier& f = frontiers[i];
    if (f.bbox_max.x < ax0 || f.bbox_min.x > ax1 || f.bbox_max.y < ay0 || f.bbox_min.y > ay1)
      continue;
    if (!affected.empty() && affected.back() == keys_[i])
      continue;
    if (std::any_of(f.cells.begin(), f.cells.end(), inRegion))
      affected.push_back(keys_[i]);
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());

  // New components through the region: flood the frontier mask (8-connected) from each of its
  // cells there; cells in row-major order, as detect() sees them.
  std::vector<std::pair<uint32_t, std::vector<Cell>>> comps;
  std::vector<uint32_t> stack, members;
  const std::ptrdiff_t rb = static_cast<std::ptrdiff_t>(row_bits_);
  for (int y = ay0; y <= ay1; ++y)
    for (int k = ax0 >> 6; k <= ax1 >> 6; ++k)
    {
      const std::size_t o = static_cast<std::size_t>(y) * words_ + k;
      uint64_t m = frontier_[o] & ~flood_[o] & columnSpan(k, ax0, ax1);
      for (; m; m &= m - 1)
      {
        const std::size_t seed = bit(k * 64 + __builtin_ctzll(m), y);
        if (test(flood_, seed))
          continue;  // reached by an earlier flood of this row
        members.clear();
        stack.assign(1, static_cast<uint32_t>(seed));
        flood_[seed >> 6] |= 1ull << (seed & 63);
        while (!stack.empty())
        {
          const uint32_t u = stack.back();
          stack.pop_back();
          members.push_back(u);
          const int ux = static_cast<int>(u % row_bits_), uy = static_cast<int>(u / row_bits_);
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
              const int vx = ux + dx, vy = uy + dy;
              if ((dx == 0 && dy == 0) || vx < 0 || vy < 0 || vx >= w || vy >= h)
                continue;
              const std::size_t v = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(u) + dy * rb + dx);
              if (test(frontier_, v) && !test(flood_, v))
              {
                flood_[v >> 6] |= 1ull << (v & 63);
                stack.push_back(static_cast<uint32_t>(v));
              }
            }
        }
        std::sort(members.begin(), members.end());
        std::vector<Cell> cells(members.size());
        for (std::size_t i = 0; i < members.size(); ++i)
          cells[i] = Cell{static_cast<int>(members[i] % row_bits_), static_cast<int>(members[i] / row_bits_)};
        comps.emplace_back(members.front(), std::move(cells));
      }
    }
  for (const auto& c : comps)
    for (const Cell& cell : c.second)
    {
      const std::size_t b = bit(cell.x, cell.y);
      flood_[b >> 6] &= ~(1ull << (b & 63));
    }
  std::sort(comps.begin(), comps.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Frontier> fresh;
  std::vector<uint32_t> fresh_keys;
  for (auto& c : comps)
    emitComponent(c.second, c.first, fresh, fresh_keys);

  // Merge the kept clusters (in key order) with the new ones: the order detect() gives.
  std::vector<Frontier> merged;
  std::vector<uint32_t> merged_keys;
  merged.reserve(frontiers.size() + fresh.size());
  merged_keys.reserve(merged.capacity());
  std::size_t j = 0;
  auto takeFresh = [&](uint32_t below) {
    while (j < fresh.size() && fresh_keys[j] < below)
    {
      merged.push_back(std::move(fresh[j]));
      merged_keys.push_back(fresh_keys[j]);
      ++j;
    }
  };
  for (std::size_t i = 0; i < frontiers.size(); ++i)
  {
    if (std::binary_search(affected.begin(), affected.end(), keys_[i]))
      continue;
    takeFresh(keys_[i]);
    merged.push_back(std::move(frontiers[i]));
    merged_keys.push_back(keys_[i]);
  }
  takeFresh(0xffffffffu);
  for (std::size_t i = 0; i < merged.size(); ++i)
    merged[i].id = static_cast<uint32_t>(i);
  frontiers = std::move(merged);
  keys_ = std::move(merged_keys);
  return true;
}

bool FrontierDetector::isClear(const Cell& c) const
{
  if (!grid_ || !geometry_.contains(c))
    return false;
  return test(clear_, bit(c.x, c.y));
}

void FrontierDetector::resetWavefront()
{
  // Only the cells the last wavefront reached: cheaper than clearing the whole mask.
  for (std::size_t i = 0; i < reached_.size; ++i)
  {
    const uint32_t b = reached_.data[i];
    visited_[b >> 6] &= ~(1ull << (b & 63));
  }
  reached_.size = 0;
}

void FrontierDetector::wavefront(const std::vector<std::size_t>& starts, std::size_t targets)
{
  const std::ptrdiff_t rb = static_cast<std::ptrdiff_t>(row_bits_);
  const std::ptrdiff_t off[8] = {1, -1, rb, -rb, rb + 1, rb - 1, -rb + 1, -rb - 1};
  const uint32_t step[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
  // The straight steps (indices into off) beside each diagonal one.
  const int side_x[4] = {0, 1, 0, 1}, side_y[4] = {2, 2, 3, 3};
  // Dial's bucket queue: edge costs are at most kDiagonal, so kDiagonal + 1 buckets in a ring hold
  // every pending distance.
  constexpr std::size_t kBuckets = kDiagonal + 1;
  auto& bucket = buckets_;  // a member, so that capacity survives between updates
  for (auto& b : bucket)
    b.size = 0;
  // push_back, with the growth kept out of the loop (it is rare once capacity has built up).
  auto push = [](detail::CellQueue& q, uint32_t c) {
    if (__builtin_expect(q.size == q.data.size(), 0))
      q.grow();
    q.data[q.size++] = c;
  };
  uint64_t* visited = visited_.data();
  const uint64_t* clear = clear_.data();
  const uint64_t* dilated = dilated_.data();
  uint32_t* dist = dist_.data();
  const uint64_t* target = flood_.data();
  auto has = [](const uint64_t* m, std::size_t b) { return (m[b >> 6] >> (b & 63)) & 1u; };
  std::size_t pending = 0;
  for (const std::size_t start : starts)
  {
    if (visited[start >> 6] & (1ull << (start & 63)))
      continue;
    dist[start] = 0;
    visited[start >> 6] |= 1ull << (start & 63);
    push(reached_, static_cast<uint32_t>(start));
    push(bucket[0], static_cast<uint32_t>(start));
    ++pending;
  }
  for (uint32_t d = 0; pending > 0; ++d)
  {
    auto& b = bucket[d % kBuckets];
    for (std::size_t k = 0; k < b.size; ++k)
    {
      // Entries are not removed when a shorter distance is found later (no decrease-key); the stale
      // copy is recognised here by its distance.
      const uint32_t u = b.data[k];
      if (dist[u] != d)
        continue;  // a shorter path reached it after it was queued
      // Settled (popped at its final distance, once): the last target ends the search.
      if (targets > 0 && has(target, u) && --targets == 0)
        return;
      // Clear cells are entered from anywhere, dilated free cells only on the way out of a
      // dilated start.
      // Every queued cell is clear or dilated free (the start is one or the other), so "not clear"
      // is "dilated": one mask fewer to read per cell.
      const bool from_dilated = !has(clear, u);
      auto passable = [&](std::size_t c) { return has(clear, c) || (from_dilated && has(dilated, c)); };
      const std::ptrdiff_t su = static_cast<std::ptrdiff_t>(u);
      for (int j = 0; j < 8; ++j)
      {
        const std::size_t v = static_cast<std::size_t>(su + off[j]);
        // A diagonal step needs both cells beside it, as the planner's grid guide does
        // (explorer_core::shortestGridPath): a pinch that only a corner-cutting step passes is no
        // way through for the planner, whose goals there would fail until blacklisted.
        if (j >= 4 && !(passable(static_cast<std::size_t>(su + off[side_y[j - 4]])) &&
                        passable(static_cast<std::size_t>(su + off[side_x[j - 4]]))))
          continue;
        const uint32_t nd = d + step[j];
        if (has(visited, v))
        {
          if (nd < dist[v])
          {
            dist[v] = nd;
            push(bucket[nd % kBuckets], static_cast<uint32_t>(v));
            ++pending;
          }
          continue;
        }
        if (!passable(v))
          continue;
        visited[v >> 6] |= 1ull << (v & 63);
        dist[v] = nd;
        push(reached_, static_cast<uint32_t>(v));
        push(bucket[nd % kBuckets], static_cast<uint32_t>(v));
        ++pending;
      }
    }
    pending -= b.size;
    b.size = 0;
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
  // The robot's own cell may be unknown (a fresh map) or marked by noise: the wavefront starts
  // from the free cells under the footprint instead. Clear cells are preferred over dilated ones,
  // so that a robot touching a wall starts from the clear side when there is one within its
  // radius; every clear cell under it is a start, since in a door whose dilation is broken by a
  // noisy cell the nearest clear cell can be a pocket of its own, cut off from the rooms.
  const int r = std::max(1, static_cast<int>(std::ceil(params_.robot_radius / g.resolution)));
  std::vector<std::size_t>& starts = starts_;
  starts.clear();
  Cell nearest_dilated{-1, -1};
  int nearest_d2 = std::numeric_limits<int>::max();
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
    {
      const Cell c{rc.x + dx, rc.y + dy};
      if (dx * dx + dy * dy > r * r || !g.contains(c))
        continue;
      if (test(clear_, bit(c.x, c.y)))
        starts.push_back(bit(c.x, c.y));
      else if (test(dilated_, bit(c.x, c.y)) && dx * dx + dy * dy < nearest_d2)
      {
        nearest_d2 = dx * dx + dy * dy;
        nearest_dilated = c;
      }
    }
  if (starts.empty() && nearest_dilated.x >= 0)
    starts.push_back(bit(nearest_dilated.x, nearest_dilated.y));
  if (starts.empty())
  {
    s << "frontiers: robot (" << robot.x << ", " << robot.y << ") in cell (" << rc.x << ", " << rc.y
      << ") has no free cell within its radius " << params_.robot_radius << " m";
    error = s.str();
    return ReachStatus::kPoseInObstacle;
  }
  wavefront(starts);
  reach_valid_ = true;
  for (Frontier& f : frontiers)
    placeViewpoint(f);
  error.clear();
  return ReachStatus::kOk;
}

bool FrontierDetector::nearestReachableClear(const Cell& m, int r, Cell& best) const
{
  // Nearest reachable clear cell to m (Euclidean) within r cells, ties to the lowest row, then
  // column; rows are scanned a word at a time.
  const GridGeometry& g = grid_->geometry;
  const int xa = std::max(0, m.x - r), xb = std::min(g.width - 1, m.x + r);
  long best_d2 = -1;
  for (int y = std::max(0, m.y - r); y <= std::min(g.height - 1, m.y + r); ++y)
  {
    const long dy = y - m.y;
    for (int k = xa >> 6; k <= xb >> 6; ++k)
    {
      const std::size_t o = static_cast<std::size_t>(y) * words_ + k;
      uint64_t bits = visited_[o] & clear_[o] & columnSpan(k, xa, xb);
      for (; bits; bits &= bits - 1)
      {
        const long dx = k * 64 + __builtin_ctzll(bits) - m.x;
        const long d2 = dx * dx + dy * dy;
        if (d2 > static_cast<long>(r) * r || (best_d2 >= 0 && d2 >= best_d2))
          continue;
        best_d2 = d2;
        best = Cell{m.x + static_cast<int>(dx), y};
      }
    }
  }
  return best_d2 >= 0;
}

bool FrontierDetector::nearestRoomyView(const Cell& m, int r, Cell& best)
{
  const GridGeometry& g = grid_->geometry;
  // The window's offsets, nearest first (ties in row-major order), made once per radius: the
  // search stops at the first roomy cell, usually a few cells from the frontier.
  if (roomy_offsets_radius_ != r)
  {
    roomy_offsets_.clear();
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r)
          roomy_offsets_.push_back(Cell{dx, dy});
    std::stable_sort(roomy_offsets_.begin(), roomy_offsets_.end(), [](const Cell& a, const Cell& b) {
      return a.x * a.x + a.y * a.y < b.x * b.x + b.y * b.y;
    });
    roomy_offsets_radius_ = r;
  }
  for (const Cell& o : roomy_offsets_)
  {
    const Cell c{m.x + o.x, m.y + o.y};
    if (!g.contains(c))
      continue;
    const std::size_t b = bit(c.x, c.y);
    if (test(visited_, b) && test(clear_, b) && roomy(c) && seesOverFree(c, m))
    {
      best = c;
      return true;
    }
  }
  return false;
}

bool FrontierDetector::roomy(const Cell& c) const
{
  const GridGeometry& g = grid_->geometry;
  const int rr = roomy_disc_.radius_cells;
  if (c.x < rr || c.y < rr || c.x + rr >= g.width || c.y + rr >= g.height)
    return false;
  // Row by row (the nearest rows first, where an obstacle beside a viewpoint usually is), a run of
  // the free mask's bits that must all be set: at most two words a row for a disc of < 64 cells.
  for (int k = 0; k <= 2 * rr; ++k)
  {
    const int dy = (k & 1) ? (k + 1) / 2 : -(k / 2);
    const int hw = roomy_disc_.half_width[dy + rr];
    const int x0 = c.x - hw, x1 = c.x + hw;
    const std::size_t row = static_cast<std::size_t>(c.y + dy) * words_;
    for (int k = x0 >> 6; k <= x1 >> 6; ++k)
    {
      const uint64_t need = columnSpan(k, x0, x1);
      if ((free_[row + k] & need) != need)
        return false;
    }
  }
  return true;
}

bool FrontierDetector::seesOverFree(const Cell& a, const Cell& b) const
{
  const GridGeometry& g = grid_->geometry;
  return explorer_core::traverseCells(a.x + 0.5, a.y + 0.5, b.x + 0.5, b.y + 0.5, [&](int cx, int cy, double) {
    return g.contains(Cell{cx, cy}) && test(free_, bit(cx, cy));
  });
}

void FrontierDetector::placeViewpoint(Frontier& f)
{
  const GridGeometry& g = grid_->geometry;
  const int r = static_cast<int>(std::ceil(params_.viewpoint_search_radius / g.resolution));
  Cell best = f.median_cell;
  bool found = false;
  if (f.narrow && params_.narrow_standoff > 0.0)
  {
    // A narrow frontier is looked through from in front of it, not stood in: a door shows the
    // room behind it from there, and an opening that the robot could hardly enter (a recess
    // between two blocks) is seen as well as it can be, so that the goal succeeds and the frontier
    // counts as visited.
    const double normal = frontierNormalYaw(f);
    const double sx = g.cellCenterX(f.median_cell.x) - params_.narrow_standoff * std::cos(normal);
    const double sy = g.cellCenterY(f.median_cell.y) - params_.narrow_standoff * std::sin(normal);
    if (g.containsWorld(sx, sy))
      found = nearestReachableClear(g.worldToCell(sx, sy), r, best);
  }
  if (!found)
  {
    best = f.median_cell;
    const std::size_t mb = bit(best.x, best.y);
    found = (test(visited_, mb) && test(clear_, mb)) || nearestReachableClear(f.median_cell, r, best);
  }
  if (!found)
  {
    // Nothing reachable near the median cell, but the frontier may be reachable where it begins:
    // a room seen at a slant through a door is known as a wedge that starts in the door, as wide
    // as the door, and soon narrower than the robot (doors_a, seed 3, completed at 0.76 of the
    // seeable area with such a frontier called unreachable). Its cells in the door are reachable.
    // The reachable frontier cell nearest to the median cell is the viewpoint then.
    long best_d2 = -1;
    for (const Cell& c : f.cells)
    {
      const std::size_t b = bit(c.x, c.y);
      if (!test(visited_, b) || !test(clear_, b))
        continue;
      const long dx = c.x - f.median_cell.x, dy = c.y - f.median_cell.y;
      if (best_d2 < 0 || dx * dx + dy * dy < best_d2)
      {
        best_d2 = dx * dx + dy * dy;
        best = c;
      }
    }
    found = best_d2 >= 0;
  }
  if (!found)
    return;  // unreachable
  // A viewpoint without room around it (the slot beside a desk whose side is unseen) is looked
  // into from where the robot has room, when such a place sees it.
  if (!roomy_disc_.half_width.empty() && !roomy(best))
  {
    Cell view;
    if (nearestRoomyView(f.median_cell, r, view))
      best = view;
  }
  f.reachable = true;
  f.viewpoint_cell = best;
  f.path_distance = dist_[bit(best.x, best.y)] * (g.resolution / kStraight);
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

void FrontierDetector::knownBox(Cell& lo, Cell& hi) const
{
  // From the packed unknown mask: a row holds a known cell where a word is not all unknown (the
  // padding bits of the last word are 0, i.e. read as known, so they are masked off).
  const int w = geometry_.width;
  const uint64_t last_mask = (w & 63) ? (1ull << (w & 63)) - 1 : ~0ull;
  lo = Cell{w, geometry_.height};
  hi = Cell{-1, -1};
  for (int y = 0; y < geometry_.height; ++y)
  {
    const uint64_t* row = unknown_.data() + static_cast<std::size_t>(y) * words_;
    for (int k = 0; k < words_; ++k)
    {
      const uint64_t known = ~row[k] & (k == words_ - 1 ? last_mask : ~0ull);
      if (!known)
        continue;
      lo.x = std::min(lo.x, k * 64 + __builtin_ctzll(known));
      hi.x = std::max(hi.x, k * 64 + 63 - __builtin_clzll(known));
      lo.y = std::min(lo.y, y);
      hi.y = y;
    }
  }
}

namespace detail
{
namespace
{
/// The bits of word k of a packed row that lie in lo..hi (inclusive); k in [lo >> 6, hi >> 6].
uint64_t rangeMask(int k, int lo, int hi)
{
  const int a = std::max(lo, k * 64) - k * 64, b = std::min(hi, k * 64 + 63) - k * 64;
  return (b == 63 ? ~0ull : (1ull << (b + 1)) - 1) & ~((1ull << a) - 1);
}

/// Whether bits lo..hi (inclusive) of a packed row are all set.
bool allSet(const uint64_t* row, int lo, int hi)
{
  for (int k = lo >> 6; k <= hi >> 6; ++k)
    if ((row[k] & rangeMask(k, lo, hi)) != rangeMask(k, lo, hi))
      return false;
  return true;
}

/// Whether any of bits lo..hi (inclusive) of a packed row is set.
bool anySet(const uint64_t* row, int lo, int hi)
{
  for (int k = lo >> 6; k <= hi >> 6; ++k)
    if (row[k] & rangeMask(k, lo, hi))
      return true;
  return false;
}

/// Sets bits lo..hi (inclusive) of a packed row.
void setBits(uint64_t* row, int lo, int hi)
{
  for (int k = lo >> 6; k <= hi >> 6; ++k)
    row[k] |= rangeMask(k, lo, hi);
}

/// start[line] = the number of runs on the lines before `line` (lines + 1 entries): where the runs
/// of each line begin once they are sorted by line.
void lineStarts(const std::vector<WallGapRun>& runs, int lines, std::vector<std::size_t>& start)
{
  start.assign(static_cast<std::size_t>(lines) + 1, 0);
  for (const WallGapRun& r : runs)
    ++start[static_cast<std::size_t>(r.line) + 1];
  for (int k = 0; k < lines; ++k)
    start[k + 1] += start[k];
}

/// Opens every closed run stacked on an open one (a run of the next line that overlaps it), to a
/// fixpoint: sweeps up and down until nothing changes. `runs` is sorted by (line, lo), and the runs
/// of one line are disjoint, so the overlaps of two lines are found by one merge.
void openStackedRuns(std::vector<WallGapRun>& runs, int lines, std::vector<std::size_t>& start)
{
  lineStarts(runs, lines, start);
  auto openFrom = [&](int line, int from) {
    bool changed = false;
    std::size_t j = start[from];
    const std::size_t j_end = start[from + 1];
    for (std::size_t i = start[line]; i < start[line + 1]; ++i)
    {
      WallGapRun& r = runs[i];
      while (j < j_end && runs[j].hi < r.lo)
        ++j;
      if (r.open)
        continue;
      for (std::size_t m = j; m < j_end && runs[m].lo <= r.hi; ++m)
        if (runs[m].open)
        {
          r.open = changed = true;
          break;
        }
    }
    return changed;
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int line = 1; line < lines; ++line)
      changed = openFrom(line, line - 1) || changed;
    for (int line = lines - 2; line >= 0; --line)
      changed = openFrom(line, line + 1) || changed;
  }
}
}  // namespace

void closeWallGaps(const uint64_t* free, const uint64_t* unknown, int width, int height, int words, int max_run,
                   uint64_t* out, WallGapScratch& scratch)
{
  std::fill(out, out + static_cast<std::size_t>(words) * height, 0);
  if (max_run <= 0 || width <= 0)
    return;
  const uint64_t last_mask = (width & 63) ? (1ull << (width & 63)) - 1 : ~0ull;
  // Columns: last[x] is the row of column x's last obstacle cell, and clean bit x says that only
  // unknown cells came after it (an obstacle sets it, a free cell clears it).
  std::vector<int>& last = scratch.last;
  std::vector<uint64_t>& clean = scratch.clean;
  last.assign(static_cast<std::size_t>(width), -1);
  clean.assign(static_cast<std::size_t>(words), 0);
  scratch.rows.clear();
  scratch.columns.clear();
  for (int y = 0; y < height; ++y)
  {
    const std::size_t o = static_cast<std::size_t>(y) * words;
    const uint64_t* fr = free + o;
    const uint64_t* un = unknown + o;
    int row_last = -1;  // this row's last obstacle cell
    for (int k = 0; k < words; ++k)
    {
      const uint64_t occ = ~(fr[k] | un[k]) & (k == words - 1 ? last_mask : ~0ull);
      // A column run ends where an obstacle follows only unknown cells.
      for (uint64_t m = occ & clean[k]; m; m &= m - 1)
      {
        const int x = k * 64 + __builtin_ctzll(m);
        const int gap = y - last[static_cast<std::size_t>(x)] - 1;
        if (gap < 1 || gap > max_run)
          continue;
        bool beside_free = false;  // an opening seen from the side: not a wall
        for (int cy = y - gap; cy < y && !beside_free; ++cy)
          beside_free =
              anySet(free + static_cast<std::size_t>(cy) * words, std::max(0, x - 1), std::min(width - 1, x + 1));
        scratch.columns.push_back(WallGapRun{x, y - gap, y - 1, beside_free});
      }
      for (uint64_t m = occ; m; m &= m - 1)
      {
        const int x = k * 64 + __builtin_ctzll(m);
        last[static_cast<std::size_t>(x)] = y;
        // A row run: the cells between this obstacle and the row's last one, all unknown.
        const int gap = x - row_last - 1;
        // Open when a free cell lies beside the run (above or below it): that is an opening seen
        // from the side it opens onto (a 2 m gap between two wall ends), not a wall behind a block.
        if (row_last >= 0 && gap >= 1 && gap <= max_run && allSet(un, row_last + 1, x - 1))
          scratch.rows.push_back(WallGapRun{y, row_last + 1, x - 1,
                                            (y > 0 && anySet(fr - words, row_last + 1, x - 1)) ||
                                                (y + 1 < height && anySet(fr + words, row_last + 1, x - 1))});
        row_last = x;
      }
      clean[k] = (clean[k] | occ) & ~fr[k];
    }
  }
  // Rows come sorted by (row, lo); columns by the row where they end, so they are sorted by
  // (column, lo) first (a counting sort on the column, stable in lo).
  openStackedRuns(scratch.rows, height, scratch.start);
  std::vector<WallGapRun>& cols = scratch.sorted;
  cols.resize(scratch.columns.size());
  lineStarts(scratch.columns, width, scratch.start);
  for (const WallGapRun& r : scratch.columns)
    cols[scratch.start[r.line]++] = r;
  openStackedRuns(cols, width, scratch.start);
  for (const WallGapRun& r : scratch.rows)
    if (!r.open)
      setBits(out + static_cast<std::size_t>(r.line) * words, r.lo, r.hi);
  for (const WallGapRun& r : cols)
    if (!r.open)
      for (int cy = r.lo; cy <= r.hi; ++cy)
        out[static_cast<std::size_t>(cy) * words + (r.line >> 6)] |= 1ull << (r.line & 63);
}
}  // namespace detail

std::vector<double> FrontierDetector::viewpointDistances(const std::vector<Frontier>& frontiers,
                                                         const std::vector<int>& nodes)
{
  const std::size_t m = nodes.size();
  std::vector<double> out(m * m, std::numeric_limits<double>::infinity());
  if (!reach_valid_ || !grid_)
    return out;
  std::vector<std::size_t> cells(m);
  for (std::size_t a = 0; a < m; ++a)
  {
    const Cell& c = frontiers[nodes[a]].viewpoint_cell;
    cells[a] = bit(c.x, c.y);
    out[a * m + a] = 0.0;
  }
  const double scale = geometry_.resolution / kStraight;
  std::vector<std::size_t> start(1);
  for (std::size_t a = 0; a + 1 < m; ++a)
  {
    // Distances are symmetric: node a's wavefront looks for the nodes after it only, marked in
    // flood_ (all 0 between calls) and counted once per cell.
    std::size_t targets = 0;
    for (std::size_t b = a + 1; b < m; ++b)
      if (!test(flood_, cells[b]))
      {
        flood_[cells[b] >> 6] |= 1ull << (cells[b] & 63);
        ++targets;
      }
    resetWavefront();
    start[0] = cells[a];
    wavefront(start, targets);
    for (std::size_t b = a + 1; b < m; ++b)
    {
      flood_[cells[b] >> 6] &= ~(1ull << (cells[b] & 63));
      if (test(visited_, cells[b]))
        out[a * m + b] = out[b * m + a] = dist_[cells[b]] * scale;
    }
  }
  if (m > 1)
  {
    resetWavefront();
    wavefront(starts_);
  }
  return out;
}

double FrontierDetector::pathDistance(const Cell& c) const
{
  if (!reach_valid_ || !grid_ || !geometry_.contains(c))
    return -1.0;
  const std::size_t b = bit(c.x, c.y);
  return test(visited_, b) ? dist_[b] * (geometry_.resolution / kStraight) : -1.0;
}

void FrontierDetector::computeGain(std::vector<Frontier>& frontiers)
{
  if (!grid_)
    return;
  const GridGeometry& g = grid_->geometry;
  // Every viewpoint is a cell centre, so each ray visits the same cells relative to its start:
  // the traversal (explorer_core::traverseCells, as castRay does it) is done once per resolution,
  // and each viewpoint only walks the offsets.
  if (gain_resolution_ != g.resolution)
  {
    gain_resolution_ = g.resolution;
    gain_offsets_.clear();
    gain_ray_end_.clear();
    const double len = params_.sensor_range / g.resolution;
    for (int k = 0; k < params_.gain_rays; ++k)
    {
      const double angle = 2.0 * M_PI * k / params_.gain_rays;
      explorer_core::traverseCells(0.5, 0.5, 0.5 + std::cos(angle) * len, 0.5 + std::sin(angle) * len,
                                   [&](int cx, int cy, double) {
                                     gain_offsets_.push_back(Cell{cx, cy});
                                     return true;
                                   });
      gain_ray_end_.push_back(gain_offsets_.size());
    }
  }
  // Distinct unknown cells: stamp a window of the sensor's reach around each viewpoint. Rays
  // overlap near the origin, so counting traversed cells would overweight the first metre; a
  // generation counter avoids clearing the window between viewpoints.
  const int r = static_cast<int>(std::ceil(params_.sensor_range / g.resolution)) + 1;
  const int side = 2 * r + 1;
  gain_stamp_.assign(static_cast<std::size_t>(side) * side, 0);
  gain_generation_ = 0;
  const int8_t* data = grid_->data.data();
  // A narrow frontier's gain counts only unknown cells within the bounding box of the known cells:
  // what lies beyond the mapped extent is as likely the outside of the building (behind a block
  // against its outer wall) as a room, and the few clear cells of a narrow frontier are found
  // beside such blocks as often as in doors.
  Cell known_lo{0, 0}, known_hi{g.width - 1, g.height - 1};
  if (std::any_of(frontiers.begin(), frontiers.end(), [](const Frontier& f) { return f.narrow && f.reachable; }))
    knownBox(known_lo, known_hi);
  // Only the gain of a reachable frontier that is not narrow stops at wall gaps.
  const bool any_closing =
      params_.gain_closes_gaps &&
      std::any_of(frontiers.begin(), frontiers.end(), [](const Frontier& f) { return f.reachable && !f.narrow; });
  if (any_closing)
  {
    walled_.resize(static_cast<std::size_t>(words_) * g.height);
    detail::closeWallGaps(free_.data(), unknown_.data(), g.width, g.height, words_,
                          static_cast<int>(std::floor(params_.gain_wall_gap / g.resolution + 1e-9)), walled_.data(),
                          wall_gap_scratch_);
  }
  for (Frontier& f : frontiers)
  {
    f.information_gain = 0.0;
    if (!f.reachable)
      continue;
    const uint32_t gen = ++gain_generation_;
    const Cell o = f.viewpoint_cell;
    const Cell lo = f.narrow ? known_lo : Cell{0, 0};
    const Cell hi = f.narrow ? known_hi : Cell{g.width - 1, g.height - 1};
    const bool closes_gaps = any_closing && !f.narrow;
    std::size_t count = 0;
    std::size_t i = 0;
    for (const std::size_t end : gain_ray_end_)
    {
      for (; i < end; ++i)
      {
        const int cx = o.x + gain_offsets_[i].x, cy = o.y + gain_offsets_[i].y;
        if (!g.contains(cx, cy))
          break;  // the ray leaves the grid
        const int8_t v = data[g.index(cx, cy)];
        if (thresholds_.isOccupied(v) || (closes_gaps && test(walled_, bit(cx, cy))))
          break;
        if (thresholds_.isUnknown(v) && cx >= lo.x && cy >= lo.y && cx <= hi.x && cy <= hi.y)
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
      }
      i = end;
    }
    f.information_gain = static_cast<double>(count);
  }
}

}  // namespace explorer_frontiers
