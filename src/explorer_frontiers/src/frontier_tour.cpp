#include "explorer_frontiers/frontier_tour.h"

#include <algorithm>
#include <limits>

namespace explorer_frontiers
{
namespace
{
constexpr double kEps = 1e-9;
// A bound on improvement passes; each pass that improves shortens the path, so this only guards
// against floating-point cycling.
constexpr int kMaxPasses = 100;

// One pass of 2-opt on an open path with a fixed first node: reverses t[i..j] when that shortens
// the path. True when a move was made.
bool twoOpt(const std::vector<double>& c, int n, std::vector<int>& t)
{
  bool improved = false;
  const int m = static_cast<int>(t.size());
  for (int i = 1; i + 1 < m; ++i)
    for (int j = i + 1; j < m; ++j)
    {
      const int a = t[i - 1], b = t[i], d = t[j];
      double delta = c[a * n + d] - c[a * n + b];
      if (j + 1 < m)
      {
        const int e = t[j + 1];
        delta += c[b * n + e] - c[d * n + e];
      }
      if (delta < -kEps)
      {
        std::reverse(t.begin() + i, t.begin() + j + 1);
        improved = true;
      }
    }
  return improved;
}

// One pass of or-opt: moves a run of 1-3 nodes (not the first node), reversed or not, to another
// place when that shortens the path. True when a move was made.
bool orOpt(const std::vector<double>& c, int n, std::vector<int>& t)
{
  bool improved = false;
  const int m = static_cast<int>(t.size());
  for (int len = 1; len <= 3; ++len)
    for (int i = 1; i + len <= m; ++i)
    {
      const int s0 = t[i], s1 = t[i + len - 1];
      const int prev = t[i - 1];
      const bool has_next = i + len < m;
      const int next = has_next ? t[i + len] : -1;
      const double removed =
          c[prev * n + s0] + (has_next ? c[s1 * n + next] - c[prev * n + next] : 0.0);
      // Insert between t[p] and t[p + 1] (or after the last node), p outside the run and not its
      // current predecessor.
      double best = -kEps;
      int best_p = -1;
      bool best_reversed = false;
      for (int p = 0; p < m; ++p)
      {
        if (p >= i - 1 && p < i + len)
          continue;
        const int a = t[p];
        const bool has_b = p + 1 < m;
        const int b = has_b ? t[p + 1] : -1;
        const double base = has_b ? c[a * n + b] : 0.0;
        const double forward = c[a * n + s0] + (has_b ? c[s1 * n + b] : 0.0) - base;
        const double backward = c[a * n + s1] + (has_b ? c[s0 * n + b] : 0.0) - base;
        if (forward - removed < best)
        {
          best = forward - removed;
          best_p = p;
          best_reversed = false;
        }
        if (backward - removed < best)
        {
          best = backward - removed;
          best_p = p;
          best_reversed = true;
        }
      }
      if (best_p < 0)
        continue;
      std::vector<int> run(t.begin() + i, t.begin() + i + len);
      if (best_reversed)
        std::reverse(run.begin(), run.end());
      std::vector<int> rest;
      rest.reserve(m);
      int insert_after = -1;
      for (int k = 0; k < m; ++k)
      {
        if (k >= i && k < i + len)
          continue;
        rest.push_back(t[k]);
        if (k == best_p)
          insert_after = static_cast<int>(rest.size()) - 1;
      }
      rest.insert(rest.begin() + insert_after + 1, run.begin(), run.end());
      t.swap(rest);
      improved = true;
    }
  return improved;
}
}  // namespace

std::vector<int> openTour(const std::vector<double>& cost, int n, int first, double* length)
{
  std::vector<int> t;
  if (length)
    *length = 0.0;
  if (n <= 0 || first < 0 || first >= n || cost.size() < static_cast<std::size_t>(n) * n)
    return t;
  // Nearest neighbour from the first node (ties to the lower index).
  std::vector<char> used(n, 0);
  t.reserve(n);
  t.push_back(first);
  used[first] = 1;
  for (int k = 1; k < n; ++k)
  {
    const int u = t.back();
    int best = -1;
    for (int v = 0; v < n; ++v)
      if (!used[v] && (best < 0 || cost[u * n + v] < cost[u * n + best]))
        best = v;
    t.push_back(best);
    used[best] = 1;
  }
  for (int pass = 0; pass < kMaxPasses; ++pass)
  {
    const bool a = twoOpt(cost, n, t);
    const bool b = orOpt(cost, n, t);
    if (!a && !b)
      break;
  }
  if (length)
    for (std::size_t k = 1; k < t.size(); ++k)
      *length += cost[t[k - 1] * n + t[k]];
  return t;
}

std::vector<double> tourCosts(const std::vector<double>& first_leg, const std::vector<double>& cost, int n)
{
  std::vector<double> out(std::max(n, 0), std::numeric_limits<double>::infinity());
  for (int i = 0; i < n && i < static_cast<int>(first_leg.size()); ++i)
  {
    double rest = 0.0;
    openTour(cost, n, i, &rest);
    out[i] = first_leg[i] + rest;
  }
  return out;
}

}  // namespace explorer_frontiers
