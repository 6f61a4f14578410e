#include "explorer_planner/dubins_planner.h"

#include "explorer_core/grid_search.h"

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include <time.h>

#include "dubins_space.h"
#include "grid_nearest_neighbors.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace explorer_planner
{
using explorer_core::Cell;
using explorer_core::Pose2D;

const char* toString(PlanStatus status)
{
  switch (status)
  {
    case PlanStatus::kSuccess:
      return "SUCCESS";
    case PlanStatus::kStartInvalid:
      return "START_INVALID";
    case PlanStatus::kGoalInvalid:
      return "GOAL_INVALID";
    case PlanStatus::kNoSolution:
      return "NO_SOLUTION";
    case PlanStatus::kNoMap:
      return "NO_MAP";
    case PlanStatus::kInvalidRequest:
      return "INVALID_REQUEST";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// OMPL console routing
namespace
{
class OmplLogRouter : public ompl::msg::OutputHandler
{
public:
  std::function<void(int, const std::string&)> sink;

  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override
  {
    // Chosen on purpose: forward-only Dubins edges are asymmetric (see docs/planner.md).
    if (text.find("requires a state space with symmetric distance") != std::string::npos)
      return;
    const int lvl = level <= ompl::msg::LOG_DEBUG ? 0 : level == ompl::msg::LOG_INFO ? 1 : level == ompl::msg::LOG_WARN ? 2 : 3;
    if (sink)
      sink(lvl, text);
    else if (lvl >= 2)
      std::fprintf(stderr, "[ompl] %s\n", text.c_str());
  }
};

OmplLogRouter& router()
{
  static OmplLogRouter r;
  return r;
}

std::once_flag g_ompl_init;
void initOmpl(int seed)
{
  std::call_once(g_ompl_init, [seed] {
    ompl::msg::useOutputHandler(&router());
    if (!router().sink)
      ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // Global seed before any OMPL RNG exists; each query also seeds its own RNGs locally.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed) + 1u);
  });
}
}  // namespace

void setOmplLogSink(std::function<void(int, const std::string&)> sink)
{
  router().sink = std::move(sink);
  ompl::msg::useOutputHandler(&router());
  ompl::msg::setLogLevel(router().sink ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
}

// ---------------------------------------------------------------------------------------------
// Dubins helpers on Pose2D
namespace
{
/// CPU time [s] used by the calling thread (PlanRequest::cpu_time).
double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

using Se2 = ob::SE2StateSpace::StateType;

void toState(const Pose2D& p, ob::State* s)
{
  auto* se2 = s->as<Se2>();
  se2->setXY(p.x, p.y);
  se2->setYaw(explorer_core::normalizeAngle(p.yaw));
}
Pose2D fromState(const ob::State* s)
{
  const auto* se2 = s->as<Se2>();
  return Pose2D{se2->getX(), se2->getY(), se2->getYaw()};
}

/// A Dubins space with three scratch states, for work outside OMPL's planners.
struct DubinsTool
{
  explicit DubinsTool(double r) : space(std::make_shared<detail::SafeDubinsStateSpace>(r))
  {
    a = space->allocState();
    b = space->allocState();
    c = space->allocState();
  }
  ~DubinsTool()
  {
    space->freeState(a);
    space->freeState(b);
    space->freeState(c);
  }
  DubinsTool(const DubinsTool&) = delete;
  DubinsTool& operator=(const DubinsTool&) = delete;

  double distance(const Pose2D& p, const Pose2D& q)
  {
    toState(p, a);
    toState(q, b);
    return space->distance(a, b);
  }
  Pose2D interpolate(const Pose2D& p, const Pose2D& q, double t)
  {
    toState(p, a);
    toState(q, b);
    space->interpolate(a, b, t, c);
    return fromState(c);
  }

  std::shared_ptr<detail::SafeDubinsStateSpace> space;
  ob::State* a;
  ob::State* b;
  ob::State* c;
};

/// Number of equal steps of at most `spacing` [m] along a curve of `length` [m]. The edge checks and
/// the output interpolation both use it, so every returned pose is a position an edge check tested
/// (or proved valid).
int segmentSteps(double length, double spacing)
{
  // Saturated before the cast: a double beyond the int range must not be converted (UB).
  return std::max(1, static_cast<int>(std::min(std::ceil(length / spacing - 1e-9), 1e9)));
}

/**
 * True when every position of the forward Dubins curve s1->s2 at t = j/n, j = 1..n, n =
 * segmentSteps(length, step) is valid (s1 excluded, s2 included); positions within a proven-valid
 * radius of the last tested one are skipped.
 */
bool checkDubinsEdge(const ob::DubinsStateSpace& space, const ob::State* s1, const ob::State* s2,
                     const ValidityRule& rule, double step, ob::State* tmp)
{
  const double length = space.distance(s1, s2);
  if (!std::isfinite(length))
    return false;
  const auto* p2 = s2->as<Se2>();
  if (length <= 1e-9)
    return rule.valid(p2->getX(), p2->getY());
  ob::DubinsStateSpace::DubinsPath path;
  bool first = true;
  const auto* p1 = s1->as<Se2>();
  double x = p1->getX();
  double y = p1->getY();
  const int n = segmentSteps(length, step);
  const double ds = length / n;
  int j = 0;
  while (j < n)
  {
    // Arc length >= chord, so a move of at most safeRadius stays inside the proven-valid disc.
    j = std::min(n, j + std::max(1, static_cast<int>(std::floor(rule.safeRadius(x, y) / ds))));
    space.interpolate(s1, s2, static_cast<double>(j) / n, first, path, tmp);
    const auto* p = tmp->as<Se2>();
    x = p->getX();
    y = p->getY();
    if (!rule.valid(x, y))
      return false;
  }
  return true;
}

bool edgeValid(DubinsTool& tool, const Pose2D& p, const Pose2D& q, const ValidityRule& rule, double step)
{
  toState(p, tool.a);
  toState(q, tool.b);
  return checkDubinsEdge(*tool.space, tool.a, tool.b, rule, step, tool.c);
}

// ---------------------------------------------------------------------------------------------
// OMPL plug-ins
class GridValidityChecker : public ob::StateValidityChecker
{
public:
  GridValidityChecker(const ob::SpaceInformationPtr& si, const ValidityRule& rule)
    : ob::StateValidityChecker(si), rule_(rule)
  {
  }
  bool isValid(const ob::State* s) const override
  {
    const auto* p = s->as<Se2>();
    return rule_.valid(p->getX(), p->getY());
  }

private:
  const ValidityRule& rule_;
};

/// Checks Dubins edges at most `step` apart (half a cell) instead of OMPL's 1% of the space extent.
class DubinsEdgeValidator : public ob::MotionValidator
{
public:
  DubinsEdgeValidator(const ob::SpaceInformationPtr& si, const ValidityRule& rule, double step)
    : ob::MotionValidator(si)
    , space_(si->getStateSpace()->as<ob::DubinsStateSpace>())
    , rule_(rule)
    , step_(step)
    , tmp_(si->allocState())
  {
  }
  ~DubinsEdgeValidator() override { si_->freeState(tmp_); }

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override
  {
    const bool ok = checkDubinsEdge(*space_, s1, s2, rule_, step_, tmp_);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override
  {
    const double length = space_->distance(s1, s2);
    ob::DubinsStateSpace::DubinsPath path;
    bool first = true;
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
    for (int i = 1; i <= n; ++i)
    {
      space_->interpolate(s1, s2, static_cast<double>(i) / n, first, path, tmp_);
      const auto* p = tmp_->as<Se2>();
      if (!rule_.valid(p->getX(), p->getY()))
      {
        const double t = static_cast<double>(i - 1) / n;
        if (last_valid.first)
          space_->interpolate(s1, s2, t, first, path, last_valid.first);
        last_valid.second = t;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

private:
  const ob::DubinsStateSpace* space_;
  const ValidityRule& rule_;
  double step_;
  ob::State* tmp_;
};

/// Uniform samples over the valid cells only (a sample in a wall is wasted work for RRT*), seeded.
class FreeCellSampler : public ob::StateSampler
{
public:
  /// @param guide poses along a grid shortest path start -> goal (heading along the path); with
  ///              probability guide_bias a sample is drawn near one of them instead of uniformly
  FreeCellSampler(const ob::StateSpace* space, std::shared_ptr<const std::vector<Cell>> cells,
                  const explorer_core::GridGeometry& g, std::uint_fast32_t seed,
                  std::shared_ptr<const std::vector<Pose2D>> guide = nullptr, double guide_bias = 0.0,
                  std::shared_ptr<const std::vector<Pose2D>> chain = nullptr)
    : ob::StateSampler(space)
    , cells_(std::move(cells))
    , g_(g)
    , guide_(std::move(guide))
    , guide_bias_(guide_bias)
    , chain_(std::move(chain))
  {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override
  {
    auto* s = state->as<Se2>();
    if (chain_ && next_chain_ < chain_->size())
    {
      // The guide chain first, in order: RRT* grows it edge by edge into a first solution.
      toState((*chain_)[next_chain_++], state);
      return;
    }
    if (guide_ && !guide_->empty() && rng_.uniform01() < guide_bias_)
    {
      // Near the grid path, heading along it: the narrow passages (doors) a uniform sampler
      // rarely hits with a drivable heading.
      const Pose2D& q = (*guide_)[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(guide_->size()) - 1))];
      s->setXY(q.x + rng_.gaussian(0.0, kGuidePositionStd), q.y + rng_.gaussian(0.0, kGuidePositionStd));
      s->setYaw(explorer_core::normalizeAngle(q.yaw + rng_.gaussian(0.0, kGuideHeadingStd)));
      space_->enforceBounds(state);
      return;
    }
    const Cell& c = (*cells_)[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(cells_->size()) - 1))];
    s->setXY(g_.origin_x + (c.x + rng_.uniform01()) * g_.resolution,
             g_.origin_y + (c.y + rng_.uniform01()) * g_.resolution);
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override
  {
    const auto* n = near->as<Se2>();
    auto* s = state->as<Se2>();
    s->setXY(n->getX() + rng_.uniformReal(-distance, distance), n->getY() + rng_.uniformReal(-distance, distance));
    s->setYaw(explorer_core::normalizeAngle(n->getYaw() + rng_.uniformReal(-distance, distance)));
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override
  {
    const auto* m = mean->as<Se2>();
    auto* s = state->as<Se2>();
    s->setXY(m->getX() + rng_.gaussian(0.0, std_dev), m->getY() + rng_.gaussian(0.0, std_dev));
    s->setYaw(explorer_core::normalizeAngle(m->getYaw() + rng_.gaussian(0.0, std_dev)));
    space_->enforceBounds(state);
  }

private:
  static constexpr double kGuidePositionStd = 0.1;  ///< [m]
  static constexpr double kGuideHeadingStd = 0.3;   ///< [rad]
  std::shared_ptr<const std::vector<Cell>> cells_;
  explorer_core::GridGeometry g_;
  std::shared_ptr<const std::vector<Pose2D>> guide_;
  double guide_bias_;
  std::shared_ptr<const std::vector<Pose2D>> chain_;
  std::size_t next_chain_{0};
};

/**
 * The grid shortest path hugs the inflated obstacles (it touches their border at every corner and
 * door jamb), where Dubins curves between poses on it cut into invalid space. Each cell is moved to
 * the nearest cell within `window` cells whose clearance reaches required + extra (or, if none does,
 * the cell of largest clearance in the window): corners get rounded off with room to spare and doors
 * are crossed on their centre line. The window is smaller than the required clearance, so a point
 * never jumps through a wall.
 */
std::vector<Cell> retractGuide(const ValidityRule& rule, const std::vector<Cell>& path, double required, double extra)
{
  const MapSnapshot& map = rule.map();
  const auto& g = map.geometry();
  const int window = std::max(0, static_cast<int>(std::floor(std::min(extra + 0.5 * required, required) / g.resolution)));
  const float target = static_cast<float>(required + extra);
  std::vector<Cell> out;
  out.reserve(path.size());
  for (const Cell& c : path)
  {
    if (map.clearance(c.x, c.y) >= target)
    {
      out.push_back(c);
      continue;
    }
    Cell best = c;
    float best_clear = map.clearance(c.x, c.y);
    int best_d2 = std::numeric_limits<int>::max();  // of a cell reaching the target
    for (int dy = -window; dy <= window; ++dy)
      for (int dx = -window; dx <= window; ++dx)
      {
        const int d2 = dx * dx + dy * dy;
        const int x = c.x + dx, y = c.y + dy;
        if (d2 > window * window || !g.contains(x, y) ||
            !rule.valid(g.cellCenterX(x), g.cellCenterY(y)))
          continue;
        const float clear = map.clearance(x, y);
        if (clear >= target ? d2 < best_d2 : best_d2 == std::numeric_limits<int>::max() && clear > best_clear)
        {
          if (clear >= target)
            best_d2 = d2;
          best = Cell{x, y};
          best_clear = clear;
        }
      }
    out.push_back(best);
  }
  return out;
}

constexpr double kGuideExtraClearance = 0.25;  ///< [m] sought beyond the required clearance along the guide
constexpr double kChainBudgetShare = 0.3;      ///< the guide chain stops growing after this share of the budget

/// Poses along a grid path, each heading towards the path a few cells further on.
std::vector<Pose2D> guidePoses(const explorer_core::GridGeometry& g, const std::vector<Cell>& path)
{
  constexpr std::size_t kAhead = 4;  // cells: smooths the 45-degree steps of the grid path
  std::vector<Pose2D> poses;
  poses.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const Cell& a = path[i >= kAhead ? i - kAhead : 0];
    const Cell& b = path[std::min(path.size() - 1, i + kAhead)];
    poses.push_back(Pose2D{g.cellCenterX(path[i].x), g.cellCenterY(path[i].y),
                           std::atan2(static_cast<double>(b.y - a.y), static_cast<double>(b.x - a.x))});
  }
  return poses;
}

/**
 * A chain of guide poses, start to goal, that RRT* can grow edge by edge when they are its first
 * samples: each pose is the farthest guide pose within `range` (Dubins) whose nearest chain pose
 * (under the Dubins distance, as RRT*'s nearest-neighbour step picks it) reaches it by a valid edge.
 * Where no guide pose ahead can be reached, the chain skips a little ahead and goes on: the samples
 * are then only hints, and RRT* repairs the gap by its own sampling.
 */
std::vector<Pose2D> guideChain(DubinsTool& tool, const ValidityRule& rule, double step, double range,
                               const std::vector<Pose2D>& roots, const std::vector<Pose2D>& guide, const Pose2D& goal,
                               bool use_goal_heading, const std::function<bool()>& out_of_time)
{
  std::vector<Pose2D> chain;
  if (guide.size() < 2)
    return chain;
  std::vector<Pose2D> nodes = roots;
  const auto reachable = [&](const Pose2D& q) {
    double best = std::numeric_limits<double>::infinity();
    const Pose2D* from = nullptr;
    for (const Pose2D& n : nodes)
    {
      const double d = tool.distance(n, q);
      if (d < best)
        best = d, from = &n;
    }
    return from && best <= 0.999 * range && edgeValid(tool, *from, q, rule, step);
  };
  const double res = rule.map().geometry().resolution;
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.2 / res)));
  const std::size_t span = static_cast<std::size_t>(std::ceil(range / res));
  std::size_t i = 0;
  const std::size_t last = guide.size() - 1;
  while (i < last && !out_of_time())
  {
    std::size_t next = 0;
    for (std::size_t j = std::min(last, i + span); j > i; j = j > i + stride ? j - stride : i)
    {
      Pose2D q = guide[j];
      if (j == last)
        q = use_goal_heading ? goal : Pose2D{goal.x, goal.y, q.yaw};
      if (reachable(q))
      {
        next = j;
        chain.push_back(q);
        nodes.push_back(q);
        break;
      }
    }
    if (next == 0)
    {
      next = std::min(last, i + stride);  // a gap: a hint only, not a tree node
      chain.push_back(next == last && use_goal_heading ? goal : guide[next]);
    }
    i = next;
  }
  return chain;
}

/// Goal position within a tolerance, heading free; goal-biased samples take a random heading.
class GoalPoint : public ob::GoalSampleableRegion
{
public:
  GoalPoint(const ob::SpaceInformationPtr& si, double x, double y, double tolerance, std::uint_fast32_t seed)
    : ob::GoalSampleableRegion(si), x_(x), y_(y)
  {
    setThreshold(tolerance);
    rng_.setLocalSeed(seed);
  }
  double distanceGoal(const ob::State* st) const override
  {
    const auto* s = st->as<Se2>();
    return std::hypot(s->getX() - x_, s->getY() - y_);
  }
  void sampleGoal(ob::State* st) const override
  {
    auto* s = st->as<Se2>();
    s->setXY(x_, y_);
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  unsigned maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

private:
  double x_, y_;
  mutable ompl::RNG rng_;
};

/// RRTstar with a seedable goal-bias RNG and access to its current best path.
class TrackedRRTstar : public og::RRTstar
{
public:
  using og::RRTstar::RRTstar;
  void seed(std::uint_fast32_t s) { rng_.setLocalSeed(s); }
  bool solved() const { return bestGoalMotion_ != nullptr; }
  /// Start -> goal states of the best solution so far; empty when none.
  std::vector<Pose2D> bestPath() const
  {
    std::vector<Pose2D> path;
    for (const Motion* m = bestGoalMotion_; m; m = m->parent)
      path.push_back(fromState(m->state));
    std::reverse(path.begin(), path.end());
    return path;
  }
  std::size_t treeSize() const { return nn_ ? nn_->size() : 0; }
};

// ---------------------------------------------------------------------------------------------
// Post-processing: our own, since PathSimplifier skips shortcutting for a non-metric space.
struct PostProcessor
{
  DubinsTool& tool;
  const ValidityRule& rule;
  double step;
  /// Clearance [m] below which an edge pays `weight` [1/m] per metre of clearance missing per metre
  /// driven (PlannerParams::preferred_clearance); weight 0: cost = length.
  double preferred{0.0};
  double weight{0.0};
  double cost_step{0.1};  ///< [m] sampling of that integral

  std::vector<double> lengths(const std::vector<Pose2D>& w)
  {
    std::vector<double> l;
    for (std::size_t i = 0; i + 1 < w.size(); ++i)
      l.push_back(tool.distance(w[i], w[i + 1]));
    return l;
  }

  /// Length [m] of the Dubins edge a -> b plus weight * the integral of the clearance it lacks.
  double cost(const Pose2D& a, const Pose2D& b)
  {
    toState(a, tool.a);
    toState(b, tool.b);
    const double length = tool.space->distance(tool.a, tool.b);
    if (!(weight > 0.0) || !(length > 1e-9) || !std::isfinite(length))
      return length;
    const auto& map = rule.map();
    const auto& g = map.geometry();
    const int n = segmentSteps(length, cost_step);
    ob::DubinsStateSpace::DubinsPath path;
    bool first = true;
    double lack = 0.0;
    for (int i = 0; i < n; ++i)  // the middles of n equal steps
    {
      tool.space->interpolate(tool.a, tool.b, (i + 0.5) / n, first, path, tool.c);
      const auto* p = tool.c->as<Se2>();
      if (!g.containsWorld(p->getX(), p->getY()))
        continue;  // such an edge is invalid anyway
      const Cell cell = g.worldToCell(p->getX(), p->getY());
      lack += std::max(0.0, preferred - static_cast<double>(map.clearance(cell.x, cell.y)));
    }
    return length + weight * lack * length / n;
  }

  std::vector<double> costs(const std::vector<Pose2D>& w)
  {
    std::vector<double> c;
    for (std::size_t i = 0; i + 1 < w.size(); ++i)
      c.push_back(cost(w[i], w[i + 1]));
    return c;
  }

  /// Greedy vertex reduction: from each kept vertex jump to the farthest one whose direct Dubins
  /// edge is valid, no longer than the detour it replaces and of no higher cost.
  void reduceVertices(std::vector<Pose2D>& w)
  {
    if (w.size() < 3)
      return;
    const std::vector<double> l = lengths(w);
    const std::vector<double> ec = costs(w);
    std::vector<double> cum(w.size(), 0.0), cum_cost(w.size(), 0.0);
    for (std::size_t i = 1; i < w.size(); ++i)
    {
      cum[i] = cum[i - 1] + l[i - 1];
      cum_cost[i] = cum_cost[i - 1] + ec[i - 1];
    }
    std::vector<Pose2D> out{w.front()};
    std::size_t i = 0;
    while (i + 1 < w.size())
    {
      std::size_t next = i + 1;
      for (std::size_t j = w.size() - 1; j > i + 1; --j)
      {
        const double direct = tool.distance(w[i], w[j]);
        if (direct <= cum[j] - cum[i] + 1e-9 && edgeValid(tool, w[i], w[j], rule, step) &&
            cost(w[i], w[j]) <= cum_cost[j] - cum_cost[i] + 1e-9)
        {
          next = j;
          break;
        }
      }
      out.push_back(w[next]);
      i = next;
    }
    w.swap(out);
  }

  /// Random shortcuts between two points anywhere on the path (states taken on the curves, with
  /// their tangent headings), accepted when all three new edges are valid and the path's cost
  /// (length, plus the clearance it lacks when weight > 0) gets lower.
  void shortcut(std::vector<Pose2D>& w, int attempts, std::mt19937& rng,
                const std::chrono::steady_clock::time_point& deadline)
  {
    std::vector<double> ec = costs(w);
    for (int a = 0; a < attempts && w.size() >= 2; ++a)
    {
      if (std::chrono::steady_clock::now() >= deadline)
        return;
      const std::vector<double> l = lengths(w);
      std::vector<double> cum(w.size(), 0.0);
      for (std::size_t i = 1; i < w.size(); ++i)
        cum[i] = cum[i - 1] + l[i - 1];
      const double total = cum.back();
      if (total <= 1e-6)
        return;
      std::uniform_real_distribution<double> u(0.0, total);
      double s1 = u(rng);
      double s2 = u(rng);
      if (s1 > s2)
        std::swap(s1, s2);
      if (s2 - s1 < 1e-3)
        continue;
      const auto seg = [&](double s) {
        std::size_t k = static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin());
        return std::min(k == 0 ? 0 : k - 1, w.size() - 2);
      };
      const std::size_t k = seg(s1);
      const std::size_t m = seg(s2);
      if (k == m)
        continue;
      const Pose2D A = l[k] > 0 ? tool.interpolate(w[k], w[k + 1], (s1 - cum[k]) / l[k]) : w[k];
      const Pose2D B = l[m] > 0 ? tool.interpolate(w[m], w[m + 1], (s2 - cum[m]) / l[m]) : w[m];
      const double before = cum[m + 1] - cum[k];
      const double d1 = tool.distance(w[k], A);
      const double d2 = tool.distance(A, B);
      const double d3 = tool.distance(B, w[m + 1]);
      if (d1 + d2 + d3 >= before - 1e-4)
        continue;
      if (!edgeValid(tool, A, B, rule, step) || !edgeValid(tool, w[k], A, rule, step) ||
          !edgeValid(tool, B, w[m + 1], rule, step))
        continue;
      double cost_before = 0.0;
      for (std::size_t e = k; e <= m; ++e)
        cost_before += ec[e];
      const double c1 = cost(w[k], A), c2 = cost(A, B), c3 = cost(B, w[m + 1]);
      if (c1 + c2 + c3 >= cost_before - 1e-4)
        continue;
      std::vector<Pose2D> out(w.begin(), w.begin() + static_cast<long>(k) + 1);
      out.push_back(A);
      out.push_back(B);
      out.insert(out.end(), w.begin() + static_cast<long>(m) + 1, w.end());
      w.swap(out);
      std::vector<double> out_cost(ec.begin(), ec.begin() + static_cast<long>(k));
      out_cost.insert(out_cost.end(), {c1, c2, c3});
      out_cost.insert(out_cost.end(), ec.begin() + static_cast<long>(m) + 1, ec.end());
      ec.swap(out_cost);
    }
  }
};

}  // namespace

double dubinsDistance(const Pose2D& a, const Pose2D& b, double r)
{
  DubinsTool tool(r);
  return tool.distance(a, b);
}

double dubinsDistanceToPoint(const Pose2D& a, double bx, double by, double r)
{
  DubinsTool tool(r);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 360; ++i)
    best = std::min(best, tool.distance(a, Pose2D{bx, by, -M_PI + i * M_PI / 180.0}));
  return best;
}

std::vector<Pose2D> sampleDubins(const Pose2D& a, const Pose2D& b, double r, double spacing)
{
  constexpr double kMaxSamples = 1e7;
  DubinsTool tool(r);
  std::vector<Pose2D> out;
  const double length = tool.distance(a, b);
  if (!(length > 1e-9) || !(length / spacing <= kMaxSamples))
    return out;
  const int n = segmentSteps(length, spacing);
  toState(a, tool.a);
  toState(b, tool.b);
  ob::DubinsStateSpace::DubinsPath path;
  bool first = true;
  for (int i = 0; i < n; ++i)
  {
    tool.space->interpolate(tool.a, tool.b, static_cast<double>(i) / n, first, path, tool.c);
    out.push_back(fromState(tool.c));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
DubinsPlanner::DubinsPlanner(const PlannerParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("explorer_planner: " + why);
  thresholds_.free_max = params_.free_max;
  thresholds_.occupied_min = params_.occupied_min;
  initOmpl(params_.seed);
}

void DubinsPlanner::setMap(const explorer_core::OccupancyGrid& grid)
{
  auto snapshot = std::make_shared<const MapSnapshot>(grid, thresholds_);
  std::lock_guard<std::mutex> lock(map_mutex_);
  map_ = std::move(snapshot);
}

bool DubinsPlanner::hasMap() const { return map() != nullptr; }

std::shared_ptr<const MapSnapshot> DubinsPlanner::map() const
{
  std::lock_guard<std::mutex> lock(map_mutex_);
  return map_;
}

namespace
{
std::string fmtPose(const Pose2D& p)
{
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return s.str();
}

/// What is wrong with a pose as a start or goal under `rule`.
enum class PoseIssue
{
  kNone,
  kNotFinite,
  kOutsideMap,
  kInObstacle,
  kInUnknown,  ///< unknown cells that unknown_policy forbids
  kTooClose    ///< known free, but nearer an obstacle than the rule's clearance
};

PoseIssue poseIssue(const ValidityRule& rule, const Pose2D& p)
{
  const auto& g = rule.map().geometry();
  if (!explorer_core::isFinite(p))
    return PoseIssue::kNotFinite;
  if (!g.containsWorld(p.x, p.y))
    return PoseIssue::kOutsideMap;
  const Cell c = g.worldToCell(p.x, p.y);
  if (rule.map().obstacle(c.x, c.y))
    return PoseIssue::kInObstacle;
  if (rule.valid(p.x, p.y))
    return PoseIssue::kNone;
  if (rule.map().unknown(c.x, c.y) && rule.margin(p.x, p.y) == -std::numeric_limits<double>::infinity())
    return PoseIssue::kInUnknown;
  return PoseIssue::kTooClose;
}

/// Why a pose is refused, or empty when it is valid.
std::string poseProblem(const ValidityRule& rule, const Pose2D& p, double required)
{
  const PoseIssue issue = poseIssue(rule, p);
  if (issue == PoseIssue::kNone)
    return "";
  if (issue == PoseIssue::kNotFinite)
    return "is not finite";
  const auto& g = rule.map().geometry();
  if (issue == PoseIssue::kOutsideMap)
    return "is outside the map (" + g.describe() + ")";
  const Cell c = g.worldToCell(p.x, p.y);
  std::ostringstream s;
  s << "(cell " << c.x << "," << c.y << ")";
  if (issue == PoseIssue::kInObstacle)
    return "is inside an obstacle " + s.str();
  if (issue == PoseIssue::kInUnknown)
    return "is in unknown space, which unknown_policy forbids " + s.str();
  s.precision(3);
  s << ": clearance " << rule.map().clearance(c.x, c.y) << " m < " << required << " m";
  return "is too close to an obstacle " + s.str();
}

double pathLength(DubinsTool& tool, const std::vector<Pose2D>& w)
{
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    l += tool.distance(w[i], w[i + 1]);
  return l;
}

/// Ends the path exactly at the goal when a valid Dubins edge gets there (heading free: the
/// heading of the last vertex or the direction to the goal, whichever gives the shorter edge).
void finishAtGoal(DubinsTool& tool, const ValidityRule& rule, double step, std::vector<Pose2D>& w, const Pose2D& goal,
                  bool use_heading)
{
  const Pose2D last = w.back();
  if (std::hypot(last.x - goal.x, last.y - goal.y) < 1e-6 &&
      (!use_heading || std::abs(explorer_core::normalizeAngle(last.yaw - goal.yaw)) < 1e-6))
    return;
  std::vector<Pose2D> candidates;
  if (use_heading)
    candidates.push_back(goal);
  else
  {
    candidates.push_back(Pose2D{goal.x, goal.y, last.yaw});
    candidates.push_back(Pose2D{goal.x, goal.y, std::atan2(goal.y - last.y, goal.x - last.x)});
  }
  double best = std::numeric_limits<double>::infinity();
  const Pose2D* chosen = nullptr;
  for (const Pose2D& c : candidates)
  {
    const double d = tool.distance(last, c);
    if (d < best && edgeValid(tool, last, c, rule, step))
    {
      best = d;
      chosen = &c;
    }
  }
  if (chosen)
    w.push_back(*chosen);
}

/// First pose at or after `from` that is invalid, testing points at most half a cell apart between
/// consecutive poses (a failure between i and i+1 reports i+1); -1 when all pass.
int blockedIndex(const ValidityRule& rule, const std::vector<Pose2D>& path, std::size_t from)
{
  const double step = 0.5 * rule.map().geometry().resolution;
  for (std::size_t i = from; i < path.size(); ++i)
  {
    if (!rule.valid(path[i].x, path[i].y))
      return static_cast<int>(i);
    if (i + 1 < path.size())
    {
      const double d = std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
      const int n = static_cast<int>(std::ceil(d / step));
      for (int k = 1; k < n; ++k)
      {
        const double t = static_cast<double>(k) / n;
        if (!rule.valid(path[i].x + t * (path[i + 1].x - path[i].x), path[i].y + t * (path[i + 1].y - path[i].y)))
          return static_cast<int>(i + 1);
      }
    }
  }
  return -1;
}

std::vector<Pose2D> interpolatePath(const std::vector<Pose2D>& w, double r, double spacing)
{
  std::vector<Pose2D> out;
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
  {
    const auto part = sampleDubins(w[i], w[i + 1], r, spacing);
    out.insert(out.end(), part.begin(), part.end());
  }
  if (!w.empty())
    out.push_back(w.back());
  return out;
}
}  // namespace

PlanResult DubinsPlanner::plan(const PlanRequest& req) const
{
  PlanResult first = planWith(req, params_);
  first.safety_margin = params_.safety_margin;
  if (!(params_.narrow_safety_margin < params_.safety_margin))
    return first;
  // A passage too narrow for the full margin gets the second try (NO_SOLUTION), and so does a long
  // detour around one (a path much longer than the lower bound), and a goal inside such a passage
  // (GOAL_INVALID: too close to an obstacle for the full margin, with no position that keeps it
  // within goal_search_radius; the frontier detector calls it reachable with the narrow margin).
  // A goal inside an obstacle, in forbidden unknown space or off the map keeps its refusal, and so
  // does a start too close to an obstacle (start_escape_radius handles it).
  const double ratio = params_.narrow_detour_ratio;
  const bool detour = first.status == PlanStatus::kSuccess && ratio > 0.0 &&
                      first.stats.final_length > ratio * first.stats.lower_bound;
  bool goal_too_close = false;
  if (first.status == PlanStatus::kGoalInvalid)
    if (const auto map = this->map())
      goal_too_close = poseIssue(ValidityRule(*map, params_, req.start), req.goal) == PoseIssue::kTooClose;
  if (first.status != PlanStatus::kNoSolution && !goal_too_close && !detour)
    return first;
  PlannerParams narrow = params_;
  narrow.safety_margin = params_.narrow_safety_margin;
  PlanResult second = planWith(req, narrow);
  if (second.status != PlanStatus::kSuccess)
  {
    // The full-margin result says more (and its partial path keeps the margin); the message says
    // that the narrow margin was tried too.
    first.stats.planning_time += second.stats.planning_time;
    if (!detour)
    {
      const std::string prefix = "planner: ";
      const bool prefixed = second.message.compare(0, prefix.size(), prefix) == 0;
      first.message +=
          " (keeping narrow_safety_margin: " + second.message.substr(prefixed ? prefix.size() : 0) + ")";
    }
    return first;
  }
  if (detour && !(ratio * second.stats.final_length < first.stats.final_length))
  {
    first.stats.planning_time += second.stats.planning_time;
    return first;  // the narrow passage saves too little to give up the margin
  }
  second.safety_margin = narrow.safety_margin;
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << "narrow passage: the path keeps " << narrow.safety_margin << " m beyond the robot radius (";
  if (detour)
    s << "keeping " << params_.safety_margin << " m it is " << first.stats.final_length << " m long)";
  else
    s << first.message << ")";
  second.message = s.str();
  second.stats.planning_time += first.stats.planning_time;
  return second;
}

PlanResult DubinsPlanner::planWith(const PlanRequest& req, const PlannerParams& P) const
{
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const double cpu0 = req.cpu_time ? threadCpuSeconds() : 0.0;
  const auto elapsed = [&] {
    return req.cpu_time ? threadCpuSeconds() - cpu0 : std::chrono::duration<double>(Clock::now() - t0).count();
  };
  PlanResult result;

  const double budget = req.time_budget > 0.0 ? req.time_budget : P.time_budget;
  const int max_iter = req.max_iterations > 0 ? req.max_iterations : P.max_iterations;
  const double early = req.early_stop_ratio >= 0.0 ? req.early_stop_ratio : P.early_stop_ratio;
  if (!std::isfinite(req.time_budget) || !std::isfinite(req.early_stop_ratio))
  {
    result.status = PlanStatus::kInvalidRequest;
    result.message = "planner: time_budget and early_stop_ratio must be finite";
    return result;
  }
  const auto map = this->map();
  if (!map)
  {
    result.status = PlanStatus::kNoMap;
    result.message = "planner: no map received yet";
    return result;
  }
  const auto& g = map->geometry();
  const ValidityRule rule(*map, P, req.start);
  const std::string start_problem = poseProblem(rule, req.start, P.clearance());
  if (!start_problem.empty())
  {
    result.status = PlanStatus::kStartInvalid;
    result.message = "planner: start " + fmtPose(req.start) + " " + start_problem;
    return result;
  }
  PlanRequest moved;  // the request with its goal moved to a valid position, when it had to be
  const std::string goal_problem = poseProblem(rule, req.goal, P.clearance());
  if (!goal_problem.empty())
  {
    // The nearest valid cell centre within goal_search_radius, if any.
    std::optional<Pose2D> nearest;
    // Only a goal within the radius of the map can have a valid cell within the radius; farther
    // ones would put the centre cell near INT_MIN/INT_MAX, and centre + d overflow.
    const double R = P.goal_search_radius;
    const bool near_map = req.goal.x >= g.origin_x - R && req.goal.x <= g.origin_x + g.width * g.resolution + R &&
                          req.goal.y >= g.origin_y - R && req.goal.y <= g.origin_y + g.height * g.resolution + R;
    if (R > 0.0 && near_map)
    {
      const int reach = static_cast<int>(std::ceil(P.goal_search_radius / g.resolution));
      const auto centre = g.worldToCell(req.goal.x, req.goal.y);
      double best = P.goal_search_radius;
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
        {
          const Pose2D p{g.cellCenterX(centre.x + dx), g.cellCenterY(centre.y + dy), req.goal.yaw};
          const double d = std::hypot(p.x - req.goal.x, p.y - req.goal.y);
          if (d <= best && poseProblem(rule, p, P.clearance()).empty())
          {
            best = d;
            nearest = p;
          }
        }
    }
    if (!nearest)
    {
      result.status = PlanStatus::kGoalInvalid;
      result.message = "planner: goal " + fmtPose(req.goal) + " " + goal_problem +
                       (P.goal_search_radius > 0.0 ? " (no valid position within goal_search_radius)" : "");
      return result;
    }
    moved = req;
    moved.goal = *nearest;
    result.goal_moved = true;
    result.message = "planner: goal " + fmtPose(req.goal) + " " + goal_problem + "; moved to " + fmtPose(*nearest);
  }
  const PlanRequest& q = result.goal_moved ? moved : req;

  DubinsTool tool(P.turning_radius);
  // Edge checks and output poses share one spacing: at most path_spacing and half a cell.
  const double step = std::min(P.path_spacing, 0.5 * g.resolution);
  const Pose2D start{req.start.x, req.start.y, explorer_core::normalizeAngle(req.start.yaw)};
  const Pose2D goal{q.goal.x, q.goal.y, explorer_core::normalizeAngle(q.goal.yaw)};
  result.stats.lower_bound = req.use_goal_heading ? tool.distance(start, goal)
                                                  : dubinsDistanceToPoint(start, goal.x, goal.y, P.turning_radius);
  PostProcessor post{tool, rule, step};
  if (P.preferred_clearance > 0.0 && P.clearance_weight > 0.0)
  {
    post.preferred = P.clearance() + P.preferred_clearance;
    post.weight = P.clearance_weight;
    post.cost_step = std::max(step, g.resolution);
  }
  const int query_seed = req.seed >= 0 ? req.seed : P.seed;
  std::mt19937 shortcut_rng(static_cast<std::uint32_t>(query_seed) * 2654435761u + 17u);

  // Post-processing shared by the final path and the benchmark checkpoints.
  auto postProcess = [&](std::vector<Pose2D> w, bool finish, Clock::time_point deadline) {
    if (finish)
      finishAtGoal(tool, rule, step, w, goal, req.use_goal_heading);
    post.reduceVertices(w);
    post.shortcut(w, P.shortcut_attempts, shortcut_rng, deadline);
    post.reduceVertices(w);
    return w;
  };

  // Trivial query: already at the goal.
  if (std::hypot(goal.x - start.x, goal.y - start.y) <= P.goal_tolerance &&
      (!req.use_goal_heading || result.stats.lower_bound <= P.goal_tolerance))
  {
    result.waypoints = {start};
    finishAtGoal(tool, rule, step, result.waypoints, goal, req.use_goal_heading);
    result.path = interpolatePath(result.waypoints, P.turning_radius, step);
    result.stats.final_length = pathLength(tool, result.waypoints);
    result.stats.first_solution_time = result.stats.planning_time = elapsed();
    result.status = PlanStatus::kSuccess;
    result.message = "planner: start is within goal_tolerance of the goal";
    return result;
  }

  // OMPL problem: bounds from the map, our validity checker, motion validator and sampler.
  auto space = std::make_shared<detail::SafeDubinsStateSpace>(P.turning_radius);
  space->enableWordCache();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x);
  bounds.setHigh(0, g.origin_x + g.width * g.resolution);
  bounds.setLow(1, g.origin_y);
  bounds.setHigh(1, g.origin_y + g.height * g.resolution);
  space->setBounds(bounds);
  auto cells = std::make_shared<std::vector<Cell>>();
  std::vector<uint8_t> passable(g.size(), 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (rule.valid(g.cellCenterX(cx), g.cellCenterY(cy)))
      {
        cells->push_back(Cell{cx, cy});
        passable[g.index(cx, cy)] = 1;
      }
  if (cells->empty())
    cells->push_back(g.worldToCell(start.x, start.y));
  std::vector<Pose2D> roots;
  for (int k = 0; k < P.start_headings; ++k)
    roots.push_back(
        Pose2D{start.x, start.y, explorer_core::normalizeAngle(start.yaw + 2.0 * M_PI * k / P.start_headings)});
  // The grid search of the guide also tells whether there is a way at all: when the goal's cell
  // cannot be reached from the start's over valid cells (8 neighbours, no corner cutting: the
  // frontier wavefront's rule), no path keeps this clearance, and RRT* would spend its whole budget
  // (seconds, with the tree spread over the building) finding that out.
  const auto grid_path =
      explorer_core::shortestGridPath(g, passable, g.worldToCell(start.x, start.y), g.worldToCell(goal.x, goal.y));
  if (grid_path.empty())
  {
    std::ostringstream s;
    s.precision(3);
    s << "no way to the goal " << fmtPose(goal) << " keeps " << P.clearance()
      << " m of clearance: on the map's grid its cell is cut off from the start's";
    result.status = PlanStatus::kNoSolution;
    result.message = result.goal_moved ? result.message + "; " + s.str() : "planner: " + s.str();
    result.stats.planning_time = elapsed();
    return result;
  }
  std::shared_ptr<const std::vector<Pose2D>> guide, chain;
  if (P.guide_bias > 0.0)
  {
    guide = std::make_shared<const std::vector<Pose2D>>(guidePoses(g, grid_path));
    chain = std::make_shared<const std::vector<Pose2D>>(
        guideChain(tool, rule, step, P.range, roots,
                   guidePoses(g, retractGuide(rule, grid_path, P.clearance(), kGuideExtraClearance)), goal,
                   req.use_goal_heading, [&] { return elapsed() > kChainBudgetShare * budget; }));
  }
  const auto seed = static_cast<std::uint_fast32_t>(query_seed);
  const double guide_bias = P.guide_bias;
  space->setStateSamplerAllocator([cells, g, seed, guide, guide_bias, chain](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<FreeCellSampler>(s, cells, g, seed * 7919u + 1u, guide, guide_bias, chain);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GridValidityChecker>(si, rule));
  si->setMotionValidator(std::make_shared<DubinsEdgeValidator>(si, rule, step));
  si->setStateValidityCheckingResolution(std::min(1.0, step / std::max(1e-9, space->getMaximumExtent())));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  for (const Pose2D& root : roots)
  {
    ob::ScopedState<> s(space);
    toState(root, s.get());
    pdef->addStartState(s);
  }
  if (req.use_goal_heading)
  {
    auto gs = std::make_shared<ob::GoalState>(si);
    ob::ScopedState<> s(space);
    toState(goal, s.get());
    gs->setState(s);
    gs->setThreshold(P.goal_tolerance);
    pdef->setGoal(gs);
  }
  else
    pdef->setGoal(std::make_shared<GoalPoint>(si, goal.x, goal.y, P.goal_tolerance, seed * 104729u + 3u));
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(early > 0.0 ? result.stats.lower_bound * (1.0 + early)
                                                   : -std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);
  double first_solution = -1.0;
  int first_solution_iteration = -1;
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner* pl, const std::vector<const ob::State*>&, const ob::Cost) {
        if (first_solution < 0.0)
        {
          first_solution = elapsed();
          first_solution_iteration = static_cast<int>(static_cast<const og::RRTstar*>(pl)->numIterations());
        }
      });

  auto planner = std::make_shared<TrackedRRTstar>(si);
  planner->setGoalBias(P.goal_bias);
  planner->setRange(P.range);
  planner->setRewireFactor(P.rewire_factor);
  planner->setProblemDefinition(pdef);
  detail::nn_layout = detail::NnLayout{g.origin_x, g.origin_y, g.width * g.resolution, g.height * g.resolution,
                                       std::max(0.5, 2.0 * P.turning_radius)};
  planner->setNearestNeighbors<detail::GridNearestNeighbors>();
  planner->seed(seed * 31u + 5u);

  // Termination: iterations or time, whichever first (RRT* checks this once per iteration); the
  // last 10% of the budget is kept for post-processing.
  const double rrt_budget = 0.9 * budget;
  std::vector<int> iter_cp = req.iteration_checkpoints;
  std::vector<double> time_cp = req.time_checkpoints;
  std::sort(iter_cp.begin(), iter_cp.end());
  std::sort(time_cp.begin(), time_cp.end());
  std::vector<std::pair<Checkpoint, std::vector<Pose2D>>> snaps;
  std::size_t next_iter = 0, next_time = 0;
  double last_checked_cost = std::numeric_limits<double>::quiet_NaN();
  long solved_at_iteration = -1;
  const ob::PlannerTerminationCondition ptc([&] {
    const unsigned it = planner->numIterations();
    const double t = elapsed();
    while (next_iter < iter_cp.size() && static_cast<int>(it) >= iter_cp[next_iter])
    {
      Checkpoint c;
      c.at = iter_cp[next_iter++];
      snaps.emplace_back(c, planner->bestPath());
    }
    while (next_time < time_cp.size() && t >= time_cp[next_time])
    {
      Checkpoint c;
      c.is_time = true;
      c.at = time_cp[next_time++];
      snaps.emplace_back(c, planner->bestPath());
    }
    if (static_cast<int>(it) >= max_iter || t >= rrt_budget)
      return true;
    if (P.improve_iterations > 0 && planner->solved())
    {
      if (solved_at_iteration < 0)
        solved_at_iteration = it;
      if (static_cast<long>(it) - solved_at_iteration >= P.improve_iterations)
        return true;
    }
    // Early stop: when the tree's best path improves, vertex reduction alone (cheap) may already
    // bring it within early_stop_ratio of the Dubins lower bound; RRT*'s own cost rarely gets there.
    if (early > 0.0 && planner->solved() && planner->bestCost().value() != last_checked_cost)
    {
      last_checked_cost = planner->bestCost().value();
      std::vector<Pose2D> w = planner->bestPath();
      finishAtGoal(tool, rule, step, w, goal, req.use_goal_heading);
      post.reduceVertices(w);
      if (pathLength(tool, w) <= (1.0 + early) * result.stats.lower_bound)
        return true;
    }
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);

  result.stats.iterations = planner->numIterations();
  result.stats.tree_nodes = static_cast<unsigned>(planner->treeSize());
  result.stats.first_solution_time = first_solution;
  result.stats.first_solution_iteration = first_solution_iteration;
  {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    for (unsigned v = 0; v < data.numVertices(); ++v)
    {
      std::vector<unsigned> out;
      data.getEdges(v, out);
      for (unsigned e : out)
        result.tree.emplace_back(fromState(data.getVertex(v).getState()), fromState(data.getVertex(e).getState()));
    }
  }

  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  std::vector<Pose2D> raw;
  if (exact || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
  {
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (const ob::State* s : path->getStates())
      raw.push_back(fromState(s));
  }
  if (raw.empty() || (!exact && raw.size() < 2))
  {
    result.status = PlanStatus::kNoSolution;
    result.message = "planner: no path to the goal after " + std::to_string(result.stats.iterations) + " iterations";
    result.stats.planning_time = elapsed();
    return result;
  }
  result.stats.cost = pathLength(tool, raw);

  // (On the CPU clock this wall-clock deadline is conservative: wall time passes at least as fast.)
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget - elapsed()));
  std::vector<Pose2D> w = postProcess(raw, exact, deadline);
  std::vector<Pose2D> poses = interpolatePath(w, P.turning_radius, step);
  // Revalidation of what is returned, with the very check firstBlockedIndex() applies, so that a
  // fresh path is never reported blocked on the map it was planned on. Sampling the curves at other
  // points than the edge checks did can touch a cell they skipped: then the RRT* path is tried.
  if (blockedIndex(rule, poses, 0) >= 0)
  {
    w = raw;
    poses = interpolatePath(w, P.turning_radius, step);
    if (blockedIndex(rule, poses, 0) >= 0)
    {
      result.status = PlanStatus::kNoSolution;
      result.message = "planner: the path failed revalidation at the output spacing";
      result.stats.planning_time = elapsed();
      return result;
    }
  }
  result.waypoints = w;
  result.path = std::move(poses);
  result.stats.final_length = pathLength(tool, w);
  result.partial = !exact;
  result.status = exact ? PlanStatus::kSuccess : PlanStatus::kNoSolution;
  {
    std::ostringstream s;
    s.precision(3);
    s << std::fixed << "planner: " << (exact ? "path" : "partial path (goal not reached)") << " of "
      << result.stats.final_length << " m (lower bound " << result.stats.lower_bound << " m) after "
      << result.stats.iterations << " iterations";
    if (result.goal_moved)
      s << " to the goal moved to " << fmtPose(goal);
    result.message = s.str();
  }
  result.stats.planning_time = elapsed();

  // Benchmark checkpoints, post-processed outside the timed part.
  for (auto& [c, path] : snaps)
  {
    c.solved = !path.empty();  // bestPath() is empty until the tree reaches the goal
    if (c.solved)
    {
      c.raw_length = pathLength(tool, path);
      c.length = pathLength(tool, postProcess(path, true, Clock::time_point::max()));
    }
    result.checkpoints.push_back(c);
  }
  for (; next_iter < iter_cp.size(); ++next_iter)
    result.checkpoints.push_back(Checkpoint{false, static_cast<double>(iter_cp[next_iter]), false, 0.0, 0.0});
  for (; next_time < time_cp.size(); ++next_time)
    result.checkpoints.push_back(Checkpoint{true, time_cp[next_time], false, 0.0, 0.0});
  return result;
}

int DubinsPlanner::firstBlockedIndex(const std::vector<Pose2D>& path, const Pose2D& robot, std::size_t from_index,
                                     double safety_margin) const
{
  const auto map = this->map();
  if (!map)
    return -1;
  PlannerParams p = params_;
  if (safety_margin >= 0.0)
    p.safety_margin = safety_margin;
  const ValidityRule rule(*map, p, robot);
  return blockedIndex(rule, path, from_index);
}

}  // namespace explorer_planner
