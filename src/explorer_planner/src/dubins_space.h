// OMPL's DubinsStateSpace with a word computation that cannot abort. Internal header.
#pragma once

#include <ompl/base/spaces/DubinsStateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace explorer_planner
{
namespace detail
{
/**
 * Debian's libompl 1.5.2 keeps its assert()s, and DubinsStateSpace's word formulas assert a 1e-6
 * identity that rounding breaks for some inputs (seen here on ordinary queries): the process
 * aborts. This space computes the six Dubins words (Dubins 1957; Shkel & Lumelsky 2001 notation,
 * both CCC solutions), checks each candidate by integrating its three segments to the goal pose,
 * and keeps the shortest that arrives. Forward-only (isSymmetric = false): distance(a, b) is the
 * length of the curve driven from a to b, and interpolation follows that curve.
 */
class SafeDubinsStateSpace : public ompl::base::DubinsStateSpace
{
public:
  using Path = ompl::base::DubinsStateSpace::DubinsPath;
  using ompl::base::DubinsStateSpace::interpolate;

  explicit SafeDubinsStateSpace(double turning_radius) : DubinsStateSpace(turning_radius, false) {}

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override
  {
    return rho_ * word(a, b).length();
  }

  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t, bool& first_time,
                   Path& path, ompl::base::State* state) const override
  {
    if (first_time)
    {
      if (t >= 1.0)
      {
        copyState(state, to);
        return;
      }
      copyState(state, from);
      if (t <= 0.0)
        return;
      path = word(from, to);
      first_time = false;
    }
    ompl::base::DubinsStateSpace::interpolate(from, path, t, state);
  }

  /**
   * The shortest forward Dubins curve from a to b, in units of the turning radius. RRT* asks for the
   * same pair several times in one iteration (nearest neighbours, edge cost, motion check, its
   * interpolation), so recent results are kept in a small table keyed by the two states' addresses
   * and checked against their values (a freed state's address can be reused), once
   * enableWordCache() was called (the planner does it for its own space). Not for concurrent use.
   */
  Path word(const ompl::base::State* a, const ompl::base::State* b) const
  {
    const auto* s1 = a->as<StateType>();
    const auto* s2 = b->as<StateType>();
    const double v[6] = {s1->getX(), s1->getY(), s1->getYaw(), s2->getX(), s2->getY(), s2->getYaw()};
    CacheEntry* e = nullptr;
    if (!cache_.empty())
    {
      const auto h = (reinterpret_cast<std::uintptr_t>(a) >> 4) * 0x9E3779B97F4A7C15ull ^
                     (reinterpret_cast<std::uintptr_t>(b) >> 4) * 0xC2B2AE3D27D4EB4Full;
      e = &cache_[(h >> 40) % kCacheSize];
      if (e->a == a && e->b == b && std::equal(v, v + 6, e->v))
        return e->path;
    }
    const double dx = v[3] - v[0];
    const double dy = v[4] - v[1];
    const double d = std::sqrt(dx * dx + dy * dy) / rho_;
    const double th = d > 0.0 ? std::atan2(dy, dx) : 0.0;
    const Path path = solve(d, mod2pi(v[2] - th), mod2pi(v[5] - th));
    if (e)
    {
      e->a = a;
      e->b = b;
      std::copy(v, v + 6, e->v);
      e->path = path;
    }
    return path;
  }

  /// Keeps recent words (see word()); about 100 kB, worth it for a planning query's thousands of calls.
  void enableWordCache() { cache_.assign(kCacheSize, CacheEntry{}); }

  /// Normalised problem: from (0, 0, alpha) to (d, 0, beta).
  static Path solve(double d, double alpha, double beta)
  {
    if (d < 1e-9 && std::abs(std::remainder(alpha - beta, 2.0 * M_PI)) < 1e-9)
      return Path(dubinsPathType[0], 0.0, d, 0.0);
    const double sa = std::sin(alpha), ca = std::cos(alpha), sb = std::sin(beta), cb = std::cos(beta);
    const double cab = std::cos(alpha - beta);
    // Candidates, checked by integration in order of length: usually only the first is integrated.
    Path cands[8];
    int n = 0;
    auto consider = [&](int type, double t, double p, double q) {
      if (!(std::isfinite(t) && std::isfinite(p) && std::isfinite(q)) || t < 0 || p < 0 || q < 0)
        return;
      cands[n++] = Path(dubinsPathType[type], t, p, q);
    };
    // LSL
    {
      const double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
      if (tmp >= 0.0)
      {
        const double theta = std::atan2(cb - ca, d + sa - sb);
        consider(0, mod2pi(theta - alpha), std::sqrt(tmp), mod2pi(beta - theta));
      }
    }
    // RSR
    {
      const double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
      if (tmp >= 0.0)
      {
        const double theta = std::atan2(ca - cb, d - sa + sb);
        consider(1, mod2pi(alpha - theta), std::sqrt(tmp), mod2pi(theta - beta));
      }
    }
    // RSL
    {
      const double tmp = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
      if (tmp >= 0.0)
      {
        const double p = std::sqrt(tmp);
        const double theta = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
        consider(2, mod2pi(alpha - theta), p, mod2pi(beta - theta));
      }
    }
    // LSR
    {
      const double tmp = d * d - 2.0 + 2.0 * cab + 2.0 * d * (sa + sb);
      if (tmp >= 0.0)
      {
        const double p = std::sqrt(tmp);
        const double theta = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
        consider(3, mod2pi(theta - alpha), p, mod2pi(theta - beta));
      }
    }
    // RLR and LRL: two middle-arc solutions each; the endpoint check keeps the right ones.
    {
      const double tmp = 0.125 * (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb));
      if (std::abs(tmp) <= 1.0)
      {
        const double theta = std::atan2(ca - cb, d - sa + sb);
        for (double p : {std::acos(tmp), 2.0 * M_PI - std::acos(tmp)})
        {
          const double t = mod2pi(alpha - theta + 0.5 * p);
          consider(4, t, p, mod2pi(alpha - beta - t + p));
        }
      }
    }
    {
      const double tmp = 0.125 * (6.0 - d * d + 2.0 * cab - 2.0 * d * (sa - sb));
      if (std::abs(tmp) <= 1.0)
      {
        const double theta = std::atan2(cb - ca, d + sa - sb);
        for (double p : {std::acos(tmp), 2.0 * M_PI - std::acos(tmp)})
        {
          const double t = mod2pi(theta - alpha + 0.5 * p);
          consider(5, t, p, mod2pi(beta - alpha - t + p));
        }
      }
    }
    for (int i = 1; i < n; ++i)  // insertion sort of at most 8
      for (int j = i; j > 0 && cands[j].length() < cands[j - 1].length(); --j)
        std::swap(cands[j], cands[j - 1]);
    for (int i = 0; i < n; ++i)
      if (arrives(cands[i], d, alpha, beta))
        return cands[i];
    return n > 0 ? cands[0] : Path();  // not reached for finite input: some word always arrives
  }

  static double mod2pi(double x)
  {
    const double r = x - 2.0 * M_PI * std::floor(x / (2.0 * M_PI));
    return r >= 2.0 * M_PI ? 0.0 : r;
  }

private:
  struct CacheEntry
  {
    const ompl::base::State* a{nullptr};
    const ompl::base::State* b{nullptr};
    double v[6]{};
    Path path;
  };
  static constexpr std::size_t kCacheSize = 1024;
  mutable std::vector<CacheEntry> cache_;  ///< empty: no caching

  /// Integrates the word from (0, 0, alpha) and checks it ends at (d, 0, beta).
  static bool arrives(const Path& path, double d, double alpha, double beta)
  {
    double x = 0.0, y = 0.0, phi = alpha;
    for (int i = 0; i < 3; ++i)
    {
      const double v = path.length_[i];
      switch (path.type_[i])
      {
        case DUBINS_LEFT:
          x += std::sin(phi + v) - std::sin(phi);
          y += -std::cos(phi + v) + std::cos(phi);
          phi += v;
          break;
        case DUBINS_RIGHT:
          x += -std::sin(phi - v) + std::sin(phi);
          y += std::cos(phi - v) - std::cos(phi);
          phi -= v;
          break;
        case DUBINS_STRAIGHT:
          x += v * std::cos(phi);
          y += v * std::sin(phi);
          break;
      }
    }
    const double tol = 1e-6 * (1.0 + d);
    return std::abs(x - d) < tol && std::abs(y) < tol && std::abs(std::remainder(phi - beta, 2.0 * M_PI)) < 1e-6;
  }
};

}  // namespace detail
}  // namespace explorer_planner
