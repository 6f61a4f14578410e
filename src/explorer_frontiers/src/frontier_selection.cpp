#include "explorer_frontiers/frontier_selection.h"

#include <algorithm>
#include <stdexcept>

#include "explorer_frontiers/frontier_tour.h"

namespace explorer_frontiers
{
double Blacklist::followClock(double now)
{
  const double back = last_now_ - now;
  last_now_ = now;
  if (!(back > 0.0) || !std::isfinite(back))
    return 0.0;
  for (Entry& e : entries_)
    if (std::isfinite(e.expiry))
      e.expiry -= back;
  return back;
}

void Blacklist::add(double x, double y, double radius, double duration, double now)
{
  followClock(now);
  const double expiry = duration > 0.0 ? now + duration : std::numeric_limits<double>::infinity();
  entries_.push_back(Entry{x, y, radius, expiry});
}

void Blacklist::prune(double now)
{
  followClock(now);
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.expiry < now; }),
                 entries_.end());
}

void Blacklist::removeNear(double x, double y, double radius)
{
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return std::hypot(x - e.x, y - e.y) <= radius; }),
                 entries_.end());
}

bool Blacklist::contains(double x, double y, double now) const
{
  for (const Entry& e : entries_)
    if (e.expiry >= now && std::hypot(x - e.x, y - e.y) <= e.radius)
      return true;
  return false;
}

namespace
{
/// The path distance between two viewpoints as the selection uses it: `leg` when finite, else (no
/// path between them, or no distances at all) its lower bound max(straight line, |d_a - d_b|); and
/// never more than the way through the robot's position, which exists.
double legOrBound(const Frontier& a, const Frontier& b, double leg)
{
  if (!std::isfinite(leg))
    leg = std::max(std::hypot(a.viewpoint.x - b.viewpoint.x, a.viewpoint.y - b.viewpoint.y),
                   std::abs(a.path_distance - b.path_distance));
  return std::min(leg, a.path_distance + b.path_distance);
}
}  // namespace

FrontierSelector::FrontierSelector(const FrontierParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("frontiers: " + why);
  strategy_ = params_.strategyEnum();
}

void FrontierSelector::tourCosts(std::vector<Frontier>& frontiers, const std::vector<int>& group,
                                 const ViewpointDistances& distances)
{
  std::vector<int> nodes;
  for (std::size_t i = 0; i < frontiers.size(); ++i)
    if (group[i] <= 1)
      nodes.push_back(static_cast<int>(i));
  if (nodes.empty())
    return;
  // The nearest tour_max_frontiers (path distance) make the tour: one wavefront each.
  std::stable_sort(nodes.begin(), nodes.end(),
                   [&](int a, int b) { return frontiers[a].path_distance < frontiers[b].path_distance; });
  std::vector<int> rest;
  if (nodes.size() > static_cast<std::size_t>(params_.tour_max_frontiers))
  {
    rest.assign(nodes.begin() + params_.tour_max_frontiers, nodes.end());
    nodes.resize(params_.tour_max_frontiers);
  }
  const int m = static_cast<int>(nodes.size());
  std::vector<double> legs = distances ? distances(nodes) : std::vector<double>();
  if (legs.size() != static_cast<std::size_t>(m) * m)
    legs.assign(static_cast<std::size_t>(m) * m, std::numeric_limits<double>::infinity());
  std::vector<double> first(m);
  for (int a = 0; a < m; ++a)
  {
    const Frontier& fa = frontiers[nodes[a]];
    first[a] = fa.path_distance;
    for (int b = 0; b < m; ++b)
    {
      const Frontier& fb = frontiers[nodes[b]];
      double& c = legs[a * m + b];
      c = a == b && !std::isfinite(c) ? 0.0 : legOrBound(fa, fb, c);
    }
  }
  const std::vector<double> tour = explorer_frontiers::tourCosts(first, legs, m);
  double longest = 0.0;
  for (int a = 0; a < m; ++a)
  {
    Frontier& f = frontiers[nodes[a]];
    f.cost = params_.w_dist * tour[a] + params_.w_orient * f.heading_change;
    longest = std::max(longest, tour[a] - first[a]);
  }
  // Beyond the tour's reach: their path distance plus the longest rest of a tour, so they rank
  // after the tour's nodes (which are nearer) up to the heading term.
  for (int i : rest)
  {
    Frontier& f = frontiers[i];
    f.cost = params_.w_dist * (f.path_distance + longest) + params_.w_orient * f.heading_change;
  }
}

bool FrontierSelector::wantsDistances() const
{
  return strategy_ == Strategy::kTour || leftoversOn();
}

bool FrontierSelector::leftoversOn() const
{
  return strategy_ == Strategy::kCombined && params_.leftover_gain > 0.0;
}

void FrontierSelector::leftoverCosts(std::vector<Frontier>& frontiers, const std::vector<int>& group,
                                     double resolution, const ViewpointDistances& distances)
{
  int best = -1;
  for (std::size_t i = 0; i < frontiers.size(); ++i)
    if (group[i] == 0 && (best < 0 || frontiers[i].cost < frontiers[best].cost))
      best = static_cast<int>(i);
  if (best < 0)
    return;
  const Frontier& g = frontiers[best];
  // The detour is at least 2 (d_f - d_g) (triangle inequality): farther candidates cannot qualify.
  std::vector<int> nodes{best};
  for (std::size_t i = 0; i < frontiers.size(); ++i)
  {
    const Frontier& f = frontiers[i];
    if (static_cast<int>(i) != best && group[i] == 0 &&
        f.information_gain * resolution * resolution <= params_.leftover_gain &&
        f.path_distance <= g.path_distance + 0.5 * params_.leftover_detour)
      nodes.push_back(static_cast<int>(i));
  }
  const std::size_t m = nodes.size();
  if (m < 2)
    return;
  std::vector<double> legs = distances ? distances(nodes) : std::vector<double>();
  const double g_cost = g.cost;
  for (std::size_t a = 1; a < m; ++a)
  {
    Frontier& f = frontiers[nodes[a]];
    const double leg =
        legOrBound(f, g, legs.size() == m * m ? legs[a] : std::numeric_limits<double>::infinity());
    const double detour = f.path_distance + leg - g.path_distance;
    // From g the robot would be farther from f than it is now: f is left behind.
    if (leg > f.path_distance && detour <= params_.leftover_detour)
      f.cost = std::min(f.cost, g_cost + params_.w_dist * (detour - params_.leftover_detour));
  }
}

int FrontierSelector::select(std::vector<Frontier>& frontiers, const explorer_core::Pose2D& robot, double resolution,
                             double now, const ViewpointDistances& distances)
{
  blacklist_.prune(now);
  // Rank key: group (0 preferred, 1 closer than min_distance, 2 blacklisted, 3 unreachable), cost.
  std::vector<int> group(frontiers.size());
  bool any_far = false;
  for (std::size_t i = 0; i < frontiers.size(); ++i)
  {
    Frontier& f = frontiers[i];
    f.heading_change = headingChange(robot, f.viewpoint.x, f.viewpoint.y);
    f.blacklisted = blacklist_.contains(f.viewpoint.x, f.viewpoint.y, now);
    if (!f.reachable)
    {
      f.cost = std::numeric_limits<double>::infinity();
      group[i] = 3;
      continue;
    }
    f.cost = strategyCost(params_, strategy_, f.path_distance, f.heading_change,
                          f.information_gain * resolution * resolution, f.size() * resolution);
    group[i] = f.blacklisted ? 2 : (f.path_distance >= params_.min_distance ? 0 : 1);
    any_far = any_far || group[i] == 0;
  }
  // When no frontier is beyond the threshold, all reachable ones compete equally.
  if (!any_far)
    for (int& gr : group)
      if (gr == 1)
        gr = 0;
  if (strategy_ == Strategy::kTour)
    tourCosts(frontiers, group, distances);
  // Hysteresis as a cost bonus for the frontier that continues the previous goal, so that the
  // published costs agree with the ranking.
  if (has_previous_)
  {
    std::size_t keep = frontiers.size();
    double keep_d = params_.hysteresis_radius;
    for (std::size_t i = 0; i < frontiers.size(); ++i)
    {
      if (group[i] >= 2)
        continue;
      const double d = std::hypot(frontiers[i].viewpoint.x - previous_x_, frontiers[i].viewpoint.y - previous_y_);
      if (d <= keep_d)
      {
        keep_d = d;
        keep = i;
      }
    }
    if (keep < frontiers.size())
      frontiers[keep].cost -= params_.hysteresis_margin;
  }
  if (leftoversOn())
    leftoverCosts(frontiers, group, resolution, distances);
  for (std::size_t i = 0; i < frontiers.size(); ++i)
    if (group[i] == 2)
      frontiers[i].cost = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(frontiers.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (group[a] != group[b])
      return group[a] < group[b];
    return frontiers[a].cost < frontiers[b].cost;
  });
  if (order.empty() || group[order[0]] >= 2)
  {
    std::vector<Frontier> ranked;
    ranked.reserve(frontiers.size());
    for (std::size_t i : order)
      ranked.push_back(std::move(frontiers[i]));
    frontiers.swap(ranked);
    return -1;
  }
  std::vector<Frontier> ranked;
  ranked.reserve(frontiers.size());
  for (std::size_t i : order)
    ranked.push_back(std::move(frontiers[i]));
  frontiers.swap(ranked);
  has_previous_ = true;
  previous_x_ = frontiers[0].viewpoint.x;
  previous_y_ = frontiers[0].viewpoint.y;
  return 0;
}

}  // namespace explorer_frontiers
