#include <gtest/gtest.h>

#include "explorer_sim/simulator.h"
#include "test_world_fixtures.h"

using explorer_core::Pose2D;
using explorer_sim::Simulator;
using explorer_sim::SimulatorParams;
using explorer_sim::World;

namespace
{
/// 6 x 4 m box room with one-cell walls; free inside [0.05, 5.95] x [0.05, 3.95].
World box() { return World(explorer_sim_test::boxRoom(120, 80, 0.05), true); }

SimulatorParams params()
{
  SimulatorParams p;
  p.world = "box";
  p.start_x = 1.0;
  p.start_y = 2.0;
  p.laser_noise_stddev = 0.0;
  return p;
}

void run(Simulator& sim, double seconds, double v, double w)
{
  const int steps = static_cast<int>(std::lround(seconds * 1e9 / sim.stepNs()));
  for (int i = 0; i < steps; ++i)
  {
    sim.setCommand(v, w);
    sim.step();
  }
}
}  // namespace

TEST(Simulator, RefusesInvalidParams)
{
  SimulatorParams p = params();
  p.laser_range_max = 0.1;
  EXPECT_THROW(Simulator(p, box()), std::invalid_argument);
}

TEST(Simulator, OutputsAtTheirRates)
{
  SimulatorParams p = params();
  p.scan_rate = 10.0;
  p.odom_rate = 50.0;
  p.clock_rate = 0.0;
  Simulator sim(p, box());
  int scans = 0, odoms = 0, clocks = 0;
  int64_t last_scan = 0;
  for (int i = 0; i < 1000; ++i)
  {
    const auto out = sim.step();
    if (out.scan)
    {
      if (scans > 0)
      {
        EXPECT_EQ(sim.timeNs() - last_scan, 100000000);
      }
      last_scan = sim.timeNs();
      ++scans;
      EXPECT_EQ(sim.scan().size(), 360u);
    }
    odoms += out.odom;
    clocks += out.clock;
  }
  EXPECT_EQ(sim.timeNs(), 10000000000);
  EXPECT_EQ(scans, 100);
  EXPECT_EQ(odoms, 500);
  EXPECT_EQ(clocks, 1000);

  // A rate that is not a divisor of the physics rate is met on average.
  p.scan_rate = 30.0;
  p.physics_rate = 200.0;
  Simulator odd(p, box());
  scans = 0;
  for (int i = 0; i < 2000; ++i)
    scans += odd.step().scan;
  EXPECT_NEAR(scans, 300, 1);
}

TEST(Simulator, FrozenOdometryRepeatsItsPoseWhileTheRobotMoves)
{
  SimulatorParams p = params();
  p.odom_freeze_start = 2.0;
  p.odom_freeze_duration = 3.0;
  Simulator sim(p, box());
  explorer_core::Pose2D odom_at_freeze, truth_at_freeze;
  int odoms_frozen = 0;
  for (int i = 0; i < 700; ++i)  // 7 s at 0.1 m/s
  {
    sim.setCommand(0.1, 0.0);
    const auto out = sim.step();
    const double t = sim.time();
    if (t < 2.0 + 1e-9)  // the first command came at 0 s: the freeze starts at 2 s
    {
      odom_at_freeze = sim.odomPose();
      truth_at_freeze = sim.pose();
    }
    else if (t < 5.0 - 1e-9)
    {
      // Fresh messages, the same pose, no motion reported.
      odoms_frozen += out.odom;
      EXPECT_NEAR(sim.odomPose().x, odom_at_freeze.x, 1e-9) << "at " << t << " s";
      EXPECT_EQ(sim.odomLinearVelocity(), 0.0);
      EXPECT_EQ(sim.odomAngularVelocity(), 0.0);
    }
  }
  EXPECT_GT(odoms_frozen, 100);  // published throughout, at odom_rate
  // The robot drove on: 0.5 m in the 5 s after the freeze began; the odometry lost the 0.3 m of
  // the freeze and integrated the last 2 s from the frozen pose.
  EXPECT_NEAR(sim.pose().x - truth_at_freeze.x, 0.5, 0.02);
  EXPECT_NEAR(sim.odomPose().x - odom_at_freeze.x, 0.2, 0.02);
  EXPECT_GT(sim.odomLinearVelocity(), 0.05);
}

TEST(Simulator, InjectedOutagesSilenceTheirSensorOnly)
{
  SimulatorParams p = params();
  p.lidar_outage_start = 2.0;
  p.lidar_outage_duration = 3.0;
  p.odom_outage_start = 6.0;
  p.odom_outage_duration = 1.0;
  Simulator sim(p, box());
  int scans_in = 0, scans_out = 0, odoms_in = 0, odoms_out = 0;
  for (int i = 0; i < 1000; ++i)  // 10 s
  {
    sim.setCommand(0.1, 0.0);
    const auto out = sim.step();
    const double t = sim.time();
    const bool lidar_silent = t >= 2.0 && t < 5.0;
    const bool odom_silent = t >= 6.0 && t < 7.0;
    (lidar_silent ? scans_in : scans_out) += out.scan;
    (odom_silent ? odoms_in : odoms_out) += out.odom;
  }
  EXPECT_EQ(scans_in, 0);
  EXPECT_EQ(scans_out, 70);
  EXPECT_EQ(odoms_in, 0);
  EXPECT_EQ(odoms_out, 450);
  // The robot kept driving through both outages.
  EXPECT_GT(sim.pose().x, 1.8);

  p.lidar_outage_duration = -1.0;
  EXPECT_NE(p.validate().find("lidar_outage"), std::string::npos);
}

TEST(Simulator, WatchdogStopsTheRobot)
{
  Simulator sim(params(), box());
  run(sim, 1.0, 0.3, 0.0);
  EXPECT_NEAR(sim.linearVelocity(), 0.3, 1e-9);
  const double x_at_stop = sim.pose().x;
  // No more commands: for 0.5 s of sim time the robot keeps its command, then brakes at 1 m/s^2.
  run(sim, 0.0, 0.0, 0.0);
  for (int i = 0; i < 49; ++i)
    sim.step();
  EXPECT_NEAR(sim.linearVelocity(), 0.3, 1e-9);
  EXPECT_FALSE(sim.commandTimedOut());
  for (int i = 0; i < 40; ++i)
    sim.step();
  EXPECT_TRUE(sim.commandTimedOut());
  EXPECT_NEAR(sim.linearVelocity(), 0.0, 1e-12);
  EXPECT_GT(sim.pose().x, x_at_stop + 0.15);
  const double x = sim.pose().x;
  for (int i = 0; i < 100; ++i)
    sim.step();
  EXPECT_EQ(sim.pose().x, x);
}

TEST(Simulator, NonFiniteCommandsAreRefused)
{
  Simulator sim(params(), box());
  EXPECT_FALSE(sim.setCommand(std::nan(""), 0.0));
  EXPECT_FALSE(sim.setCommand(0.1, INFINITY));
  EXPECT_TRUE(sim.setCommand(0.1, 0.0));
}

TEST(Simulator, DrivingIntoAWallStopsAndCountsOneContactPerEpisode)
{
  Simulator sim(params(), box());
  // Drive along +x towards the wall at x = 5.95 and keep pushing.
  run(sim, 15.0, 0.5, 0.0);
  const double r = sim.params().robot_radius;
  EXPECT_EQ(sim.contacts(), 1u);
  EXPECT_TRUE(sim.inContact());
  EXPECT_LE(sim.pose().x + r, 5.95 + 1e-9);
  EXPECT_GT(sim.pose().x + r, 5.95 - 0.02);
  EXPECT_NEAR(sim.pose().y, 2.0, 1e-9);
  // Turning in place while touching is allowed (a disc does not sweep into the wall).
  run(sim, 1.0, 0.0, 1.0);
  EXPECT_GT(std::abs(sim.pose().yaw), 0.5);
  EXPECT_EQ(sim.contacts(), 1u);
  // Back off, return: a second episode.
  std::string why;
  ASSERT_TRUE(sim.setPose(Pose2D{sim.pose().x, 2.0, 0.0}, false, why)) << why;
  run(sim, 1.0, -0.3, 0.0);
  EXPECT_FALSE(sim.inContact());
  run(sim, 5.0, 0.3, 0.0);
  EXPECT_EQ(sim.contacts(), 2u);
}

TEST(Simulator, SetPoseAndReset)
{
  Simulator sim(params(), box());
  std::string why;
  EXPECT_FALSE(sim.setPose(Pose2D{0.1, 2.0, 0.0}, false, why));  // into the wall
  EXPECT_NE(why.find("overlap"), std::string::npos) << why;
  EXPECT_FALSE(sim.setPose(Pose2D{NAN, 2.0, 0.0}, false, why));
  ASSERT_TRUE(sim.setPose(Pose2D{3.0, 3.0, 1.0}, true, why)) << why;
  EXPECT_EQ(sim.pose().x, 3.0);
  // odom_origin world, perfect odometry: odometry is the true pose.
  EXPECT_NEAR(sim.odomPose().x, 3.0, 1e-12);
  run(sim, 10.0, 0.5, 0.0);  // into the top wall
  EXPECT_GE(sim.contacts(), 1u);
  sim.reset();
  EXPECT_EQ(sim.contacts(), 0u);
  EXPECT_EQ(sim.pose().x, 1.0);
  EXPECT_EQ(sim.pose().y, 2.0);
  EXPECT_EQ(sim.linearVelocity(), 0.0);
}

TEST(Simulator, PerfectOdometryFollowsTheTruth)
{
  SimulatorParams p = params();
  p.start_yaw = 0.3;
  Simulator world_origin(p, box());
  run(world_origin, 3.0, 0.4, 0.5);
  EXPECT_NEAR(world_origin.odomPose().x, world_origin.pose().x, 1e-12);
  EXPECT_NEAR(world_origin.odomPose().y, world_origin.pose().y, 1e-12);
  EXPECT_NEAR(world_origin.odomPose().yaw, world_origin.pose().yaw, 1e-12);

  p.odom_origin = "start";
  Simulator start_origin(p, box());
  EXPECT_NEAR(start_origin.odomPose().x, 0.0, 1e-12);
  run(start_origin, 1.0, 0.5, 0.0);  // 0.375 m along yaw 0.3 (accelerating for 0.5 s)
  const double d = std::hypot(start_origin.pose().x - 1.0, start_origin.pose().y - 2.0);
  EXPECT_NEAR(start_origin.odomPose().x, d, 1e-9);
  EXPECT_NEAR(start_origin.odomPose().y, 0.0, 1e-9);
}

TEST(Simulator, OdometryDriftAndNoise)
{
  SimulatorParams p = params();
  p.odom_yaw_drift = 0.1;  // rad per metre
  p.odom_linear_scale_error = 0.05;
  Simulator drift(p, box());
  run(drift, 5.0, 0.4, 0.0);
  const double dist = drift.pose().x - 1.0;
  EXPECT_NEAR(drift.pose().yaw, 0.0, 1e-12);
  EXPECT_NEAR(drift.odomPose().yaw, 0.1 * dist, 1e-9);
  EXPECT_GT(drift.odomPose().x - 1.0, dist);  // the odometry over-reads by 5 %

  p = params();
  p.odom_linear_noise = 0.05;
  p.odom_angular_noise = 0.05;
  p.seed = 11;
  Simulator a(p, box()), b(p, box());
  run(a, 4.0, 0.3, 0.4);
  run(b, 4.0, 0.3, 0.4);
  EXPECT_EQ(a.odomPose().x, b.odomPose().x) << "seed 11";
  EXPECT_GT(std::hypot(a.odomPose().x - a.pose().x, a.odomPose().y - a.pose().y), 1e-4) << "seed 11";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
