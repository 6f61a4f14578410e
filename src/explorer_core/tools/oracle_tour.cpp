#include "oracle_tour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "explorer_core/bit_rows.h"
#include "explorer_core/grid_search.h"

namespace explorer_core
{
namespace oracle
{
namespace
{
/// The seeable cells a viewpoint sees, as the non-zero 64-cell words of the packed grid
/// (word index = row * words_per_row + column / 64): compact for the few rows a view spans.
struct View
{
  std::vector<uint32_t> word;
  std::vector<uint64_t> bits;
};

/// Cell index of bit b of packed word w (w = row * words + column / 64): row * words * 64 + column.
inline std::size_t bitCell(uint32_t w, int b) { return static_cast<std::size_t>(w) * 64 + static_cast<std::size_t>(b); }

class Cover
{
public:
  Cover(std::size_t words) : uncovered_(words, 0), count_(words * 64, 0) {}
  std::vector<uint64_t>& uncovered() { return uncovered_; }
  long gain(const View& v) const
  {
    long g = 0;
    for (std::size_t i = 0; i < v.word.size(); ++i)
      g += __builtin_popcountll(v.bits[i] & uncovered_[v.word[i]]);
    return g;
  }
  /// Adds a view; returns the cells it newly covers.
  long add(const View& v)
  {
    long g = 0;
    for (std::size_t i = 0; i < v.word.size(); ++i)
    {
      g += __builtin_popcountll(v.bits[i] & uncovered_[v.word[i]]);
      uncovered_[v.word[i]] &= ~v.bits[i];
      forEachBit(v, i, [&](std::size_t cell) { ++count_[cell]; });
    }
    return g;
  }
  /// Cells only this (added) view covers: what removing it loses.
  long unique(const View& v) const
  {
    long u = 0;
    for (std::size_t i = 0; i < v.word.size(); ++i)
      forEachBit(v, i, [&](std::size_t cell) { u += count_[cell] == 1; });
    return u;
  }
  void remove(const View& v)
  {
    for (std::size_t i = 0; i < v.word.size(); ++i)
      forEachBit(v, i, [&](std::size_t cell) {
        if (--count_[cell] == 0)
          uncovered_[v.word[i]] |= uint64_t{1} << (cell & 63);
      });
  }

private:
  template <class F>
  static void forEachBit(const View& v, std::size_t i, F&& f)
  {
    for (uint64_t b = v.bits[i]; b; b &= b - 1)
      f(bitCell(v.word[i], __builtin_ctzll(b)));
  }
  std::vector<uint64_t> uncovered_;
  std::vector<uint16_t> count_;  ///< per cell: added views that see it (saturation is out of reach: views < 65536)
};
}  // namespace

bool Params::validate(std::string* why) const
{
  auto bad = [&](const char* name, double v, const char* rule) {
    if (why)
    {
      std::ostringstream s;
      s << "oracle: " << name << " = " << v << ": " << rule;
      *why = s.str();
    }
    return false;
  };
  if (!(robot_radius >= 0.0))
    return bad("robot_radius", robot_radius, "must be >= 0");
  if (!(range > 0.0))
    return bad("range", range, "must be > 0");
  if (!(fov_deg > 0.0 && fov_deg <= 360.0))
    return bad("fov_deg", fov_deg, "must be in (0, 360]");
  if (!(step > 0.0))
    return bad("step", step, "must be > 0");
  if (!(share > 0.0 && share <= 1.0))
    return bad("share", share, "must be in (0, 1]");
  if (!(speed > 0.0))
    return bad("speed", speed, "must be > 0");
  return true;
}

std::vector<float> geodesicDistances(const cv::Mat& passable, const Cell& source, double max_cells)
{
  const int w = passable.cols, h = passable.rows;
  std::vector<float> dist(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity());
  if (source.x < 0 || source.y < 0 || source.x >= w || source.y >= h || !passable.at<uint8_t>(source.y, source.x))
    return dist;
  struct Move
  {
    int dx, dy;
    float cost;
    int ax, ay, bx, by;  ///< cells the segment passes between the ends (knight moves), relative
  };
  std::vector<Move> moves;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
    {
      const int adx = std::abs(dx), ady = std::abs(dy);
      if ((adx == 0 && ady == 0) || adx + ady > 3 || (adx == 2 && ady == 2) || (adx == 2 && ady == 0) ||
          (adx == 0 && ady == 2))
        continue;
      Move m{dx, dy, static_cast<float>(std::hypot(dx, dy)), 0, 0, 0, 0};
      const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
      if (adx == 1 && ady == 2)
      {
        m.ax = 0, m.ay = sy, m.bx = sx, m.by = sy;  // (0,0)->(1,2) crosses (0,1) and (1,1)
      }
      else if (adx == 2 && ady == 1)
      {
        m.ax = sx, m.ay = 0, m.bx = sx, m.by = sy;
      }
      else
      {
        m.ax = m.bx = dx;  // one-cell moves: the end cell itself
        m.ay = m.by = dy;
      }
      moves.push_back(m);
    }
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = source.y * w + source.x;
  dist[s] = 0.0f;
  open.push({0.0f, s});
  const uint8_t* p = passable.ptr<uint8_t>(0);
  const bool continuous = passable.isContinuous();
  auto ok = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && (continuous ? p[y * w + x] : passable.at<uint8_t>(y, x)) != 0;
  };
  while (!open.empty())
  {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i])
      continue;
    const int x = i % w, y = i / w;
    for (const Move& m : moves)
    {
      const int nx = x + m.dx, ny = y + m.dy;
      if (!ok(nx, ny) || !ok(x + m.ax, y + m.ay) || !ok(x + m.bx, y + m.by))
        continue;
      const int j = ny * w + nx;
      const float nd = d + m.cost;
      if (nd < dist[j] && nd <= max_cells)
      {
        dist[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return dist;
}

namespace
{
/// The tour under construction: its stops (view ids, the start's view 0 first), the legs' samples
/// and the cover of all their views, kept in step so that a move can be tried and undone.
class TourState
{
public:
  TourState(const OccupancyGrid& world, const seeable::Component& component, const Params& params,
            std::vector<Cell>& cells, std::vector<View>& views, const std::vector<uint64_t>& target,
            const cv::Mat& blocked)
    : g_(world.geometry), params_(params), cells_(cells), views_(views), target_(target), blocked_(blocked),
      words_(packedWords(g_.width)), cover_(target.size()), angles_(seeable::denseAngles(params.range, g_.resolution))
  {
    cover_.uncovered() = target;
    passable_.assign(g_.size(), 0);
    for (int r = 0; r < g_.height; ++r)
      for (int col = 0; col < g_.width; ++col)
        passable_[g_.index(col, r)] = component.centres.at<uint8_t>(r, col) != 0;
    centres_ = component.centres;
    sample_every_ = std::max(1, static_cast<int>(std::lround(kSampleSpacing / g_.resolution)));
  }

  long seen() const { return seen_; }
  const std::vector<int>& stops() const { return stops_; }
  Cover& cover() { return cover_; }

  /// Geodesic distance [m] between two views' cells (16-neighbour Dijkstra). A field costs one
  /// pass over the grid and is large, so what is kept of it is the distances from its source to
  /// the tour's stops and to every candidate, not the field.
  double dist(int a, int b)
  {
    if (a == b)
      return 0.0;
    const auto key = std::minmax(a, b);
    auto it = dist_.find(key);
    if (it != dist_.end())
      return it->second;
    fromSource(a, &b);
    return dist_[key];
  }
  /// Distances [m] from a view's cell to every candidate's (ids 0 .. candidates - 1), one field each.
  const std::vector<float>& toCandidates(int v)
  {
    auto it = to_candidates_.find(v);
    return it != to_candidates_.end() ? it->second : fromSource(v, nullptr);
  }

  double length()
  {
    double len = 0.0;
    for (std::size_t i = 1; i < stops_.size(); ++i)
      len += dist(stops_[i - 1], stops_[i]);
    return len;
  }

  /// Makes `stops` the tour: views of stops and of the legs' samples enter or leave the cover.
  void set(const std::vector<int>& stops)
  {
    std::map<int, int> want_stops;
    std::map<std::pair<int, int>, int> want_legs;
    for (std::size_t i = 0; i < stops.size(); ++i)
    {
      ++want_stops[stops[i]];
      if (i > 0)
        ++want_legs[std::minmax(stops[i - 1], stops[i])];
    }
    // Removals first, then additions, so seen_ stays the exact count of covered target cells.
    for (auto it = in_stops_.begin(); it != in_stops_.end();)
    {
      if (!want_stops.count(it->first))
      {
        for (int k = 0; k < it->second; ++k)
          removeView(it->first);
        it = in_stops_.erase(it);
      }
      else
        ++it;
    }
    for (auto it = in_legs_.begin(); it != in_legs_.end();)
    {
      if (!want_legs.count(it->first))
      {
        for (int k = 0; k < it->second; ++k)
          removeView(legView(it->first.first, it->first.second));
        it = in_legs_.erase(it);
      }
      else
        ++it;
    }
    for (const auto& [v, n] : want_stops)
      for (int k = in_stops_[v]; k < n; ++k)
      {
        addView(v);
        ++in_stops_[v];
      }
    for (const auto& [leg, n] : want_legs)
      for (int k = in_legs_[leg]; k < n; ++k)
      {
        addView(legView(leg.first, leg.second));
        ++in_legs_[leg];
      }
    stops_ = stops;
  }

  /// The view of a leg: what is seen from cells every kSampleSpacing along the shortest grid path
  /// between two stops' cells (explorer_core::shortestGridPath), as one union, cached per leg:
  /// what the robot sees while it drives the leg.
  int legView(int a, int b)
  {
    const auto key = std::minmax(a, b);
    auto it = legs_.find(key);
    if (it != legs_.end())
      return it->second;
    const std::vector<Cell> path = shortestGridPath(g_, passable_, cells_[key.first], cells_[key.second]);
    if (scratch_.empty())
      scratch_.assign(target_.size(), 0);
    touched_.clear();
    for (std::size_t i = sample_every_; i + 1 < path.size(); i += sample_every_)
    {
      // Neighbouring legs share cells (a moved stop keeps most of its legs' path): sample views
      // are kept, up to kMaxSampleViews of them (about 10 KB each).
      const std::size_t idx = g_.index(path[i]);
      auto s = samples_.find(idx);
      if (s == samples_.end() && samples_.size() < kMaxSampleViews)
        s = samples_.emplace(idx, scan(path[i])).first;
      if (s == samples_.end())
      {
        accumulate(path[i]);
        continue;
      }
      const View& v = s->second;
      for (std::size_t w = 0; w < v.word.size(); ++w)
      {
        if (!scratch_[v.word[w]])
          touched_.push_back(v.word[w]);
        scratch_[v.word[w]] |= v.bits[w];
      }
    }
    views_.push_back(extract());
    return legs_.emplace(key, static_cast<int>(views_.size()) - 1).first->second;
  }

  /// The view from one cell (in a scratch of its own: a leg's union may be under way in the other).
  View scan(const Cell& c)
  {
    scratch_.swap(scan_scratch_);
    touched_.swap(scan_touched_);
    accumulate(c);
    View v = extract();
    scratch_.swap(scan_scratch_);
    touched_.swap(scan_touched_);
    return v;
  }
  long scans() const { return scans_; }

  /// Views 0 .. n - 1 are the candidates (the start's first), those toCandidates() measures to.
  void registerCandidates(int n)
  {
    n_candidates_ = n;
  }

private:
  void accumulate(const Cell& c)
  {
    if (scratch_.empty())
      scratch_.assign(target_.size(), 0);
    seeable::scanFree(g_, blocked_, g_.cellCenterX(c.x), g_.cellCenterY(c.y), 0.0, angles_, params_.range,
                      [&](int cx, int cy) {
                        const uint32_t wi = static_cast<uint32_t>(cy * words_ + (cx >> 6));
                        if (!scratch_[wi])
                          touched_.push_back(wi);
                        scratch_[wi] |= uint64_t{ 1 } << (cx & 63);
                      });
    ++scans_;
  }
  View extract()
  {
    if (scratch_.empty())
      scratch_.assign(target_.size(), 0);
    View view;
    std::sort(touched_.begin(), touched_.end());
    for (const uint32_t wi : touched_)
    {
      const uint64_t b = scratch_[wi] & target_[wi];
      scratch_[wi] = 0;
      if (b)
      {
        view.word.push_back(wi);
        view.bits.push_back(b);
      }
    }
    touched_.clear();
    return view;
  }
  /// One Dijkstra from v: distances to the candidates (kept) and to the stops and *also (cached).
  const std::vector<float>& fromSource(int v, const int* also)
  {
    const std::vector<float> f = geodesicDistances(centres_, cells_[v]);
    for (const int s : stops_)
      dist_[std::minmax(v, s)] = f[g_.index(cells_[s])] * g_.resolution;
    if (also)
      dist_[std::minmax(v, *also)] = f[g_.index(cells_[*also])] * g_.resolution;
    std::vector<float> to(n_candidates_);
    for (int u = 0; u < n_candidates_; ++u)
      to[u] = f[g_.index(cells_[u])] * static_cast<float>(g_.resolution);
    return to_candidates_[v] = std::move(to);
  }
  static constexpr double kSampleSpacing = 0.25;  ///< [m] between the scans along a leg (the seeable poses' step)
  void addView(int v) { seen_ += cover_.add(views_[v]); }
  void removeView(int v)
  {
    seen_ -= cover_.unique(views_[v]);
    cover_.remove(views_[v]);
  }

  const GridGeometry& g_;
  Params params_;
  std::vector<Cell>& cells_;
  std::vector<View>& views_;
  const std::vector<uint64_t>& target_;
  const cv::Mat& blocked_;
  int words_;
  Cover cover_;
  std::vector<double> angles_;
  std::vector<uint8_t> passable_;
  cv::Mat centres_;
  int sample_every_{1};
  long seen_{0};
  std::vector<int> stops_;
  std::map<int, int> in_stops_;
  std::map<std::pair<int, int>, int> in_legs_;
  std::map<std::pair<int, int>, int> legs_;
  long scans_{0};
  static constexpr std::size_t kMaxSampleViews = 20000;
  std::unordered_map<std::size_t, View> samples_;
  std::map<std::pair<int, int>, double> dist_;
  std::unordered_map<int, std::vector<float>> to_candidates_;
  int n_candidates_{0};
  std::vector<uint64_t> scratch_, scan_scratch_;
  std::vector<uint32_t> touched_, scan_touched_;
};
}  // namespace

bool planTour(const OccupancyGrid& world, const seeable::Component& component, const cv::Mat& seeable_mask,
              double x, double y, const Params& params, Tour& tour, std::string& error)
{
  if (!params.validate(&error))
    return false;
  const GridGeometry& g = world.geometry;
  const Cell start = g.worldToCell(x, y);
  if (!g.contains(start) || !component.centres.at<uint8_t>(start.y, start.x))
  {
    std::ostringstream s;
    s << "oracle: start (" << x << ", " << y << ") is not a reachable centre of the component";
    error = s.str();
    return false;
  }
  if (seeable_mask.rows != g.height || seeable_mask.cols != g.width)
  {
    error = "oracle: the seeable mask's size differs from the world's";
    return false;
  }
  tour = Tour();
  const auto t_begin = std::chrono::steady_clock::now();
  const int words = packedWords(g.width);
  const std::size_t total_words = static_cast<std::size_t>(words) * g.height;
  std::vector<uint64_t> target(total_words, 0);
  for (int r = 0; r < g.height; ++r)
  {
    const uint8_t* row = seeable_mask.ptr<uint8_t>(r);
    for (int c = 0; c < g.width; ++c)
      if (row[c])
        target[static_cast<std::size_t>(r) * words + (c >> 6)] |= uint64_t{ 1 } << (c & 63);
  }
  tour.seeable = cv::countNonZero(seeable_mask);
  const long needed = static_cast<long>(std::ceil(params.share * static_cast<double>(tour.seeable) - 1e-9));

  // The views: the start's (id 0), then the lattice's (the start's block holds a candidate too).
  const cv::Mat blocked = seeable::blockedMask(world);
  const int k = std::max(1, static_cast<int>(std::lround(params.step / g.resolution)));
  std::vector<Cell> cells{ start };
  for (const Cell& c : seeable::blockPoses(component, k))
    cells.push_back(c);
  std::vector<View> views;
  TourState st(world, component, params, cells, views, target, blocked);
  const int n_candidates = static_cast<int>(cells.size());
  for (int v = 0; v < n_candidates; ++v)
    views.push_back(st.scan(cells[v]));
  st.registerCandidates(n_candidates);
  tour.candidates = n_candidates - 1;
  const auto t_views = std::chrono::steady_clock::now();
  tour.views_seconds = std::chrono::duration<double>(t_views - t_begin).count();

  // 1. Lazy greedy set cover of the viewpoints alone: a view's gain only shrinks as others are
  //    added, so a stale gain is an upper bound and only the top of the queue needs a fresh count.
  Cover greedy(total_words);
  greedy.uncovered() = target;
  long seen = greedy.add(views[0]);
  std::vector<int> chosen{ 0 };
  std::priority_queue<std::pair<long, int>> queue;
  for (int v = 1; v < n_candidates; ++v)
    queue.push({ static_cast<long>(views[v].word.size()) * 64, v });
  while (seen < needed && !queue.empty())
  {
    const int v = queue.top().second;
    queue.pop();
    const long gain = greedy.gain(views[v]);
    if (gain <= 0)
      continue;
    if (!queue.empty() && gain < queue.top().first)
    {
      queue.push({ gain, v });
      continue;
    }
    seen += greedy.add(views[v]);
    chosen.push_back(v);
  }

  // 2. An open tour through them (nearest neighbour, 2-opt, Or-opt) on geodesic distances.
  auto improved = [&](std::vector<int> stops) {
    const int n = static_cast<int>(stops.size());
    std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j)
        d[i][j] = d[j][i] = st.dist(stops[i], stops[j]);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i)
      order[i] = i;
    improveOpenTour(order, d);
    std::vector<int> out;
    for (const int i : order)
      out.push_back(stops[i]);
    return out;
  };
  {
    const int n = static_cast<int>(chosen.size());
    std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j)
        d[i][j] = d[j][i] = st.dist(chosen[i], chosen[j]);
    const std::vector<int> order = nearestNeighbourTour(d, 0);
    std::vector<int> stops;
    for (const int i : order)
      stops.push_back(chosen[i]);
    st.set(improved(stops));
  }

  // 3. Local search on the tour, with what the robot sees along the legs counted: drop a stop
  //    (the one that saves most first), move a stop to a candidate that costs less to visit, and
  //    re-improve the order; each move is kept only while the share stays seen.
  const double eps = 1e-6;
  constexpr int kBisectTries = 8;
  for (int pass = 0; pass < 20; ++pass)
  {
    bool changed = false;
    // Drops.
    for (bool dropped = true; dropped;)
    {
      dropped = false;
      const std::vector<int> cur = st.stops();
      std::vector<std::pair<double, int>> savings;
      for (int p = 1; p < static_cast<int>(cur.size()); ++p)
      {
        const bool last = p + 1 == static_cast<int>(cur.size());
        const double in = st.dist(cur[p - 1], cur[p]);
        const double s = last ? in : in + st.dist(cur[p], cur[p + 1]) - st.dist(cur[p - 1], cur[p + 1]);
        savings.push_back({ s, p });
      }
      std::sort(savings.rbegin(), savings.rend());
      for (const auto& [s, p] : savings)
      {
        std::vector<int> next = cur;
        next.erase(next.begin() + p);
        st.set(next);
        if (st.seen() >= needed)
        {
          dropped = changed = true;
          break;
        }
        st.set(cur);
      }
    }
    // Moves: stop v between prev and next costs L = d(prev, v) + d(v, next) (d(prev, v) when it
    // ends the tour); a candidate u with d(prev, u) + d(u, next) < L is tried, cheapest first.
    for (int p = 1; p < static_cast<int>(st.stops().size()); ++p)
    {
      const std::vector<int> cur = st.stops();
      const int prev = cur[p - 1], v = cur[p];
      const bool last = p + 1 == static_cast<int>(cur.size());
      const int next = last ? -1 : cur[p + 1];
      const double L = st.dist(prev, v) + (last ? 0.0 : st.dist(v, next));
      const std::vector<float> fp = st.toCandidates(prev);
      std::vector<std::pair<double, int>> cheaper;
      {
        const std::vector<float> fn_copy = last ? std::vector<float>() : st.toCandidates(next);
        const std::vector<float>* fn = last ? nullptr : &fn_copy;
        for (int u = 1; u < n_candidates; ++u)
        {
          const double cost = fp[u] + (fn ? (*fn)[u] : 0.0f);
          if (cost < L - eps && u != v)
            cheaper.push_back({ cost, u });
        }
      }
      std::sort(cheaper.begin(), cheaper.end());
      if (cheaper.empty())
        continue;
      // Without v and its two legs (what the new legs would add is left out: a sufficient test).
      std::vector<int> without = cur;
      without.erase(without.begin() + p);
      st.set(without);
      bool moved = false;
      auto tryMove = [&](int u) {
        std::vector<int> next_stops = without;
        next_stops.insert(next_stops.begin() + p, u);
        st.set(next_stops);
        if (st.seen() >= needed)
          return true;
        st.set(without);
        return false;
      };
      // Cheapest first, where u's view alone makes up for v and its legs; then, as the new legs
      // see much of what the old ones did, a bisection over the cheaper ones in full (a cheaper
      // candidate is nearer prev and next, so it tends to see less: roughly monotone).
      for (const auto& [cost, u] : cheaper)
        if (st.seen() + st.cover().gain(views[u]) >= needed && tryMove(u))
        {
          moved = changed = true;
          break;
        }
      if (!moved)
      {
        int lo = 0, hi = static_cast<int>(cheaper.size()) - 1, best = -1;
        for (int tries = 0; lo <= hi && tries < kBisectTries; ++tries)
        {
          const int mid = (lo + hi) / 2;
          if (tryMove(cheaper[mid].second))
          {
            best = mid;
            st.set(without);
            hi = mid - 1;
          }
          else
            lo = mid + 1;
        }
        if (best >= 0 && tryMove(cheaper[best].second))
          moved = changed = true;
      }
      if (!moved)
        st.set(cur);
    }
    // Re-order.
    {
      const std::vector<int> cur = st.stops();
      const double before = st.length();
      const std::vector<int> next = improved(cur);
      st.set(next);
      if (st.seen() < needed || st.length() > before - eps)
        st.set(cur);
      else
        changed = true;
    }
    if (!changed)
      break;
  }

  tour.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_views).count();
  tour.scans = static_cast<int>(st.scans());
  tour.seen = st.seen();
  tour.reached = tour.seen >= needed;
  const std::vector<int>& stops = st.stops();
  for (std::size_t i = 0; i < stops.size(); ++i)
  {
    tour.viewpoints.push_back(cells[stops[i]]);
    if (i > 0)
      tour.legs.push_back(st.dist(stops[i - 1], stops[i]));
  }
  tour.length = st.length();
  tour.time = tour.length / params.speed;
  return true;
}

}  // namespace oracle
}  // namespace explorer_core
