// Choosing the next exploration goal among frontiers: cost, strategies, blacklist, hysteresis.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "explorer_core/types.h"
#include "explorer_frontiers/frontier_detector.h"
#include "explorer_frontiers/frontier_params.h"

namespace explorer_frontiers
{
/// |turn| [rad] from the robot's heading to the direction of the point (x, y) [m]; 0 at the robot.
inline double headingChange(const explorer_core::Pose2D& robot, double x, double y)
{
  if (std::hypot(x - robot.x, y - robot.y) < 1e-9)
    return 0.0;
  return std::abs(explorer_core::normalizeAngle(std::atan2(y - robot.y, x - robot.x) - robot.yaw));
}

/**
 * The paper's cost, extended with information gain (lower is better):
 * w_dist * distance [m] + w_orient * heading change [rad] - w_gain * gain area [m^2]
 * - w_size * frontier length [m].
 */
inline double combinedCost(const FrontierParams& p, double path_distance, double heading_change, double gain_area,
                           double length)
{
  return p.w_dist * path_distance + p.w_orient * heading_change - p.w_gain * gain_area - p.w_size * length;
}

/// Cost of a reachable frontier under a strategy: nearest = distance, farthest = -distance (the
/// tour's cost needs every frontier at once: FrontierSelector::select).
inline double strategyCost(const FrontierParams& p, Strategy s, double path_distance, double heading_change,
                           double gain_area, double length)
{
  switch (s)
  {
    case Strategy::kNearest:
      return path_distance;
    case Strategy::kFarthest:
      return -path_distance;
    case Strategy::kCombined:
    case Strategy::kTour:
      break;
  }
  return combinedCost(p, path_distance, heading_change, gain_area, length);
}

/**
 * Regions around failed goals that must not be chosen again for a while. Time is whatever clock
 * the caller uses [s] (ROS time in the nodelet); this class never reads a clock.
 */
class Blacklist
{
public:
  struct Entry
  {
    double x{0.0}, y{0.0};  ///< centre [m], map frame
    double radius{0.0};     ///< [m]
    double expiry{0.0};     ///< time [s] after which the entry is dropped; +inf = never
  };

  /// @param duration [s]; 0 (or less) means forever
  void add(double x, double y, double radius, double duration, double now);
  /**
   * Follows the caller's clock. When it went back (a bag played in a loop, a simulator reset), each
   * entry keeps the time it had left, rather than lasting the jump longer. add() and prune() call
   * it; callers call it to learn of a jump. @return how far the clock went back [s], else 0
   */
  double followClock(double now);
  void clear() { entries_.clear(); }
  /// Removes the entries whose centre lies within `radius` [m] of (x, y) (a goal was reached there).
  void removeNear(double x, double y, double radius);
  /// Drops entries whose expiry is before `now`.
  void prune(double now);
  /// True when (x, y) lies within an entry that has not expired at `now`.
  bool contains(double x, double y, double now) const;
  const std::vector<Entry>& entries() const { return entries_; }

private:
  std::vector<Entry> entries_;
  double last_now_{-std::numeric_limits<double>::infinity()};  ///< the latest time seen [s]
};

/**
 * Ranks frontiers and picks the goal greedily (as the paper): reachable, non-blacklisted
 * frontiers whose path distance is at least min_distance come first, all reachable ones when none
 * is; within a group they are ordered by the strategy's cost. Hysteresis: the frontier nearest to
 * the previous goal (within hysteresis_radius) gets hysteresis_margin off its cost, so it stays
 * selected unless another is cheaper by more than that, and near-equal frontiers do not alternate
 * on every map update. Blacklisted and unreachable frontiers get cost +inf.
 */
class FrontierSelector
{
public:
  /// Path distances [m] between the viewpoints of the frontiers at `nodes` (indices into the
  /// vector given to select()): a nodes.size()^2 row-major matrix, +inf where there is no path
  /// (FrontierDetector::viewpointDistances).
  using ViewpointDistances = std::function<std::vector<double>(const std::vector<int>& nodes)>;

  /// @throws std::invalid_argument when params.validate() fails
  explicit FrontierSelector(const FrontierParams& params);

  /**
   * Fills heading_change, cost and blacklisted of every frontier, reorders them best first
   * (selectable, then blacklisted, then unreachable) and returns the index of the goal, or -1
   * when no frontier is selectable. Frontiers need reachability and gain already computed.
   * @param resolution map cell size [m] (gain cells -> m^2)
   * @param now caller's time [s] for the blacklist
   * @param distances for the tour strategy and the leftovers (wantsDistances()); without it the
   *        legs between viewpoints are their lower bound from the robot's path distances,
   *        max(straight line, |d_i - d_j|)
   */
  int select(std::vector<Frontier>& frontiers, const explorer_core::Pose2D& robot, double resolution, double now,
             const ViewpointDistances& distances = {});

  Blacklist& blacklist() { return blacklist_; }
  const Blacklist& blacklist() const { return blacklist_; }
  /// Forget the previous goal (e.g. after it was reached or abandoned).
  void resetHysteresis() { has_previous_ = false; }
  bool hasPrevious() const { return has_previous_; }

  /// True when select() asks for the legs between viewpoints: the tour strategy, and combined with
  /// leftovers on (the legs between the best goal and the leftovers near it).
  bool wantsDistances() const;

private:
  /// combined with leftover_gain > 0
  bool leftoversOn() const;
  /// The tour strategy's cost of every selectable frontier (group 0 or 1).
  void tourCosts(std::vector<Frontier>& frontiers, const std::vector<int>& group, const ViewpointDistances& distances);
  /**
   * combined: the leftovers of the best frontier g of group 0 (after hysteresis). A leftover f is
   * another frontier of group 0 with a gain of at most leftover_gain that g leaves behind (the leg
   * L(g, f) is longer than the robot's own path to f) and that costs at most leftover_detour more
   * path to clear first: detour = d_f + L(f, g) - d_g. Its cost becomes g's cost + w_dist * (detour -
   * leftover_detour), so it ranks before g, the smallest detour first.
   */
  void leftoverCosts(std::vector<Frontier>& frontiers, const std::vector<int>& group, double resolution,
                     const ViewpointDistances& distances);

  FrontierParams params_;
  Strategy strategy_;
  Blacklist blacklist_;
  bool has_previous_{false};
  double previous_x_{0.0}, previous_y_{0.0};
};

}  // namespace explorer_frontiers
