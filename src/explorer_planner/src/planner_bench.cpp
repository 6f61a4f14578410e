// Planner benchmark: seeded RRT* queries on map_server worlds; prints key=value medians on stdout
// (details on stderr). Not a test: nothing here asserts.
//
//   planner_bench [--quick] [--full] [--wall-time] [--seeds N] [--pairs M] [--time-seeds K] [--config FILE]...
//                 WORLD.yaml...
// Default: the protocol, 20 seeds x 10 pairs per world, time budgets on every seed, times in
// the thread's CPU time (--wall-time: wall-clock). --quick: 3 seeds x 3 pairs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "explorer_core/map_io.h"
#include "explorer_planner/dubins_planner.h"

using explorer_core::Pose2D;
using namespace explorer_planner;

namespace
{
double median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Query
{
  Pose2D start, goal;
  double best{0.0};  ///< best-known length [m]
};

const std::vector<int> kIterations{500, 1000, 2000, 4000};
const std::vector<double> kBudgets{0.1, 0.25, 0.5, 1.0};

std::string budgetKey(double b)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%gs", b);
  return buf;
}
}  // namespace

int main(int argc, char** argv)
{
  int seeds = 20, pairs = 10, time_seeds = -1, best_iterations = 8000;
  bool cpu_time = true;
  std::vector<std::string> configs, worlds;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "planner_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick")
      seeds = 3, pairs = 3, time_seeds = 1, best_iterations = 4000;
    else if (a == "--full")
      seeds = 20, pairs = 10, time_seeds = -1;  // the protocol (the default)
    else if (a == "--wall-time")
      cpu_time = false;
    else if (a == "--seeds")
      seeds = std::atoi(next().c_str());
    else if (a == "--pairs")
      pairs = std::atoi(next().c_str());
    else if (a == "--time-seeds")
      time_seeds = std::atoi(next().c_str());
    else if (a == "--config")
      configs.push_back(next());
    else if (a.rfind("--", 0) == 0)
    {
      std::fprintf(stderr, "planner_bench: unknown option %s\n", a.c_str());
      return 2;
    }
    else
      worlds.push_back(a);
  }
  if (time_seeds < 0 || time_seeds > seeds)
    time_seeds = seeds;
  if (worlds.empty() || seeds < 1 || pairs < 1)
  {
    std::fprintf(stderr, "usage: planner_bench [--quick] [--full] [--wall-time] [--seeds N] [--pairs M] [--time-seeds K] "
                         "[--config FILE]... WORLD.yaml...\n");
    return 2;
  }
  PlannerParams base;
  for (const auto& c : configs)
  {
    std::string error;
    if (!loadParamsYaml(c, base, error))
    {
      std::fprintf(stderr, "planner_bench: %s\n", error.c_str());
      return 2;
    }
  }
  std::string why;
  if (!base.validate(&why))
  {
    std::fprintf(stderr, "planner_bench: %s\n", why.c_str());
    return 2;
  }
  // Refinement is measured, so no early stop (neither near the lower bound nor improve_iterations
  // after the first solution); the iteration count or the budget ends each run.
  base.early_stop_ratio = 0.0;
  base.improve_iterations = 0;

  std::vector<double> first_ms, success;
  std::vector<std::vector<double>> success_t(kBudgets.size());  // reached the goal within each budget
  std::vector<std::vector<double>> ratio_it(kIterations.size()), raw_it(kIterations.size()),
      ratio_t(kBudgets.size());
  for (std::size_t w = 0; w < worlds.size(); ++w)
  {
    explorer_core::LoadedMap loaded;
    std::string error;
    if (!explorer_core::loadMap(worlds[w], loaded, error))
    {
      std::fprintf(stderr, "planner_bench: %s\n", error.c_str());
      return 2;
    }
    const auto& g = loaded.grid.geometry;
    // Queries: deterministic (seeded) start/goal pairs on valid cells, far apart, with a path found
    // by a long run, whose length is the first best-known value.
    PlannerParams long_params = base;
    long_params.seed = 1000;
    long_params.max_iterations = best_iterations;
    long_params.time_budget = 60.0;
    DubinsPlanner long_planner(long_params);
    long_planner.setMap(loaded.grid);
    const ValidityRule rule(*long_planner.map(), base, Pose2D{-1e9, -1e9, 0.0});
    std::vector<Pose2D> valid;
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
        if (rule.valid(g.cellCenterX(cx), g.cellCenterY(cy)))
          valid.push_back(Pose2D{g.cellCenterX(cx), g.cellCenterY(cy), 0.0});
    if (valid.size() < 2)
    {
      std::fprintf(stderr, "planner_bench: %s has no free space for the robot\n", worlds[w].c_str());
      return 2;
    }
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const auto& v : valid)
      min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x), min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
    const double far = 0.4 * std::hypot(max_x - min_x, max_y - min_y);
    std::mt19937 rng(20261214u + static_cast<unsigned>(w));
    std::uniform_int_distribution<std::size_t> pick(0, valid.size() - 1);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    std::vector<Query> queries;
    const auto t_long = std::chrono::steady_clock::now();
    for (int attempt = 0; attempt < 50 * pairs && static_cast<int>(queries.size()) < pairs; ++attempt)
    {
      Query q;
      q.start = valid[pick(rng)];
      q.goal = valid[pick(rng)];
      q.start.yaw = yaw(rng);
      q.goal.yaw = yaw(rng);
      if (std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y) < far)
        continue;
      PlanRequest req;
      req.start = q.start;
      req.goal = q.goal;
      req.use_goal_heading = false;  // as the exploration loop asks: reach the viewpoint
      const PlanResult r = long_planner.plan(req);
      if (r.status != PlanStatus::kSuccess)
        continue;
      q.best = r.stats.final_length;
      queries.push_back(q);
    }
    std::fprintf(stderr, "# %s: %dx%d cells, %zu queries (>= %.1f m apart), best-known runs %.1f s\n",
                 worlds[w].c_str(), g.width, g.height, queries.size(), far,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t_long).count());

    for (std::size_t qi = 0; qi < queries.size(); ++qi)
    {
      Query& q = queries[qi];
      struct Run
      {
        std::vector<double> it_len, it_raw, t_len;
        bool ok1000{false};
        double first{-1};
        int first_iteration{-1};
      };
      std::vector<Run> runs;
      for (int s = 0; s < seeds; ++s)
      {
        PlannerParams p = base;
        p.seed = 1 + s;
        DubinsPlanner planner(p);
        planner.setMap(loaded.grid);
        PlanRequest req;
        req.start = q.start;
        req.goal = q.goal;
        req.use_goal_heading = false;
        req.cpu_time = cpu_time;
        Run run;
        // Iterations: one run of 4000 iterations, observed at 500, 1000 and 2000 (RRT* with a fixed
        // seed is the same tree then as a run stopped there).
        req.max_iterations = kIterations.back();
        req.time_budget = 60.0;
        req.iteration_checkpoints.assign(kIterations.begin(), kIterations.end() - 1);
        const PlanResult a = planner.plan(req);
        run.first = a.stats.first_solution_time;
        run.first_iteration = a.stats.first_solution_iteration;
        for (const auto& c : a.checkpoints)
        {
          run.it_len.push_back(c.solved ? c.length : -1.0);
          run.it_raw.push_back(c.solved ? c.raw_length : -1.0);
        }
        run.it_len.push_back(a.status == PlanStatus::kSuccess ? a.stats.final_length : -1.0);
        run.it_raw.push_back(a.status == PlanStatus::kSuccess ? a.stats.cost : -1.0);
        run.ok1000 = run.it_len[1] > 0.0;
        // Time budgets: one run of 1 s, observed at 90% of each smaller budget (the planner gives
        // RRT* 90% of its budget and keeps the rest for post-processing).
        if (s < time_seeds)
        {
          PlanRequest rt = req;
          rt.iteration_checkpoints.clear();
          rt.max_iterations = 1 << 30;
          rt.time_budget = kBudgets.back();
          for (std::size_t b = 0; b + 1 < kBudgets.size(); ++b)
            rt.time_checkpoints.push_back(0.9 * kBudgets[b]);
          const PlanResult t = planner.plan(rt);
          for (const auto& c : t.checkpoints)
            run.t_len.push_back(c.solved ? c.length : -1.0);
          run.t_len.push_back(t.status == PlanStatus::kSuccess ? t.stats.final_length : -1.0);
        }
        for (double l : run.it_len)
          if (l > 0.0)
            q.best = std::min(q.best, l);
        for (double l : run.t_len)
          if (l > 0.0)
            q.best = std::min(q.best, l);
        runs.push_back(run);
      }
      // Ratios against the best known length (the long run or any shorter path seen).
      for (const Run& run : runs)
      {
        success.push_back(run.ok1000 ? 1.0 : 0.0);
        if (run.first >= 0.0)
          first_ms.push_back(1000.0 * run.first);
        for (std::size_t k = 0; k < kIterations.size(); ++k)
        {
          if (run.it_len[k] > 0.0)
            ratio_it[k].push_back(run.it_len[k] / q.best);
          if (run.it_raw[k] > 0.0)
            raw_it[k].push_back(run.it_raw[k] / q.best);
        }
        for (std::size_t k = 0; k < run.t_len.size(); ++k)
        {
          success_t[k].push_back(run.t_len[k] > 0.0 ? 1.0 : 0.0);
          if (run.t_len[k] > 0.0)
            ratio_t[k].push_back(run.t_len[k] / q.best);
        }
      }
      int ok_runs = 0;
      std::vector<double> first_it;
      for (const Run& run : runs)
      {
        ok_runs += run.ok1000 ? 1 : 0;
        first_it.push_back(run.first_iteration >= 0 ? run.first_iteration : 1e9);
      }
      std::fprintf(stderr,
                   "#   query %zu: (%.2f, %.2f) -> (%.2f, %.2f), best %.2f m, reached within 1000 iterations in %d/%zu "
                   "runs, median first-solution iteration %.0f\n",
                   qi, q.start.x, q.start.y, q.goal.x, q.goal.y, q.best, ok_runs, runs.size(), median(first_it));
    }
  }
  if (success.empty())
  {
    std::fprintf(stderr, "planner_bench: no query could be set up\n");
    return 1;
  }
  std::fprintf(stderr, "# runs: %zu (time budgets on %d of %d seeds, %s); medians below\n", success.size(), time_seeds,
               seeds, cpu_time ? "times in thread CPU time" : "times in wall-clock time");
  for (std::size_t k = 0; k < kIterations.size(); ++k)
    std::fprintf(stderr, "# raw RRT* (no post-processing) length ratio at %d iterations: %.3f\n", kIterations[k],
                 median(raw_it[k]));
  double ok = 0.0;
  for (double s : success)
    ok += s;
  std::printf("planner_first_solution_ms=%.1f\n", median(first_ms));
  for (std::size_t k = 0; k < kIterations.size(); ++k)
    std::printf("planner_length_ratio_%d=%.3f\n", kIterations[k], median(ratio_it[k]));
  for (std::size_t k = 0; k < kBudgets.size(); ++k)
    std::printf("planner_length_ratio_%s=%.3f\n", budgetKey(kBudgets[k]).c_str(), median(ratio_t[k]));
  std::printf("planner_success=%.3f\n", ok / static_cast<double>(success.size()));
  // The same fraction within each time budget (over the runs with time budgets).
  for (std::size_t k = 0; k < kBudgets.size(); ++k)
  {
    double n = 0.0;
    for (double v : success_t[k])
      n += v;
    std::printf("planner_success_%s=%.3f\n", budgetKey(kBudgets[k]).c_str(),
                success_t[k].empty() ? std::nan("") : n / static_cast<double>(success_t[k].size()));
  }
  return 0;
}
