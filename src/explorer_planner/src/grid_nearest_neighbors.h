// Exact nearest neighbours under OMPL's (non-metric, asymmetric) Dubins distance. Internal header.
#pragma once

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace explorer_planner
{
namespace detail
{
/// Area [m] and bucket size [m] used by the next GridNearestNeighbors constructed on this thread
/// (OMPL builds the structure through a default constructor, see RRTstar::setNearestNeighbors).
struct NnLayout
{
  double origin_x{0.0}, origin_y{0.0};
  double width{1.0}, height{1.0};
  double bucket{0.5};
};
inline thread_local NnLayout nn_layout;

/**
 * OMPL picks NearestNeighborsSqrtApprox for a non-metric space (a linear scan of a sqrt(n) subset),
 * which returns poor neighbours. A Dubins curve is never shorter than the straight segment, so the
 * Euclidean distance of positions is a lower bound of distFun_(node, query): positions are bucketed
 * in a dense grid over the map, buckets are visited in rings of growing distance, a point is only
 * measured when its Euclidean distance beats the k-th best Dubins distance, and the search stops
 * when a ring's lower bound does. The results are exact and sorted.
 * T is RRTstar's Motion*, whose public member `state` is an SE2 state.
 */
template <typename T>
class GridNearestNeighbors : public ompl::NearestNeighbors<T>
{
public:
  GridNearestNeighbors() : layout_(nn_layout)
  {
    nx_ = std::max(1, static_cast<int>(std::ceil(layout_.width / layout_.bucket)));
    ny_ = std::max(1, static_cast<int>(std::ceil(layout_.height / layout_.bucket)));
    buckets_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  }

  bool reportsSortedResults() const override { return true; }
  void clear() override
  {
    for (auto& b : buckets_)
      b.clear();
    size_ = 0;
  }
  void add(const T& data) override
  {
    const Key k = keyOf(data);
    buckets_[index(k.first, k.second)].push_back(data);
    if (size_ == 0)
      min_x_ = max_x_ = k.first, min_y_ = max_y_ = k.second;
    min_x_ = std::min(min_x_, k.first);
    max_x_ = std::max(max_x_, k.first);
    min_y_ = std::min(min_y_, k.second);
    max_y_ = std::max(max_y_, k.second);
    ++size_;
  }
  bool remove(const T& data) override
  {
    const Key k = keyOf(data);
    auto& v = buckets_[index(k.first, k.second)];
    auto pos = std::find(v.begin(), v.end(), data);
    if (pos == v.end())
      return false;
    v.erase(pos);
    --size_;
    return true;
  }
  T nearest(const T& data) const override
  {
    std::vector<T> nbh;
    nearestK(data, 1, nbh);
    if (nbh.empty())
      throw ompl::Exception("GridNearestNeighbors: no elements");
    return nbh.front();
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override
  {
    nbh.clear();
    if (k == 0 || size_ == 0)
      return;
    using Entry = std::pair<double, T>;
    auto cmp = [](const Entry& a, const Entry& b) { return a.first < b.first; };
    std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> best(cmp);  // max-heap of the k best
    const Key q = keyOf(data);
    const double qx = xOf(data), qy = yOf(data);
    const int max_ring = maxRing(q);
    for (int ring = 0; ring <= max_ring; ++ring)
    {
      if (best.size() == k && (ring - 1) * layout_.bucket > best.top().first)
        break;
      visitRing(q, ring, [&](const T& d) {
        const double euclid = std::hypot(xOf(d) - qx, yOf(d) - qy);
        if (best.size() == k && euclid >= best.top().first)
          return;
        const double dist = this->distFun_(d, data);
        if (best.size() < k)
          best.emplace(dist, d);
        else if (dist < best.top().first)
        {
          best.pop();
          best.emplace(dist, d);
        }
      });
    }
    nbh.resize(best.size());
    for (std::size_t i = best.size(); i-- > 0;)
    {
      nbh[i] = best.top().second;
      best.pop();
    }
  }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override
  {
    nbh.clear();
    if (size_ == 0)
      return;
    std::vector<std::pair<double, T>> found;
    const Key q = keyOf(data);
    const double qx = xOf(data), qy = yOf(data);
    const int rings = std::min(maxRing(q), static_cast<int>(std::ceil(radius / layout_.bucket)) + 1);
    for (int ring = 0; ring <= rings; ++ring)
      visitRing(q, ring, [&](const T& d) {
        if (std::hypot(xOf(d) - qx, yOf(d) - qy) > radius)
          return;
        const double dist = this->distFun_(d, data);
        if (dist <= radius)
          found.emplace_back(dist, d);
      });
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& f : found)
      nbh.push_back(f.second);
  }
  std::size_t size() const override { return size_; }
  void list(std::vector<T>& data) const override
  {
    data.clear();
    for (const auto& b : buckets_)
      data.insert(data.end(), b.begin(), b.end());
  }

private:
  using Key = std::pair<int, int>;
  static double xOf(const T& d) { return d->state->template as<ompl::base::SE2StateSpace::StateType>()->getX(); }
  static double yOf(const T& d) { return d->state->template as<ompl::base::SE2StateSpace::StateType>()->getY(); }
  std::size_t index(int x, int y) const
  {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
  }
  /// Bucket of a position; positions off the area (never valid, so never in the tree) are clamped.
  Key keyOf(const T& data) const
  {
    const int x = static_cast<int>(std::floor((xOf(data) - layout_.origin_x) / layout_.bucket));
    const int y = static_cast<int>(std::floor((yOf(data) - layout_.origin_y) / layout_.bucket));
    return {std::clamp(x, 0, nx_ - 1), std::clamp(y, 0, ny_ - 1)};
  }
  /// Ring beyond which no bucket holds data.
  int maxRing(const Key& q) const
  {
    return std::max({std::abs(q.first - min_x_), std::abs(q.first - max_x_), std::abs(q.second - min_y_),
                     std::abs(q.second - max_y_)});
  }
  /// Calls f for every element in the buckets at Chebyshev distance `ring` from q.
  template <class F>
  void visitRing(const Key& q, int ring, F&& f) const
  {
    auto visit = [&](int x, int y) {
      if (x < min_x_ || x > max_x_ || y < min_y_ || y > max_y_)
        return;
      for (const T& d : buckets_[index(x, y)])
        f(d);
    };
    if (ring == 0)
    {
      visit(q.first, q.second);
      return;
    }
    const int y0 = q.second - ring, y1 = q.second + ring;
    for (int x = std::max(min_x_, q.first - ring); x <= std::min(max_x_, q.first + ring); ++x)
    {
      visit(x, y0);
      visit(x, y1);
    }
    for (int y = std::max(min_y_, y0 + 1); y <= std::min(max_y_, y1 - 1); ++y)
    {
      visit(q.first - ring, y);
      visit(q.first + ring, y);
    }
  }

  NnLayout layout_;
  int nx_{1}, ny_{1};
  std::vector<std::vector<T>> buckets_;
  std::size_t size_{0};
  int min_x_{0}, max_x_{0}, min_y_{0}, max_y_{0};
};

}  // namespace detail
}  // namespace explorer_planner
