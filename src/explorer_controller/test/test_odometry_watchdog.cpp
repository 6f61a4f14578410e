#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "explorer_controller/odometry_watchdog.h"

using explorer_controller::OdometryWatchdog;
using explorer_controller::OdometryWatchdogParams;
using explorer_core::Pose2D;

namespace
{
constexpr double kDt = 0.05;  // 20 Hz

/// Ranges of a robot at x in a corridor with an end wall at 5 m: 360 beams, the forward ones see
/// the end wall, so they shorten as the robot drives on.
std::vector<float> scanAt(double x, double yaw = 0.0)
{
  std::vector<float> r(360);
  for (int i = 0; i < 360; ++i)
  {
    const double a = -M_PI + i * (2.0 * M_PI / 360) + yaw;
    const double c = std::cos(a), s = std::sin(a);
    double d = 30.0;
    if (c > 1e-6)
      d = std::min(d, (5.0 - x) / c);
    if (std::fabs(s) > 1e-6)
      d = std::min(d, 1.0 / std::fabs(s));  // side walls at y = +-1
    if (c < -1e-6)
      d = std::min(d, (x + 5.0) / -c);
    r[static_cast<std::size_t>(i)] = static_cast<float>(d);
  }
  return r;
}
}  // namespace

TEST(OdometryWatchdog, OdometryThatFollowsTheCommandsIsNeverFrozen)
{
  OdometryWatchdog w;
  double x = 0.0;
  for (int i = 0; i < 200; ++i, x += 0.3 * kDt)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.3, 0.0, Pose2D{x, 0.0, 0.0}, scanAt(x)));
  EXPECT_FALSE(w.frozen(10.0));
  EXPECT_EQ(w.verdicts(), 0u);
}

TEST(OdometryWatchdog, FrozenOdometryWhileTheScanMovesStopsForTheHold)
{
  OdometryWatchdogParams p;
  p.hold = 5.0;
  OdometryWatchdog w(p);
  double x = 0.0, t = 0.0;
  int verdict_at = -1;
  for (int i = 0; i < 60 && verdict_at < 0; ++i, t += kDt, x += 0.3 * kDt)
    if (w.update(t, kDt, 0.3, 0.0, Pose2D{0.0, 0.0, 0.0}, scanAt(x)))  // the odometry says x = 0
      verdict_at = i;
  ASSERT_GE(verdict_at, 0) << "no verdict after 0.9 m of commands";
  // 0.3 m of commands at 0.3 m/s: about 1 s (20 cycles).
  EXPECT_NEAR(verdict_at, 20, 2);
  EXPECT_NE(w.message().find("odometry frozen"), std::string::npos) << w.message();
  EXPECT_TRUE(w.frozen(t));
  EXPECT_TRUE(w.frozen(t + 4.9));
  EXPECT_FALSE(w.update(t + 1.0, kDt, 0.0, 0.0, Pose2D{}, scanAt(x)));  // one verdict per freeze
  EXPECT_FALSE(w.frozen(t + 5.1));
  // After the hold, odometry that moves again clears it for good.
  double tt = t + 5.1;
  for (int i = 0; i < 100; ++i, tt += kDt, x += 0.3 * kDt)
    EXPECT_FALSE(w.update(tt, kDt, 0.3, 0.0, Pose2D{x, 0.0, 0.0}, scanAt(x)));
  EXPECT_EQ(w.verdicts(), 1u);
}

TEST(OdometryWatchdog, FrozenOdometryWhileTurningInPlace)
{
  OdometryWatchdog w;
  double yaw = 0.0, t = 0.0;
  bool verdict = false;
  for (int i = 0; i < 40 && !verdict; ++i, t += kDt, yaw += 1.0 * kDt)
    verdict = w.update(t, kDt, 0.0, 1.0, Pose2D{1.0, 0.0, 0.0}, scanAt(1.0, yaw));
  EXPECT_TRUE(verdict) << "no verdict after 2 rad of commanded turning";
}

TEST(OdometryWatchdog, ARobotThatDoesNotMoveAtAllIsNoVerdict)
{
  // Motors off, or the robot held: neither the odometry nor the scan changes.
  OdometryWatchdog w;
  for (int i = 0; i < 200; ++i)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.3, 0.0, Pose2D{0.0, 0.0, 0.0}, scanAt(0.0)));
  EXPECT_EQ(w.verdicts(), 0u);
}

TEST(OdometryWatchdog, ARobotThatTurnsLessThanCommandedIsNoVerdict)
{
  // Commanded 1.5 rad/s, but the robot (and with it its odometry and its scan) turns at 0.03 rad/s:
  // a command it cannot follow is no frozen odometry, even where the scan's edges change.
  OdometryWatchdog w;
  double yaw = 0.0;
  for (int i = 0; i < 200; ++i, yaw += 0.03 * kDt)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.0, 1.5, Pose2D{1.0, 0.0, yaw}, scanAt(1.0, yaw)));
  EXPECT_EQ(w.verdicts(), 0u);
}

TEST(OdometryWatchdog, NoUsableScanIsNoVerdict)
{
  OdometryWatchdog w;
  const std::vector<float> blind(360, std::numeric_limits<float>::infinity());
  for (int i = 0; i < 200; ++i)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.3, 0.0, Pose2D{}, blind));
  for (int i = 200; i < 400; ++i)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.3, 0.0, Pose2D{}, {}));
  EXPECT_EQ(w.verdicts(), 0u);
}

TEST(OdometryWatchdog, ZeroCheckDistanceDisablesIt)
{
  OdometryWatchdogParams p;
  p.check_distance = 0.0;
  OdometryWatchdog w(p);
  double x = 0.0;
  for (int i = 0; i < 200; ++i, x += 0.3 * kDt)
    EXPECT_FALSE(w.update(i * kDt, kDt, 0.3, 0.0, Pose2D{}, scanAt(x)));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
