// Closed-loop tests of the controller core against an exact unicycle, no ROS.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios.h"

using explorer_controller::AdaptivePurePursuit;
using explorer_controller::ControllerParams;
using explorer_controller::ControllerState;
using explorer_controller::Point2;
using explorer_core::Pose2D;
namespace sc = explorer_controller::scenarios;

namespace
{
bool everIn(const sc::RunResult& r, ControllerState s)
{
  for (ControllerState x : r.states)
    if (x == s)
      return true;
  return false;
}

void expectReached(const sc::RunResult& r, const ControllerParams& p, const char* what)
{
  EXPECT_EQ(r.final_state, ControllerState::REACHED) << what << " ended " << toString(r.final_state) << " after "
                                                      << r.time << " s";
  EXPECT_LE(r.final_distance, p.xy_goal_tolerance + 1e-3) << what;
  // No overshoot: it never ends beyond the goal along the final direction (1 cm slack for integration).
  EXPECT_LE(r.overshoot, 0.01) << what;
  if (p.use_goal_yaw)
  {
    EXPECT_LE(std::fabs(r.final_yaw_error), p.yaw_goal_tolerance + 1e-3) << what;
  }
}
}  // namespace

TEST(ClosedLoop, StraightLineFromAnOffset)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  sc::RunOptions o;
  o.start = Pose2D{0.0, 0.15, 0.0};
  const auto r = sc::runClosedLoop(c, sc::straightPath(4.0), o);
  expectReached(r, p, "line");
  EXPECT_LT(r.xtrack_rms, 0.05);
  // Converges without weaving: at most one change of turn direction.
  EXPECT_LE(r.turn_sign_changes, 1);
  EXPECT_FALSE(everIn(r, ControllerState::ROTATING));
  EXPECT_NEAR(r.max_speed, p.desired_linear_velocity, 1e-6);
}

TEST(ClosedLoop, CircleOfHalfAMetre)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  sc::RunOptions o;
  const auto r = sc::runClosedLoop(c, sc::circlePath(0.5), o);
  expectReached(r, p, "circle r=0.5");
  EXPECT_LT(r.xtrack_rms, 0.02);
  EXPECT_LT(r.xtrack_max, 0.05);
  EXPECT_EQ(r.turn_sign_changes, 0);
  // Curvature regulation: 0.5 m is below regulated_min_radius, so it drives slower than cruise.
  EXPECT_LT(r.max_speed, p.desired_linear_velocity);
}

TEST(ClosedLoop, SCurve)
{
  ControllerParams p;
  sc::RunOptions o;
  o.start = Pose2D{0.0, 0.0, std::atan(0.5 * 2.0 * M_PI / 4.0)};
  const auto path = sc::sCurvePath(6.0, 0.5, 4.0);
  for (bool kobuki : {false, true})
  {
    AdaptivePurePursuit c2(p);
    if (kobuki)
      sc::kobukiResponse(o);
    const auto r = sc::runClosedLoop(c2, path, o);
    expectReached(r, p, kobuki ? "S-curve, Kobuki-like" : "S-curve");
    EXPECT_LT(r.xtrack_rms, 0.04);
    // The path's curvature changes sign twice over x in [0, 6] (at x = 2 and 4).
    EXPECT_LE(r.turn_sign_changes, 2 + 1);
    EXPECT_GE(r.turn_sign_changes, 2);
  }
}

TEST(ClosedLoop, DubinsPathsFromOmpl)
{
  ControllerParams p;
  const Pose2D starts[] = {{0, 0, 0}, {0, 0, 0}, {0, 0, M_PI / 2}, {1, 1, M_PI}, {0, 0, 0}};
  const Pose2D goals[] = {{3, 1, 0}, {2, -2, -M_PI / 2}, {3, 0, -M_PI / 2}, {-2, 2, M_PI / 2}, {0.5, 1.5, M_PI}};
  for (bool kobuki : {false, true})
  for (double radius : {0.4, 0.8})
  {
    for (std::size_t i = 0; i < sizeof(starts) / sizeof(starts[0]); ++i)
    {
      AdaptivePurePursuit c(p);
      sc::RunOptions o;
      o.start = starts[i];
      if (kobuki)
        sc::kobukiResponse(o);  // 0.1 s late, 0.1 s lag
      const auto path = sc::dubinsPath(starts[i], goals[i], radius);
      const auto r = sc::runClosedLoop(c, path, o);
      const std::string what = std::string(kobuki ? "Kobuki-like" : "ideal") + " Dubins r=" +
                               std::to_string(radius) + " case " + std::to_string(i);
      expectReached(r, p, what.c_str());
      EXPECT_LT(r.xtrack_rms, radius < 0.5 ? 0.05 : 0.03) << what;
      EXPECT_LT(r.xtrack_max, 0.12) << what;
      // A Dubins curve has at most 3 pieces, so at most 2 curvature sign changes; allow one more.
      EXPECT_LE(r.turn_sign_changes, 3) << what;
      EXPECT_FALSE(everIn(r, ControllerState::BLOCKED)) << what;
    }
  }
}

TEST(ClosedLoop, AVeryShortFixedLookaheadOscillatesTheDefaultDoesNot)
{
  // The paper's trade-off with a realistic response: a 0.1 m lookahead weaves, the default does not.
  const auto path = sc::sCurvePath(6.0, 0.5, 4.0);
  sc::RunOptions o;
  o.start = Pose2D{0.0, 0.0, std::atan(0.5 * 2.0 * M_PI / 4.0)};
  sc::kobukiResponse(o);
  ControllerParams shortp;
  shortp.min_lookahead = shortp.max_lookahead = 0.1;
  AdaptivePurePursuit a(shortp);
  AdaptivePurePursuit b{ControllerParams{}};
  const auto rs = sc::runClosedLoop(a, path, o);
  const auto rd = sc::runClosedLoop(b, path, o);
  EXPECT_GT(rs.turn_sign_changes, 2 + 4);
  EXPECT_LE(rd.turn_sign_changes, 2 + 1);
}

TEST(ClosedLoop, TurnsInPlaceWhenFacingAway)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  sc::RunOptions o;
  o.start = Pose2D{0.0, 0.0, M_PI};
  const auto r = sc::runClosedLoop(c, sc::straightPath(2.0), o);
  expectReached(r, p, "facing away");
  EXPECT_EQ(r.states.front(), ControllerState::ROTATING);
  // The rotation happens in place: it never drifts far from the line.
  EXPECT_LT(r.xtrack_max, 0.05);
}

TEST(ClosedLoop, FinalTurnHoldsUntilDone)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  auto path = sc::straightPath(2.0);
  path.back().yaw = M_PI / 2;  // turn left at the end
  sc::RunOptions o;
  const auto r = sc::runClosedLoop(c, path, o);
  expectReached(r, p, "final turn");
  // Once FINAL_TURN starts, the only next state is REACHED: no flipping back to driving.
  bool in_turn = false;
  for (ControllerState s : r.states)
  {
    if (in_turn)
    {
      EXPECT_TRUE(s == ControllerState::FINAL_TURN || s == ControllerState::REACHED) << toString(s);
    }
    in_turn = in_turn || s == ControllerState::FINAL_TURN;
  }
  EXPECT_TRUE(in_turn);
}

TEST(ClosedLoop, StopsShortOfAnObstacleAndGoesOnWhenItClears)
{
  ControllerParams p;
  AdaptivePurePursuit c(p);
  sc::RunOptions o;
  // A box (lidar points) across the path at x = 2.
  for (double y = -0.5; y <= 0.5; y += 0.02)
    o.obstacles.push_back(Point2{2.0, y});
  o.max_time = 30.0;
  bool removed = false;
  double blocked_since = -1.0;
  o.on_cycle = [&](double t, sc::RunOptions& opt) {
    (void)t;
    if (!removed && c.state() == ControllerState::BLOCKED)
    {
      if (blocked_since < 0.0)
        blocked_since = t;
      if (t - blocked_since > 3.0)
      {
        opt.obstacles.clear();
        removed = true;
      }
    }
  };
  const auto r = sc::runClosedLoop(c, sc::straightPath(4.0), o);
  EXPECT_TRUE(r.ever_blocked);
  EXPECT_TRUE(removed);
  // Never touched the obstacle, and stopped within a few centimetres of the stop distance.
  EXPECT_GT(r.min_obstacle_distance, p.robot_radius + p.collision_margin);
  EXPECT_LT(r.min_obstacle_distance, p.robot_radius + p.collision_margin + p.stop_distance + p.resume_distance + 0.05);
  // Once the way is clear it goes on to the goal.
  expectReached(r, p, "after the obstacle left");
}

TEST(ClosedLoop, StopsBeforeAWallItWasNotWarnedAbout)
{
  // An obstacle that appears 0.45 m in front of the robot at cruise speed: still no contact.
  ControllerParams p;
  AdaptivePurePursuit c(p);
  sc::RunOptions o;
  o.max_time = 10.0;
  bool placed = false;
  o.on_cycle = [&](double t, sc::RunOptions& opt) {
    if (!placed && t > 2.0)
    {
      placed = true;
      const double x = 0.3 * t;  // roughly where the robot is
      for (double y = -0.5; y <= 0.5; y += 0.02)
        opt.obstacles.push_back(Point2{x + 0.177 + 0.45, y});
    }
  };
  const auto r = sc::runClosedLoop(c, sc::straightPath(4.0), o);
  EXPECT_TRUE(r.ever_blocked);
  EXPECT_GT(r.min_obstacle_distance, p.robot_radius);
}

TEST(ClosedLoop, NoFalseStopInADoorway)
{
  // A wall at x = 2 with a 0.8 m door centred at y = 0.3; the path bends through the door.
  explorer_core::GridGeometry g;
  g.width = 100;
  g.height = 80;
  g.resolution = 0.05;
  g.origin_x = -1.0;
  g.origin_y = -2.0;
  explorer_core::OccupancyGrid grid(g, explorer_core::kFree);
  for (int cy = 0; cy < g.height; ++cy)
  {
    const double y0 = g.origin_y + cy * g.resolution;  // cell spans [y0, y0 + res)
    const bool in_door = y0 >= -0.1 - 1e-9 && y0 + g.resolution <= 0.7 + 1e-9;
    if (in_door)
      continue;
    for (int cx = 60; cx < 64; ++cx)  // x in [2.0, 2.2)
      grid.at(cx, cy) = explorer_core::kOccupied;
  }
  for (bool map_too : {false, true})
  {
    ControllerParams p;
    AdaptivePurePursuit c(p);
    sc::RunOptions o;
    o.start = Pose2D{0.0, -0.6, 0.0};
    o.grid = &grid;
    o.map_to_controller = map_too;
    o.max_time = 40.0;
    // Dubins path from the start, through the door centre heading +x, to the far room.
    auto path = sc::dubinsPath(o.start, Pose2D{1.6, 0.3, 0.0}, 0.5);
    const auto rest = sc::straightPath(1.2);
    for (const auto& q : rest)
      if (q.x > 0.0)
        path.push_back(Pose2D{1.6 + q.x, 0.3, 0.0});
    const auto r = sc::runClosedLoop(c, path, o);
    const std::string what = map_too ? "doorway, scan and map" : "doorway, scan only";
    EXPECT_FALSE(r.ever_blocked) << what;
    expectReached(r, p, what.c_str());
    EXPECT_GT(r.min_obstacle_distance, p.robot_radius) << what;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
