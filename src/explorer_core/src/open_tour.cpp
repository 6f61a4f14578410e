#include "explorer_core/open_tour.h"

#include <algorithm>

namespace explorer_core
{
std::vector<int> nearestNeighbourTour(const std::vector<std::vector<double>>& d, int first)
{
  const int n = static_cast<int>(d.size());
  std::vector<int> order;
  if (first < 0 || first >= n)
    return order;
  std::vector<bool> used(n, false);
  order.reserve(n);
  order.push_back(first);
  used[first] = true;
  for (int step = 1; step < n; ++step)
  {
    const int from = order.back();
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[j] && (best < 0 || d[from][j] < d[from][best]))
        best = j;
    used[best] = true;
    order.push_back(best);
  }
  return order;
}

double openTourLength(const std::vector<int>& order, const std::vector<std::vector<double>>& d)
{
  double len = 0.0;
  for (std::size_t i = 1; i < order.size(); ++i)
    len += d[order[i - 1]][order[i]];
  return len;
}

void improveOpenTour(std::vector<int>& order, const std::vector<std::vector<double>>& d)
{
  const int n = static_cast<int>(order.size());
  if (n < 3)
    return;
  constexpr double kEps = 1e-9;
  // Cost of the edge a -> b, where b = -1 is "the tour ends here" (free).
  auto e = [&](int a, int b) { return b < 0 ? 0.0 : d[a][b]; };
  bool improved = true;
  while (improved)
  {
    improved = false;
    // 2-opt: reverse order[i..j] (order[0] is the fixed start).
    for (int i = 1; i < n - 1; ++i)
      for (int j = i + 1; j < n; ++j)
      {
        const int a = order[i - 1], b = order[i], c = order[j], f = j + 1 < n ? order[j + 1] : -1;
        if (e(a, c) + e(b, f) < e(a, b) + e(c, f) - kEps)
        {
          std::reverse(order.begin() + i, order.begin() + j + 1);
          improved = true;
        }
      }
    // Or-opt: move order[i..i+len-1] elsewhere, forwards or reversed.
    for (int len = 1; len <= 3; ++len)
      for (int i = 1; i + len <= n; ++i)
      {
        const int first = order[i], last = order[i + len - 1];
        const int prev = order[i - 1], next = i + len < n ? order[i + len] : -1;
        const double removed = e(prev, first) + e(last, next) - e(prev, next);
        std::vector<int> rest(order.begin(), order.begin() + i);
        rest.insert(rest.end(), order.begin() + i + len, order.end());
        double best = removed - kEps;
        int best_k = -1;
        bool best_rev = false;
        for (int k = 0; k < static_cast<int>(rest.size()); ++k)  // insert after rest[k]
        {
          const int p = rest[k], q = k + 1 < static_cast<int>(rest.size()) ? rest[k + 1] : -1;
          const double fwd = e(p, first) + e(last, q) - e(p, q);
          const double rev = e(p, last) + e(first, q) - e(p, q);
          if (fwd < best)
          {
            best = fwd;
            best_k = k;
            best_rev = false;
          }
          if (rev < best)
          {
            best = rev;
            best_k = k;
            best_rev = true;
          }
        }
        if (best_k < 0)
          continue;
        std::vector<int> seg(order.begin() + i, order.begin() + i + len);
        if (best_rev)
          std::reverse(seg.begin(), seg.end());
        rest.insert(rest.begin() + best_k + 1, seg.begin(), seg.end());
        order.swap(rest);
        improved = true;
      }
  }
}

}  // namespace explorer_core
