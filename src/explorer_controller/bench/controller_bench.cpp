// Benchmark of the controller core (a plain executable, not a test): compute time per control
// cycle and closed-loop tracking error against lookahead and speed. Prints key=value medians and
// markdown tables. Usage: controller_bench [trials]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <vector>

#include "scenarios.h"

using explorer_controller::AdaptivePurePursuit;
using explorer_controller::ControllerParams;
using explorer_controller::Point2;
using explorer_core::Pose2D;
namespace sc = explorer_controller::scenarios;

namespace
{
double median(std::vector<double> v)
{
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Case
{
  const char* name;
  std::vector<Pose2D> path;
  Pose2D start;
};

/// The S-curve and five Dubins paths per turning radius [m].
std::vector<Case> trackingCases(std::initializer_list<double> radii = {0.4, 0.8})
{
  std::vector<Case> cases;
  cases.push_back({"s-curve", sc::sCurvePath(6.0, 0.5, 4.0), Pose2D{0, 0, std::atan(0.5 * 2.0 * M_PI / 4.0)}});
  const Pose2D starts[] = {{0, 0, 0}, {0, 0, 0}, {0, 0, M_PI / 2}, {1, 1, M_PI}, {0, 0, 0}};
  const Pose2D goals[] = {{3, 1, 0}, {2, -2, -M_PI / 2}, {3, 0, -M_PI / 2}, {-2, 2, M_PI / 2}, {0.5, 1.5, M_PI}};
  for (double radius : radii)
    for (int i = 0; i < 5; ++i)
      cases.push_back({"dubins", sc::dubinsPath(starts[i], goals[i], radius), starts[i]});
  return cases;
}

struct Summary
{
  double rms_cm, max_cm, sign_changes, time_s;
  int reached, runs;
  double worst_cm;  ///< the largest xtrack max over the paths
  double total_s;   ///< time summed over the paths
};

Summary runAll(const ControllerParams& p, const std::vector<Case>& cases, bool kobuki = true)
{
  std::vector<double> rms, mx, sign, t;
  int reached = 0;
  for (const Case& c : cases)
  {
    AdaptivePurePursuit ctl(p);
    sc::RunOptions o;
    o.start = c.start;
    if (kobuki)
      sc::kobukiResponse(o);
    const sc::RunResult r = sc::runClosedLoop(ctl, c.path, o);
    rms.push_back(100.0 * r.xtrack_rms);
    mx.push_back(100.0 * r.xtrack_max);
    sign.push_back(r.turn_sign_changes);
    t.push_back(r.time);
    reached += r.final_state == explorer_controller::ControllerState::REACHED;
  }
  double total = 0.0;
  for (double x : t)
    total += x;
  return Summary{median(rms), median(mx), median(sign), median(t), reached, static_cast<int>(cases.size()),
                 mx.empty() ? NAN : *std::max_element(mx.begin(), mx.end()), total};
}

// Median compute time [us] of one control cycle over a run along a path between two walls at
// y = +-half_width (lidar points).
double cycleTimeUs(const ControllerParams& p, int scan_points, int trials, const std::vector<Pose2D>& path,
                   double half_width)
{
  std::vector<double> per_trial;
  for (int trial = 0; trial < trials; ++trial)
  {
    AdaptivePurePursuit ctl(p);
    Pose2D pose = path.front();
    ctl.setPath(path, pose, nullptr);
    std::vector<double> us;
    for (int k = 0; k < 600; ++k)
    {
      // The corridor walls as the lidar sees them.
      std::vector<Point2> scan;
      const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
      for (int i = 0; i < scan_points; ++i)
      {
        const double a = -M_PI + 2.0 * M_PI * i / scan_points;
        const double wa = pose.yaw + a;
        const double sy = std::sin(wa);
        double r = 8.0;
        if (sy > 1e-6)
          r = std::min(r, (half_width - pose.y) / sy);
        else if (sy < -1e-6)
          r = std::min(r, (-half_width - pose.y) / sy);
        const double wx = r * std::cos(wa), wy = r * sy;
        scan.push_back(Point2{c * wx + s * wy, -s * wx + c * wy});
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto out = ctl.compute(pose, scan, 0.05);
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (out.state == explorer_controller::ControllerState::REACHED)
        break;
      pose.x += out.linear * 0.05 * std::cos(pose.yaw + 0.025 * out.angular);
      pose.y += out.linear * 0.05 * std::sin(pose.yaw + 0.025 * out.angular);
      pose.yaw += out.angular * 0.05;
    }
    per_trial.push_back(median(us));
  }
  return median(per_trial);
}
// Median compute time [us] of one cycle passing a 0.8 m door on a bent path (lidar by ray casting
// a grid, the same grid as the controller's map): many points near the swept disc.
double doorwayCycleUs(const ControllerParams& p, int trials, bool with_map)
{
  explorer_core::GridGeometry g;
  g.width = 100;
  g.height = 80;
  g.resolution = 0.05;
  g.origin_x = -1.0;
  g.origin_y = -2.0;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  for (int cy = 0; cy < g.height; ++cy)
  {
    const double y0 = g.origin_y + cy * g.resolution;
    if (y0 >= -0.1 - 1e-9 && y0 + g.resolution <= 0.7 + 1e-9)
      continue;
    for (int cx = 60; cx < 64; ++cx)
      grid.at(cx, cy) = explorer_core::kOccupied;
  }
  const Pose2D start{0.0, -0.6, 0.0};
  auto path = sc::dubinsPath(start, Pose2D{1.6, 0.3, 0.0}, 0.5);
  for (const auto& q : sc::straightPath(1.2))
    if (q.x > 0.0)
      path.push_back(Pose2D{1.6 + q.x, 0.3, 0.0});
  std::vector<double> per_trial;
  for (int trial = 0; trial < trials; ++trial)
  {
    AdaptivePurePursuit ctl(p);
    if (with_map)
      ctl.setMap(grid);
    Pose2D pose = start;
    ctl.setPath(path, pose, nullptr);
    std::vector<double> us;
    for (int k = 0; k < 800; ++k)
    {
      const auto scan = sc::scanFromGrid(grid, pose);
      const auto t0 = std::chrono::steady_clock::now();
      const auto out = ctl.compute(pose, scan, 0.05);
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (out.state == explorer_controller::ControllerState::REACHED)
        break;
      pose.x += out.linear * 0.05 * std::cos(pose.yaw + 0.025 * out.angular);
      pose.y += out.linear * 0.05 * std::sin(pose.yaw + 0.025 * out.angular);
      pose.yaw += out.angular * 0.05;
    }
    per_trial.push_back(median(us));
  }
  return median(per_trial);
}
}  // namespace

int main(int argc, char** argv)
{
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const ControllerParams defaults;
  const auto cases = trackingCases();

  auto scurve = sc::sCurvePath(6.0, 0.5, 4.0);
  scurve.front().yaw = std::atan(0.5 * 2.0 * M_PI / 4.0);
  const double cycle_scan = cycleTimeUs(defaults, 360, trials, scurve, 1.2);
  const double cycle_noscan = cycleTimeUs(defaults, 0, trials, scurve, 1.2);
  // Worst case for the collision check: a 0.8 m corridor, every wall point within reach of the arc.
  const double cycle_narrow = cycleTimeUs(defaults, 360, trials, sc::straightPath(4.0), 0.4);
  const double cycle_door = doorwayCycleUs(defaults, trials, false);
  const double cycle_door_map = doorwayCycleUs(defaults, trials, true);

  std::printf("## Tracking vs lookahead gain and speed (S-curve + 10 Dubins paths, medians over paths;\n"
              "robot response 0.1 s late + 0.1 s first-order lag)\n\n");
  std::printf("| cruise [m/s] | lookahead_time [s] | lookahead at cruise [m] | xtrack RMS [cm] | xtrack max [cm] | "
              "turn sign changes | time [s] | reached |\n|---|---|---|---|---|---|---|---|\n");
  for (double v : {0.2, 0.3, 0.5})
    for (double lt : {0.6, 0.9, 1.2, 1.6, 2.4})
    {
      ControllerParams p = defaults;
      p.desired_linear_velocity = v;
      p.lookahead_time = lt;
      const Summary s = runAll(p, cases);
      std::printf("| %.1f | %.1f | %.2f | %.2f | %.2f | %.0f | %.1f | %d/%d |\n", v, lt,
                  std::min(std::max(lt * v, p.min_lookahead), p.max_lookahead), s.rms_cm, s.max_cm, s.sign_changes,
                  s.time_s, s.reached, s.runs);
    }

  std::printf("\n## The paper's constant lookahead (min = max), 0.3 m/s; Kobuki-like response vs ideal unicycle\n\n");
  std::printf("| lookahead [m] | xtrack RMS [cm] | xtrack max [cm] | turn sign changes | time [s] | reached | "
              "ideal: RMS [cm] | ideal: sign changes |\n|---|---|---|---|---|---|---|---|\n");
  for (double L : {0.1, 0.15, 0.25, 0.4, 0.6, 0.9})
  {
    ControllerParams p = defaults;
    p.min_lookahead = p.max_lookahead = L;
    const Summary s = runAll(p, cases, true);
    const Summary i = runAll(p, cases, false);
    std::printf("| %.2f | %.2f | %.2f | %.0f | %.1f | %d/%d | %.2f | %.0f |\n", L, s.rms_cm, s.max_cm, s.sign_changes,
                s.time_s, s.reached, s.runs, i.rms_cm, i.sign_changes);
  }

  // On the planner's own turning radius (0.2 m) as well: the tightest arcs the robot is given.
  const auto tight = trackingCases({0.2, 0.4});
  std::printf("\n## Curvature regulation (regulated_min_radius), shipped lookahead; Kobuki-like response;\n"
              "S-curve + 10 Dubins paths of radius 0.2 and 0.4 m\n\n");
  std::printf("| cruise [m/s] | regulated_min_radius [m] | xtrack RMS [cm] | xtrack max: median [cm] | worst path "
              "[cm] | turn sign changes | total time [s] | reached |\n|---|---|---|---|---|---|---|---|\n");
  for (double v : {0.3, 0.5})
    for (double r : {0.9, 0.6, 0.4, 0.3, 0.0})
    {
      ControllerParams p = defaults;
      p.desired_linear_velocity = v;
      p.regulated_min_radius = r;
      const Summary s = runAll(p, tight, true);
      std::printf("| %.1f | %.1f | %.2f | %.2f | %.2f | %.0f | %.1f | %d/%d |\n", v, r, s.rms_cm, s.max_cm,
                  s.worst_cm, s.sign_changes, s.total_s, s.reached, s.runs);
    }

  const Summary d = runAll(defaults, cases, true);
  const Summary di = runAll(defaults, cases, false);
  std::printf("\ncontroller_cycle_us=%.2f\n", cycle_scan);
  std::printf("controller_cycle_noscan_us=%.2f\n", cycle_noscan);
  std::printf("controller_cycle_narrow_us=%.2f\n", cycle_narrow);
  std::printf("controller_cycle_doorway_us=%.2f\n", cycle_door);
  std::printf("controller_cycle_doorway_map_us=%.2f\n", cycle_door_map);
  std::printf("controller_xtrack_rms_cm=%.2f\n", d.rms_cm);
  std::printf("controller_xtrack_max_cm=%.2f\n", d.max_cm);
  std::printf("controller_xtrack_rms_ideal_cm=%.2f\n", di.rms_cm);
  std::printf("controller_reached=%d/%d\n", d.reached, d.runs);
  return 0;
}
