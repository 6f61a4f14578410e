// Closed-loop scenarios shared by the closed-loop tests and the benchmark: reference paths
// (line, circle, S-curve, OMPL Dubins curves) and a unicycle integrator driving the controller.
#pragma once

#include <functional>
#include <vector>

#include "explorer_controller/adaptive_pure_pursuit.h"
#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_controller
{
namespace scenarios
{
using explorer_core::Pose2D;

/// Straight line from (0, 0) along +x, poses every `spacing` [m].
std::vector<Pose2D> straightPath(double length, double spacing = 0.05);
/// Full counter-clockwise circle of radius r starting at (0, 0) heading +x (centre (0, r)).
std::vector<Pose2D> circlePath(double radius, double spacing = 0.05);
/// y = amplitude sin(2 pi x / wavelength) for x in [0, length].
std::vector<Pose2D> sCurvePath(double length, double amplitude, double wavelength, double spacing = 0.05);
/// Shortest forward Dubins curve (OMPL DubinsStateSpace) from `from` to `to` with the turning radius.
std::vector<Pose2D> dubinsPath(const Pose2D& from, const Pose2D& to, double turning_radius, double spacing = 0.05);

/// Distance [m] from (x, y) to the polyline.
double distanceToPolyline(const std::vector<Pose2D>& path, double x, double y);

/// Lidar points (robot frame) of the occupied cells of a grid, by ray casting from the robot pose.
std::vector<Point2> scanFromGrid(const explorer_core::OccupancyGrid& grid, const Pose2D& pose, int beams = 360,
                                 double max_range = 8.0);

struct RunOptions
{
  Pose2D start;
  double dt{0.05};        ///< control period [s]
  double max_time{60.0};  ///< [s]
  /// Robot response: commands act `delay_cycles` control periods late (transport, driver) and the
  /// wheel speeds follow them with a first-order lag of `time_constant` [s]. 0, 0: an ideal unicycle.
  int delay_cycles{0};
  double time_constant{0.0};
  /// World-frame obstacle points (a virtual lidar sees those within 8 m), may be empty.
  std::vector<Point2> obstacles;
  /// Grid world: scanned by ray casting, and given to the controller as its map when map_to_controller.
  const explorer_core::OccupancyGrid* grid{nullptr};
  bool map_to_controller{false};
  /// Called every cycle with the time, so a test can change the world (remove an obstacle).
  std::function<void(double, RunOptions&)> on_cycle;
};

struct RunResult
{
  ControllerState final_state{ControllerState::IDLE};
  double time{0.0};               ///< until REACHED or max_time [s]
  double xtrack_rms{0.0};         ///< RMS distance to the path over the run [m]
  double xtrack_max{0.0};         ///< [m]
  double overshoot{0.0};          ///< how far past the goal along the final direction it ended (<= 0: short) [m]
  double final_distance{0.0};     ///< to the goal position [m]
  double final_yaw_error{0.0};    ///< [rad]
  int turn_sign_changes{0};       ///< sign changes of the turn rate while driving (|w| > 0.05 rad/s)
  double min_obstacle_distance{1e9};  ///< robot centre to the nearest obstacle over the run [m]
  bool ever_blocked{false};
  std::vector<ControllerState> states;  ///< state at every cycle
  std::vector<Pose2D> trajectory;
  double max_speed{0.0};
};

/// A Kobuki-like response for the benchmark and the robustness tests: 0.1 s late, 0.1 s lag.
inline void kobukiResponse(RunOptions& o)
{
  o.delay_cycles = 2;
  o.time_constant = 0.1;
}

/// Sets the path and runs the controller against a unicycle until REACHED or max_time.
RunResult runClosedLoop(AdaptivePurePursuit& controller, const std::vector<Pose2D>& path, RunOptions options);

}  // namespace scenarios
}  // namespace explorer_controller
