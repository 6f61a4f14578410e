#include <gtest/gtest.h>

#include <cmath>

#include "explorer_controller/command_override.h"

using explorer_controller::CommandOverride;

TEST(CommandOverride, AMovingCommandHoldsTheControllerUntilTheTimeoutPasses)
{
  CommandOverride o(2.0);
  EXPECT_FALSE(o.active(0.0));
  EXPECT_TRUE(o.note("/teleop", 0.2, 0.0, 10.0));   // starts
  EXPECT_FALSE(o.note("/teleop", 0.0, 0.5, 10.5));  // extends, does not start again
  EXPECT_EQ(o.source(), "/teleop");
  EXPECT_TRUE(o.active(12.5));
  EXPECT_FALSE(o.ended(12.5));
  EXPECT_FALSE(o.active(12.6));
  EXPECT_TRUE(o.ended(12.6));
  EXPECT_FALSE(o.ended(13.0));  // once
}

TEST(CommandOverride, ZeroCommandsExtendAnOverrideButNeverStartOne)
{
  CommandOverride o(1.0);
  // A teleop node that publishes zeros while nobody touches it.
  for (double t = 0.0; t < 5.0; t += 0.1)
    EXPECT_FALSE(o.note("/joy_teleop", 0.0, 0.0, t));
  EXPECT_FALSE(o.active(5.0));
  // Someone moves the stick, then lets go: the release's zeros keep the robot the operator's.
  EXPECT_TRUE(o.note("/joy_teleop", 0.0, -0.3, 6.0));
  EXPECT_FALSE(o.note("/joy_teleop", 0.0, 0.0, 6.8));
  EXPECT_TRUE(o.active(7.7));
  EXPECT_FALSE(o.active(7.9));
}

TEST(CommandOverride, ZeroTimeoutNeverYields)
{
  CommandOverride o(0.0);
  EXPECT_FALSE(o.note("/teleop", 0.3, 0.0, 1.0));
  EXPECT_FALSE(o.active(1.0));
  EXPECT_FALSE(o.ended(2.0));
}

TEST(CommandOverride, NonFiniteTimeIsIgnored)
{
  CommandOverride o(1.0);
  EXPECT_FALSE(o.note("/teleop", 0.3, 0.0, std::nan("")));
  EXPECT_FALSE(o.active(0.0));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
