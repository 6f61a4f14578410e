#include "explorer_mapping/log_odds_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "explorer_core/ray_casting.h"

namespace explorer_mapping
{
namespace
{
constexpr double kScale = LogOddsMapper::kUnitsPerLogOdds;  // storage units per log-odds unit
constexpr double kMaxLogOdds = 30.0;
// Marks a cell that holds a return in the scan being integrated; below every clamped value.
constexpr int16_t kHitMark = std::numeric_limits<int16_t>::min();
// A return on a cell border is pushed this far [cells] along the beam into the cell beyond. Float
// ranges carry ~1e-7 relative error, i.e. ~1e-5 cells at 10 m; this is far above that and far
// below any sensor's accuracy (0.05 mm at 0.05 m cells).
constexpr double kBorderPush = 1e-3;
// Grid coordinates are clamped to this before conversion to int [cells].
constexpr double kCoordLimit = 1e8;

int16_t toUnits(double log_odds) { return static_cast<int16_t>(std::lround(log_odds * kScale)); }

int cellsOf(double length, double resolution) { return static_cast<int>(std::lround(length / resolution)); }

int floorClamped(double g) { return static_cast<int>(std::floor(std::clamp(g, -kCoordLimit, kCoordLimit))); }

// Liang-Barsky clipping of the segment (x0, y0)-(x1, y1) to [0, w] x [0, h]. Returns false when it
// misses the box; sets cut when the segment had to be shortened, end_cut when its end moved.
bool clipSegment(double& x0, double& y0, double& x1, double& y1, double w, double h, bool& cut, bool& end_cut)
{
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  double t0 = 0.0;
  double t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0, w - x0, y0, h - y0};
  for (int i = 0; i < 4; ++i)
  {
    if (p[i] == 0.0)
    {
      if (q[i] < 0.0)
        return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 > t1)
    return false;
  end_cut = t1 < 1.0;
  cut = end_cut || t0 > 0.0;
  const double sx = x0;
  const double sy = y0;
  x0 = sx + t0 * dx;
  y0 = sy + t0 * dy;
  x1 = sx + t1 * dx;
  y1 = sy + t1 * dy;
  return true;
}

// Cells to add below (lo) and above (hi) an axis of `size` cells that must reach need_lo cells
// further down and need_hi further up, with `margin` extra, never exceeding `max_size` in total.
void growAxis(long long size, long long need_lo, long long need_hi, long long margin, long long max_size, int& add_lo,
              int& add_hi)
{
  need_lo = std::max(0LL, need_lo);
  need_hi = std::max(0LL, need_hi);
  long long lo = need_lo > 0 ? need_lo + margin : 0;
  long long hi = need_hi > 0 ? need_hi + margin : 0;
  const long long allowed = std::max(0LL, max_size - size);
  if (lo + hi > allowed)
  {
    if (need_lo + need_hi <= allowed)
    {
      // Everything needed fits; share what is left of the margin.
      const long long spare = allowed - need_lo - need_hi;
      const int sides = (need_lo > 0 ? 1 : 0) + (need_hi > 0 ? 1 : 0);
      lo = need_lo > 0 ? need_lo + std::min(margin, spare / sides) : 0;
      hi = need_hi > 0 ? need_hi + std::min(margin, spare / sides) : 0;
    }
    else
    {
      lo = allowed * need_lo / (need_lo + need_hi);
      hi = allowed - lo;
    }
  }
  add_lo = static_cast<int>(lo);
  add_hi = static_cast<int>(hi);
}
}  // namespace

double logOdds(double p) { return std::log(p / (1.0 - p)); }
double probability(double log_odds) { return 1.0 - 1.0 / (1.0 + std::exp(log_odds)); }

bool MapperParams::validate(std::string* why) const
{
  std::ostringstream s;
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(resolution > 0.0) || !finite(resolution))
    s << "resolution " << resolution << " must be a positive number [m]";
  else if (!finite(log_odds_hit) || log_odds_hit * kScale < 1.0 || log_odds_hit > kMaxLogOdds)
    s << "log_odds_hit " << log_odds_hit << " must be in [0.001, " << kMaxLogOdds << "]";
  else if (!finite(log_odds_miss) || log_odds_miss * kScale > -1.0 || log_odds_miss < -kMaxLogOdds)
    s << "log_odds_miss " << log_odds_miss << " must be in [-" << kMaxLogOdds << ", -0.001]";
  else if (!finite(log_odds_min) || log_odds_min < -kMaxLogOdds || !(log_odds_min < log_odds_free))
    s << "log_odds_min " << log_odds_min << " must be in [-" << kMaxLogOdds << ", log_odds_free " << log_odds_free
      << ")";
  else if (!finite(log_odds_free) || !(log_odds_free < 0.0))
    s << "log_odds_free " << log_odds_free << " must be negative (unknown cells are at 0)";
  else if (!finite(log_odds_occupied) || !(log_odds_occupied > 0.0))
    s << "log_odds_occupied " << log_odds_occupied << " must be positive (unknown cells are at 0)";
  else if (!finite(log_odds_max) || log_odds_max > kMaxLogOdds || !(log_odds_max > log_odds_occupied))
    s << "log_odds_max " << log_odds_max << " must be in (log_odds_occupied " << log_odds_occupied << ", "
      << kMaxLogOdds << "]";
  else if (!finite(origin_x) || !finite(origin_y))
    s << "origin (" << origin_x << ", " << origin_y << ") must be finite [m]";
  else if (!finite(width) || cellsOf(width, resolution) < 1)
    s << "width " << width << " must be at least one cell (" << resolution << " m)";
  else if (!finite(height) || cellsOf(height, resolution) < 1)
    s << "height " << height << " must be at least one cell (" << resolution << " m)";
  else if (!finite(grow_margin) || grow_margin < 0.0)
    s << "grow_margin " << grow_margin << " must be >= 0 [m]";
  else if (!finite(max_size) || max_size < width || max_size < height || max_size / resolution > 1e5)
    s << "max_size " << max_size << " must be >= width " << width << " and height " << height
      << " and at most 100000 cells";
  else if (!finite(max_range) || max_range < 0.0)
    s << "max_range " << max_range << " must be >= 0 [m] (0: the scan's range_max)";
  else if (!finite(no_return_clear_range) || !(no_return_clear_range > 0.0))
    s << "no_return_clear_range " << no_return_clear_range << " must be positive [m]";
  else if (!finite(grazing_margin) || grazing_margin < 0.0 || grazing_margin > 10.0)
    s << "grazing_margin " << grazing_margin << " must be in [0, 10] [cells]";
  if (why)
    *why = s.str();
  return s.str().empty();
}

bool checkScan(const RangeScan& scan, std::string* why)
{
  std::ostringstream s;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_max))
    s << "angle_min " << scan.angle_min << " / angle_max " << scan.angle_max << " not finite";
  else if (!std::isfinite(scan.angle_increment) || scan.angle_increment == 0.0)
    s << "angle_increment " << scan.angle_increment << " must be finite and non-zero";
  else if (!std::isfinite(scan.range_min) || scan.range_min < 0.0)
    s << "range_min " << scan.range_min << " must be finite and >= 0";
  else if (!std::isfinite(scan.range_max) || !(scan.range_max > scan.range_min))
    s << "range_max " << scan.range_max << " must be finite and above range_min " << scan.range_min;
  else if (scan.ranges.empty())
    s << "no ranges";
  else
  {
    // Drivers set angle_max to the last beam (n = q + 1) or to the end of the field of view (n = q).
    const double q = (scan.angle_max - scan.angle_min) / scan.angle_increment;
    const long long n = static_cast<long long>(scan.ranges.size());
    const long long expected = std::llround(q) + 1;
    if (q < -1e-6 || (n != expected && n != expected - 1))
      s << scan.ranges.size() << " ranges do not match angle_min " << scan.angle_min << ", angle_max "
        << scan.angle_max << ", angle_increment " << scan.angle_increment << " (" << expected << " expected)";
  }
  if (why)
    *why = s.str();
  return s.str().empty();
}

void CellBox::add(int x, int y)
{
  if (empty())
  {
    min_x = max_x = x;
    min_y = max_y = y;
    return;
  }
  min_x = std::min(min_x, x);
  max_x = std::max(max_x, x);
  min_y = std::min(min_y, y);
  max_y = std::max(max_y, y);
}

void CellBox::add(const CellBox& b)
{
  if (b.empty())
    return;
  add(b.min_x, b.min_y);
  add(b.max_x, b.max_y);
}

LogOddsMapper::LogOddsMapper(const MapperParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("LogOddsMapper: " + why);
  hit_ = toUnits(params_.log_odds_hit);
  miss_ = toUnits(params_.log_odds_miss);
  min_ = toUnits(params_.log_odds_min);
  max_ = toUnits(params_.log_odds_max);
  occupied_ = toUnits(params_.log_odds_occupied);
  free_ = toUnits(params_.log_odds_free);
  max_cells_ = cellsOf(params_.max_size, params_.resolution);
  reset();
}

void LogOddsMapper::reset()
{
  geometry_ = explorer_core::GridGeometry{};
  geometry_.resolution = params_.resolution;
  geometry_.width = cellsOf(params_.width, params_.resolution);
  geometry_.height = cellsOf(params_.height, params_.resolution);
  geometry_.origin_x = params_.origin_x;
  geometry_.origin_y = params_.origin_y;
  origin_cells_x_ = 0;
  origin_cells_y_ = 0;
  scans_integrated_ = 0;
  cells_.assign(geometry_.size(), 0);
  dirty_ = CellBox{};
}

bool LogOddsMapper::loadPrior(const explorer_core::OccupancyGrid& prior, std::string* why, long long* dropped)
{
  std::string invalid;
  if (!prior.valid(&invalid))
  {
    if (why)
      *why = "prior map: " + invalid;
    return false;
  }
  const auto& pg = prior.geometry;
  if (std::abs(pg.resolution - params_.resolution) > 1e-6 * params_.resolution)
  {
    if (why)
      *why = "prior map: resolution " + std::to_string(pg.resolution) + " m differs from the mapper's resolution " +
             std::to_string(params_.resolution) + " m";
    return false;
  }
  // Cell centres of the prior's corner cells, in this map's continuous grid coordinates.
  const double gx0 = geometry_.worldToGridX(pg.origin_x + 0.5 * pg.resolution);
  const double gy0 = geometry_.worldToGridY(pg.origin_y + 0.5 * pg.resolution);
  if (params_.grow)
    ensureContains(gx0, gy0, gx0 + pg.width - 1, gy0 + pg.height - 1);
  // ensureContains() may have moved the origin: the prior's cells again, in the final lattice.
  const double fx0 = geometry_.worldToGridX(pg.origin_x + 0.5 * pg.resolution);
  const double fy0 = geometry_.worldToGridY(pg.origin_y + 0.5 * pg.resolution);
  const auto occupied = static_cast<int16_t>((static_cast<int>(occupied_) + max_) / 2);
  const auto free = static_cast<int16_t>((static_cast<int>(free_) + min_) / 2);
  long long outside = 0;
  for (int y = 0; y < pg.height; ++y)
    for (int x = 0; x < pg.width; ++x)
    {
      const int8_t v = prior.at(x, y);
      if (v != explorer_core::kOccupied && v != explorer_core::kFree)
        continue;
      const int cx = static_cast<int>(std::floor(fx0 + x));
      const int cy = static_cast<int>(std::floor(fy0 + y));
      if (!geometry_.contains(cx, cy))
      {
        ++outside;
        continue;
      }
      cells_[geometry_.index(cx, cy)] = v == explorer_core::kOccupied ? occupied : free;
      dirty_.add(cx, cy);
    }
  if (dropped)
    *dropped = outside;
  return true;
}

double LogOddsMapper::logOddsAt(int cx, int cy) const { return cells_[geometry_.index(cx, cy)] / kScale; }

int8_t LogOddsMapper::valueAt(int cx, int cy) const { return classify(cells_[geometry_.index(cx, cy)]); }

const std::vector<std::pair<double, double>>& LogOddsMapper::directions(const RangeScan& scan)
{
  if (dirs_.size() != scan.ranges.size() || dirs_angle_min_ != scan.angle_min ||
      dirs_increment_ != scan.angle_increment)
  {
    dirs_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < dirs_.size(); ++i)
    {
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      dirs_[i] = {std::cos(a), std::sin(a)};
    }
    dirs_angle_min_ = scan.angle_min;
    dirs_increment_ = scan.angle_increment;
  }
  return dirs_;
}

IntegrationStats LogOddsMapper::integrate(const explorer_core::Pose2D& sensor_pose, const RangeScan& scan)
{
  IntegrationStats stats;
  if (!explorer_core::isFinite(sensor_pose) || !checkScan(scan))
  {
    stats.invalid = static_cast<int>(scan.ranges.size());
    return stats;
  }
  const auto& dirs = directions(scan);
  const double c = std::cos(sensor_pose.yaw);
  const double s = std::sin(sensor_pose.yaw);
  const double inv_res = 1.0 / params_.resolution;
  const double use_max = params_.max_range > 0.0 ? std::min(params_.max_range, scan.range_max) : scan.range_max;
  const double clear_len = std::min(params_.no_return_clear_range, use_max);

  // Beam end points relative to the sensor [cells]; the grid may grow before they are placed.
  beams_.clear();
  double lo_x = 0.0, lo_y = 0.0, hi_x = 0.0, hi_y = 0.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
  {
    const double r = scan.ranges[i];
    double len;
    bool hit = false;
    if (std::isnan(r) || r < scan.range_min)
    {
      ++stats.invalid;
      continue;
    }
    if (r >= scan.range_max)  // +inf or a driver's "no return" at range_max
    {
      if (!params_.clear_no_return)
      {
        ++stats.no_return_skipped;
        continue;
      }
      len = clear_len;
      ++stats.no_return_cleared;
    }
    else if (r > use_max)
    {
      len = use_max;
      ++stats.truncated;
    }
    else
    {
      len = r;
      hit = true;
      ++stats.hits;
    }
    const double dx = c * dirs[i].first - s * dirs[i].second;
    const double dy = s * dirs[i].first + c * dirs[i].second;
    const double l = len * inv_res + (hit ? kBorderPush : 0.0);
    Beam b{dx * l, dy * l, hit, 0.0, 0.0, i, 0.0, 0.0, 0.0};
    lo_x = std::min(lo_x, b.gx1);
    lo_y = std::min(lo_y, b.gy1);
    hi_x = std::max(hi_x, b.gx1);
    hi_y = std::max(hi_y, b.gy1);
    beams_.push_back(b);
  }
  if (beams_.empty())
    return stats;
  if (params_.grazing_margin > 0.0)
    markGrazing(params_.grazing_margin);

  double gx0 = geometry_.worldToGridX(sensor_pose.x);
  double gy0 = geometry_.worldToGridY(sensor_pose.y);
  if (params_.grow)
  {
    const int w0 = geometry_.width;
    const int h0 = geometry_.height;
    ensureContains(gx0 + lo_x, gy0 + lo_y, gx0 + hi_x, gy0 + hi_y);
    stats.grew = geometry_.width != w0 || geometry_.height != h0;
    gx0 = geometry_.worldToGridX(sensor_pose.x);
    gy0 = geometry_.worldToGridY(sensor_pose.y);
  }

  const int w = geometry_.width;
  const int h = geometry_.height;
  const bool inside = gx0 + lo_x >= 0.0 && gy0 + lo_y >= 0.0 && gx0 + hi_x < w && gy0 + hi_y < h;
  int16_t* const cells = cells_.data();

  // Pass 1: place the beams (clipped to the grid) and mark the cells that hold a return.
  hit_cells_.clear();
  std::size_t kept = 0;
  for (Beam& b : beams_)
  {
    double x0 = gx0, y0 = gy0;
    b.gx1 += gx0;
    b.gy1 += gy0;
    if (!inside)
    {
      bool cut = false, end_cut = false;
      if (!clipSegment(x0, y0, b.gx1, b.gy1, w, h, cut, end_cut))
      {
        stats.clipped = true;
        continue;
      }
      stats.clipped = stats.clipped || cut;
      if (end_cut)
      {
        b.hit = false;
        b.keep = 0.0;  // its end is the map's edge, not the surface the grazing rule assumed
      }
    }
    b.gx0 = x0;
    b.gy0 = y0;
    const int ex = floorClamped(b.gx1);
    const int ey = floorClamped(b.gy1);
    dirty_.add(std::clamp(floorClamped(x0), 0, w - 1), std::clamp(floorClamped(y0), 0, h - 1));
    dirty_.add(std::clamp(ex, 0, w - 1), std::clamp(ey, 0, h - 1));
    if (b.hit && geometry_.contains(ex, ey))
    {
      int16_t& v = cells[geometry_.index(ex, ey)];
      if (v != kHitMark)
      {
        hit_cells_.emplace_back(geometry_.index(ex, ey), v);
        v = kHitMark;
      }
    }
    beams_[kept++] = b;
  }
  beams_.resize(kept);

  // Pass 2: clear along every beam. Marked cells (and cells already at the lower clamp) fail v > lo.
  const unsigned uw = static_cast<unsigned>(w);
  const unsigned uh = static_cast<unsigned>(h);
  const int16_t miss = miss_;
  const int16_t lo = min_;
  auto clear = [cells, uw, uh, miss, lo](int cx, int cy, double) {
    if (static_cast<unsigned>(cx) < uw && static_cast<unsigned>(cy) < uh)
    {
      int16_t& v = cells[static_cast<std::size_t>(cy) * uw + static_cast<unsigned>(cx)];
      if (v > lo)
        v = static_cast<int16_t>(std::max(v + miss, static_cast<int>(lo)));
    }
    return true;
  };
  // The last stretch of a grazing beam (Beam::keep): a cell that the surface through the beam's
  // return crosses by more than kCrossing cells holds part of the surface and gets no miss; the
  // others (the free cells in front of a wall whose face lies on a cell border among them) do.
  constexpr double kCrossing = 0.1;
  for (const Beam& b : beams_)
  {
    if (!(b.keep > 0.0))
    {
      explorer_core::traverseCells(b.gx0, b.gy0, b.gx1, b.gy1, clear);
      continue;
    }
    const double ux = b.gx1 - b.gx0, uy = b.gy1 - b.gy0;
    const double len = std::hypot(ux, uy);
    const double f = len > b.keep ? (len - b.keep) / len : 0.0;
    if (f > 0.0)
      explorer_core::traverseCells(b.gx0, b.gy0, b.gx0 + f * ux, b.gy0 + f * uy, clear);
    // Signed distance (towards the sensor) of a cell's farthest corner from the surface line.
    const double half = 0.5 * (std::abs(b.nx) + std::abs(b.ny));
    const double px = b.gx1, py = b.gy1, nx = b.nx, ny = b.ny;
    auto clear_unless_crossed = [&clear, px, py, nx, ny, half](int cx, int cy, double d) {
      const double far = nx * (cx + 0.5 - px) + ny * (cy + 0.5 - py) - half;
      return far < -kCrossing ? true : clear(cx, cy, d);
    };
    explorer_core::traverseCells(b.gx0 + f * ux, b.gy0 + f * uy, b.gx1, b.gy1, clear_unless_crossed);
  }

  // Pass 3: one hit per marked cell.
  for (const auto& hc : hit_cells_)
    cells[hc.first] = static_cast<int16_t>(std::min(hc.second + hit_, static_cast<int>(max_)));
  if (!beams_.empty())
    ++scans_integrated_;
  return stats;
}

void LogOddsMapper::markGrazing(double margin)
{
  // Returns off the line of their neighbours by more than this are on another surface [cells].
  constexpr double kLineTolerance = 1.0;
  constexpr double kMaxSinGrazing = 0.5;
  for (std::size_t k = 1; k + 1 < beams_.size(); ++k)
  {
    Beam& b = beams_[k];
    const Beam& p = beams_[k - 1];
    const Beam& n = beams_[k + 1];
    if (!b.hit || !p.hit || !n.hit || p.index + 1 != b.index || b.index + 1 != n.index)
      continue;
    // The surface's direction t from the neighbours' returns, and the three on one line.
    const double tx = n.gx1 - p.gx1, ty = n.gy1 - p.gy1;
    const double t = std::hypot(tx, ty);
    if (!(t > 1e-9) || std::abs(tx * (b.gy1 - p.gy1) - ty * (b.gx1 - p.gx1)) / t > kLineTolerance)
      continue;
    // The beam (from the sensor, at the origin of the relative end points) against the surface.
    const double len = std::hypot(b.gx1, b.gy1);
    if (!(len > 0.0))
      continue;
    const double sin_a = std::abs(b.gx1 * ty - b.gy1 * tx) / (len * t);
    const double cos_a = std::abs(b.gx1 * tx + b.gy1 * ty) / (len * t);
    // Only shallow returns (a < 30 degrees), whose range noise moves them little across the surface.
    if (sin_a > kMaxSinGrazing)
      continue;
    // margin / tan(a), never more than half the beam (a beam along the surface keeps half).
    b.keep = cos_a * margin >= 0.5 * len * sin_a ? 0.5 * len : margin * cos_a / sin_a;
    // The surface's normal, towards the sensor (at the origin of the relative end points).
    b.nx = -ty / t;
    b.ny = tx / t;
    if (b.nx * b.gx1 + b.ny * b.gy1 > 0.0)
    {
      b.nx = -b.nx;
      b.ny = -b.ny;
    }
  }
}

void LogOddsMapper::readRegion(const CellBox& box, std::vector<int16_t>& out) const
{
  out.clear();
  if (box.empty())
    return;
  const int bw = box.max_x - box.min_x + 1;
  const int bh = box.max_y - box.min_y + 1;
  out.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), 0);
  const int x0 = std::max(box.min_x, 0);
  const int x1 = std::min(box.max_x, geometry_.width - 1);
  if (x0 > x1)
    return;
  for (int y = std::max(box.min_y, 0); y <= std::min(box.max_y, geometry_.height - 1); ++y)
  {
    const int16_t* src = cells_.data() + geometry_.index(x0, y);
    std::copy(src, src + (x1 - x0 + 1),
              out.begin() + static_cast<std::ptrdiff_t>(y - box.min_y) * bw + (x0 - box.min_x));
  }
}

void LogOddsMapper::ensureContains(double gx_min, double gy_min, double gx_max, double gy_max)
{
  const long long need_left = -static_cast<long long>(floorClamped(gx_min));
  const long long need_bottom = -static_cast<long long>(floorClamped(gy_min));
  const long long need_right = static_cast<long long>(floorClamped(gx_max)) - geometry_.width + 1;
  const long long need_top = static_cast<long long>(floorClamped(gy_max)) - geometry_.height + 1;
  if (need_left <= 0 && need_bottom <= 0 && need_right <= 0 && need_top <= 0)
    return;
  const long long margin = cellsOf(params_.grow_margin, params_.resolution);
  int left, right, bottom, top;
  growAxis(geometry_.width, need_left, need_right, margin, max_cells_, left, right);
  growAxis(geometry_.height, need_bottom, need_top, margin, max_cells_, bottom, top);
  if (left + right + bottom + top > 0)
    resize(left, bottom, right, top);
}

void LogOddsMapper::resize(int add_left, int add_bottom, int add_right, int add_top)
{
  explorer_core::GridGeometry g = geometry_;
  g.width += add_left + add_right;
  g.height += add_bottom + add_top;
  origin_cells_x_ -= add_left;
  origin_cells_y_ -= add_bottom;
  // From the configured origin by whole cells, so the lattice never drifts.
  g.origin_x = params_.origin_x + origin_cells_x_ * params_.resolution;
  g.origin_y = params_.origin_y + origin_cells_y_ * params_.resolution;
  std::vector<int16_t> grown(g.size(), 0);
  for (int y = 0; y < geometry_.height; ++y)
  {
    const auto src = cells_.begin() + static_cast<std::ptrdiff_t>(geometry_.index(0, y));
    std::copy(src, src + geometry_.width, grown.begin() + static_cast<std::ptrdiff_t>(g.index(add_left, y + add_bottom)));
  }
  cells_.swap(grown);
  geometry_ = g;
  if (!dirty_.empty())
  {
    dirty_.min_x += add_left;
    dirty_.max_x += add_left;
    dirty_.min_y += add_bottom;
    dirty_.max_y += add_bottom;
  }
}

explorer_core::OccupancyGrid LogOddsMapper::exportGrid()
{
  explorer_core::OccupancyGrid out;
  exportInto(out);
  return out;
}

CellBox LogOddsMapper::exportInto(explorer_core::OccupancyGrid& out)
{
  const auto& g = geometry_;
  const auto& o = out.geometry;
  CellBox box = dirty_;
  if (o.width != g.width || o.height != g.height || o.resolution != g.resolution || o.origin_x != g.origin_x ||
      o.origin_y != g.origin_y || out.data.size() != g.size())
  {
    out.geometry = g;
    out.data.resize(g.size());
    box = CellBox{0, 0, g.width - 1, g.height - 1};
  }
  if (!box.empty())
  {
    for (int y = box.min_y; y <= box.max_y; ++y)
    {
      const int16_t* src = cells_.data() + g.index(box.min_x, y);
      int8_t* dst = out.data.data() + g.index(box.min_x, y);
      const int n = box.max_x - box.min_x + 1;
      for (int i = 0; i < n; ++i)
        dst[i] = classify(src[i]);
    }
  }
  dirty_ = CellBox{};
  return box;
}

}  // namespace explorer_mapping
