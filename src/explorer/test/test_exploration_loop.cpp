#include <gtest/gtest.h>

#include <cmath>

#include "explorer/exploration_loop.h"

using explorer::ExplorationLoop;
using explorer::FrontierGoal;
using explorer::GoalStatus;
using explorer::LoopCommand;
using explorer::LoopInputs;
using explorer::LoopParams;
using explorer::LoopState;
using explorer::Outcome;
using explorer_core::Pose2D;

namespace
{
LoopInputs ready(double now, std::vector<FrontierGoal> frontiers, GoalStatus status = GoalStatus::kNone,
                 Pose2D pose = Pose2D{0, 0, 0})
{
  LoopInputs in;
  in.now = now;
  in.map_ready = true;
  in.pose = pose;
  in.frontiers = std::move(frontiers);
  in.goal_status = status;
  return in;
}

/// The LoopParams these tests were written with: the struct defaults of then (frontier_match_radius
/// 0.75 m; the default is now config/explorer.yaml's 1.0 m, issue #12).
LoopParams testParams()
{
  LoopParams p;
  p.frontier_match_radius = 0.75;
  return p;
}

const FrontierGoal kA{Pose2D{3, 0, 0}, 3.0};
const FrontierGoal kB{Pose2D{0, 5, 0}, 5.0};
const FrontierGoal kC{Pose2D{-8, 0, 0}, 8.0};
}  // namespace

TEST(ExplorationLoop, WaitsForMapPoseAndFrontiersThenSendsTheBestGoal)
{
  ExplorationLoop loop{testParams()};
  LoopInputs in;
  in.now = 0.0;
  EXPECT_FALSE(loop.step(in).send_goal);
  EXPECT_EQ(loop.state(), LoopState::kWaiting);
  in.map_ready = true;
  in.pose = Pose2D{};
  EXPECT_FALSE(loop.step(in).send_goal);  // no frontiers yet
  EXPECT_EQ(loop.state(), LoopState::kSelecting);
  const auto cmd = loop.step(ready(1.0, {kA, kB}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.0);
  EXPECT_EQ(loop.state(), LoopState::kPlanning);
  loop.step(ready(1.5, {kA, kB}, GoalStatus::kActive, Pose2D{0.5, 0, 0}));
  EXPECT_EQ(loop.state(), LoopState::kFollowing);
}

TEST(ExplorationLoop, SuccessClearsTheBlacklistNearbyAndTakesTheNextFrontier)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  const auto cmd = loop.step(ready(5.0, {kB, kC}, GoalStatus::kSucceeded, Pose2D{3, 0, 0}));
  ASSERT_TRUE(cmd.clear_blacklist_near);
  EXPECT_DOUBLE_EQ(cmd.clear_blacklist_near->x, 3.0);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  EXPECT_EQ(cmd.why, "the last goal was reached");
  EXPECT_EQ(loop.goalsSent(), 2u);
}

TEST(ExplorationLoop, PlanningFailureBlacklistsTheGoalAndSelectsAnother)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  // The frontier node still ranks A first (it does not know yet): the loop must skip it itself.
  const auto cmd = loop.step(ready(1.0, {kA, kB}, GoalStatus::kPlanFailed));
  ASSERT_EQ(cmd.blacklist.size(), 1u);
  EXPECT_DOUBLE_EQ(cmd.blacklist[0].x, 3.0);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  EXPECT_EQ(cmd.why, "the last goal was given up: planner_failed");
  EXPECT_EQ(loop.failures(), 1u);
  EXPECT_EQ(loop.lastFailure(), Outcome::kPlannerFailed);
  EXPECT_EQ(loop.activeBlacklist(1.0), 1u);
  EXPECT_EQ(loop.activeBlacklist(1.0 + testParams().blacklist_duration + 1.0), 0u);
}

TEST(ExplorationLoop, OnlyFailedFrontiersLeftAreRetriedThenAllBlacklisted)
{
  LoopParams p = testParams();
  p.blacklist_retries = 1;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA}));
  auto cmd = loop.step(ready(1.0, {kA}, GoalStatus::kBlocked));
  // Only A is left and it just failed: the blacklist is cleared everywhere, A tried again.
  EXPECT_FALSE(cmd.finished);
  EXPECT_TRUE(cmd.clear_blacklist_all);
  EXPECT_EQ(loop.activeBlacklist(1.0), 0u);
  cmd = loop.step(ready(1.5, {kA}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.0);
  // It fails again; the retry is used up: once the frontiers had time to refresh, the end.
  cmd = loop.step(ready(2.0, {kA}, GoalStatus::kBlocked));
  EXPECT_FALSE(cmd.finished);
  EXPECT_FALSE(cmd.clear_blacklist_all);
  cmd = loop.step(ready(5.0, {kA}));
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.state(), LoopState::kComplete);
  EXPECT_EQ(loop.outcome(), Outcome::kAllBlacklisted);
}

TEST(ExplorationLoop, ARetryAfterTheBlacklistIsClearedIsAFreshAttempt)
{
  // A is approached to 1 m, then no progress: blacklisted. When only A is left it is tried again,
  // by then from 8 m away. Driving towards it is progress, although the robot is still farther
  // than it once was.
  LoopParams p = testParams();
  p.blacklist_retries = 1;
  ExplorationLoop loop{p};
  ASSERT_TRUE(loop.step(ready(0.0, {kA})).send_goal);
  loop.step(ready(0.5, {kA}, GoalStatus::kActive));
  loop.step(ready(10.0, {kA}, GoalStatus::kActive, Pose2D{2, 0, 0}));
  auto cmd = loop.step(ready(36.0, {kA}, GoalStatus::kActive, Pose2D{2, 0, 0}));
  ASSERT_TRUE(cmd.cancel_goal) << "no progress for 26 s";
  ASSERT_EQ(loop.failures(), 1u);
  if (!cmd.clear_blacklist_all)
    cmd = loop.step(ready(37.0, {kA}, GoalStatus::kNone, Pose2D{-5, 0, 0}));
  ASSERT_TRUE(cmd.clear_blacklist_all);
  cmd = loop.step(ready(41.0, {kA}, GoalStatus::kNone, Pose2D{-5, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.0);
  for (int i = 1; i <= 5; ++i)  // 1 m closer every 10 s, from 8 m to 3 m away
  {
    cmd = loop.step(ready(41.0 + 10.0 * i, {kA}, GoalStatus::kActive, Pose2D{-5.0 + i, 0, 0}));
    EXPECT_FALSE(cmd.cancel_goal) << "failed at " << 41.0 + 10.0 * i << " s, " << 8 - i << " m away";
  }
  EXPECT_EQ(loop.failures(), 1u);
}

TEST(ExplorationLoop, CompleteWhenTheFailedFrontiersWereExploredAfterAll)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  loop.step(ready(1.0, {kA, kB}, GoalStatus::kBlocked));  // A blacklisted, B sent
  // B reached; no frontier at all is left, A's included: complete, although A's entry is active.
  const auto cmd = loop.step(ready(9.0, {}, GoalStatus::kSucceeded, Pose2D{0, 5, 0}));
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.activeBlacklist(9.0), 1u);
  EXPECT_EQ(loop.outcome(), Outcome::kComplete);
}

TEST(ExplorationLoop, AllBlacklistedWhenTheFrontierNodeHoldsBlacklistedOnes)
{
  LoopParams p = testParams();
  p.blacklist_retries = 0;
  ExplorationLoop loop{p};
  LoopInputs in = ready(0.0, {});
  in.blacklisted_frontiers = 2;
  EXPECT_TRUE(loop.step(in).finished);
  EXPECT_EQ(loop.outcome(), Outcome::kAllBlacklisted);
}

TEST(ExplorationLoop, UnreachableFrontiersGetAFreshLookAndAnEscapeBeforeCompletion)
{
  // The robot stands in a door where the dilated map closes: the frontier node calls the two
  // frontiers left unreachable. Not complete yet: a wait for fresh frontiers, an escape move, a
  // wait again; a frontier reachable again is a goal, and only a standing verdict completes.
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA}));
  LoopInputs in = ready(5.0, {}, GoalStatus::kSucceeded, Pose2D{3, 0, 0});
  in.unreachable_frontiers = 2;
  LoopCommand cmd = loop.step(in);
  EXPECT_FALSE(cmd.finished);
  EXPECT_FALSE(cmd.escape);
  in = ready(6.0, {});
  in.unreachable_frontiers = 2;
  EXPECT_FALSE(loop.step(in).finished);  // still within the wait
  in.now = 8.5;
  cmd = loop.step(in);
  EXPECT_FALSE(cmd.finished);
  EXPECT_TRUE(cmd.escape);
  EXPECT_TRUE(cmd.escape_for_unreachable);
  // After the move one frontier is reachable again: it is the next goal.
  cmd = loop.step(ready(12.0, {kB}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  // Reached; one unreachable frontier left, and it stays so after the escape: complete.
  in = ready(20.0, {}, GoalStatus::kSucceeded, Pose2D{0, 5, 0});
  in.unreachable_frontiers = 1;
  EXPECT_FALSE(loop.step(in).finished);
  in = ready(23.5, {});
  in.unreachable_frontiers = 1;
  cmd = loop.step(in);
  EXPECT_TRUE(cmd.escape);  // the retry count starts again after each goal
  in.now = 27.0;
  cmd = loop.step(in);
  EXPECT_TRUE(cmd.finished);
  EXPECT_FALSE(cmd.escape);
  EXPECT_EQ(loop.outcome(), Outcome::kComplete);

  // With no retries the verdict stands after the fresh look alone.
  LoopParams p = testParams();
  p.unreachable_retries = 0;
  ExplorationLoop quick{p};
  in = ready(0.0, {});
  in.unreachable_frontiers = 1;
  EXPECT_FALSE(quick.step(in).finished);
  in.now = 3.5;
  cmd = quick.step(in);
  EXPECT_TRUE(cmd.finished);
  EXPECT_FALSE(cmd.escape);
  EXPECT_EQ(quick.outcome(), Outcome::kNoFrontiers);  // none was ever reachable: boxed in
  p.unreachable_retries = -1;
  std::string why;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("unreachable_retries"), std::string::npos) << why;
}

TEST(ExplorationLoop, BoxedInBesideABlacklistedFrontierStillGetsTheEscapeMove)
{
  // A blocked goal in a nook: its frontier is blacklisted, and from where the robot stopped the
  // dilated map closes round it, so every other frontier is unreachable. The escape move (the way
  // the robot came) comes before the blacklist's verdict (willow_2010: all_blacklisted at 0.49 of
  // the floor, 45 unreachable and 1 blacklisted, no move tried).
  LoopParams p = testParams();
  p.blacklist_retries = 0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA}));
  LoopInputs in = ready(5.0, {}, GoalStatus::kBlocked, Pose2D{2, 0, 0});
  in.unreachable_frontiers = 45;
  in.blacklisted_frontiers = 1;
  LoopCommand cmd = loop.step(in);
  EXPECT_FALSE(cmd.finished);
  EXPECT_FALSE(cmd.escape_for_unreachable);  // a fresh look first
  in = ready(8.5, {}, GoalStatus::kNone, Pose2D{2, 0, 0});
  in.unreachable_frontiers = 45;
  in.blacklisted_frontiers = 1;
  cmd = loop.step(in);
  EXPECT_FALSE(cmd.finished);
  EXPECT_TRUE(cmd.escape);
  EXPECT_TRUE(cmd.escape_for_unreachable);
  // Out of the nook the frontiers are reachable again: the next goal, no verdict.
  cmd = loop.step(ready(12.0, {kB}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  EXPECT_FALSE(cmd.finished);

  // Still boxed in after the move: the blacklist's verdict stands (no retries left here).
  ExplorationLoop stuck{p};
  in = ready(0.0, {});
  in.unreachable_frontiers = 45;
  in.blacklisted_frontiers = 1;
  EXPECT_FALSE(stuck.step(in).finished);
  in.now = 3.5;
  EXPECT_TRUE(stuck.step(in).escape_for_unreachable);
  in.now = 7.0;
  cmd = stuck.step(in);
  EXPECT_TRUE(cmd.finished);
  EXPECT_FALSE(cmd.escape);
  EXPECT_EQ(stuck.outcome(), Outcome::kAllBlacklisted);
}

TEST(ExplorationLoop, CutOffFromWhereItCameItGoesFartherBackEachTimeAndNeverCallsItComplete)
{
  // The robot drove into a nook from a floor where it could reach 100 m2; from the nook it can
  // reach 4 m2 and every frontier left is unreachable: the map closed the way it came (willow_2010
  // on 47a371a: complete at 0.43 of the floor, 29 frontiers unreachable from a nook). One move of
  // 1 m (unreachable_retries), then cut_off_retries more, 2, 4, 8, 16 m back; then cut_off.
  LoopParams p = testParams();
  ASSERT_EQ(p.unreachable_retries, 1);
  ASSERT_EQ(p.cut_off_retries, 4);
  auto cutOff = [](double now, double reachable) {
    LoopInputs in = ready(now, {}, GoalStatus::kNone, Pose2D{3, 0, 0});
    in.unreachable_frontiers = 29;
    in.reachable_area = reachable;
    return in;
  };
  // A goal sent where 100 m2 are within reach, and reached where `reachable` m2 are, with only
  // the 29 unreachable frontiers left: the loop takes its fresh look (no move yet).
  auto arrive = [&](ExplorationLoop& loop, double reachable) {
    LoopInputs in = ready(0.0, {kA});
    in.reachable_area = 100.0;
    ASSERT_TRUE(loop.step(in).send_goal);
    in = cutOff(5.0, reachable);
    in.goal_status = GoalStatus::kSucceeded;
    EXPECT_FALSE(loop.step(in).escape);
  };
  ExplorationLoop loop{p};
  arrive(loop, 4.0);
  EXPECT_DOUBLE_EQ(loop.maxReachableArea(), 100.0);
  LoopCommand cmd;
  double now = 8.5;
  for (const double back : {1.0, 2.0, 4.0, 8.0, 16.0})
  {
    cmd = loop.step(cutOff(now, 4.0));
    ASSERT_FALSE(cmd.finished) << "before the move of " << back << " m";
    ASSERT_TRUE(cmd.escape_for_unreachable) << "the move of " << back << " m";
    EXPECT_TRUE(cmd.cut_off);
    EXPECT_DOUBLE_EQ(cmd.escape_back, back);
    EXPECT_FALSE(loop.step(cutOff(now + 1.0, 4.0)).escape);  // a fresh look after each move
    now += 3.5;
  }
  cmd = loop.step(cutOff(now, 4.0));
  EXPECT_TRUE(cmd.finished);
  EXPECT_FALSE(cmd.escape);
  EXPECT_EQ(loop.outcome(), Outcome::kCutOff);
  EXPECT_EQ(loop.state(), LoopState::kFailed);
  EXPECT_STREQ(toString(Outcome::kCutOff), "cut_off");

  // Out after the second move: the floor is reachable again, and so is a frontier: the next goal.
  ExplorationLoop out{p};
  arrive(out, 4.0);
  ASSERT_DOUBLE_EQ(out.step(cutOff(8.5, 4.0)).escape_back, 1.0);
  ASSERT_DOUBLE_EQ(out.step(cutOff(12.0, 4.0)).escape_back, 2.0);
  LoopInputs in = ready(20.0, {kB});
  in.reachable_area = 101.0;
  cmd = out.step(in);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);

  // Where the robot reaches most of what it could, the frontiers left are out of reach of the
  // floor itself (a room seen through a slit): one move, then complete, as before. The same when
  // the area is not known (< 0), or with the check off (cut_off_share 0).
  for (const double share : {0.5, 0.0})
    for (const double reachable : {80.0, -1.0, 4.0})
    {
      if (share > 0.0 && reachable == 4.0)
        continue;  // cut off: above
      p.cut_off_share = share;
      ExplorationLoop open{p};
      arrive(open, reachable);
      cmd = open.step(cutOff(8.5, reachable));
      EXPECT_TRUE(cmd.escape_for_unreachable) << "share " << share << ", reachable " << reachable;
      EXPECT_FALSE(cmd.cut_off) << "share " << share << ", reachable " << reachable;
      EXPECT_DOUBLE_EQ(cmd.escape_back, 1.0);
      cmd = open.step(cutOff(12.0, reachable));
      EXPECT_TRUE(cmd.finished) << "share " << share << ", reachable " << reachable;
      EXPECT_EQ(open.outcome(), Outcome::kComplete) << "share " << share << ", reachable " << reachable;
    }

  std::string why;
  p.cut_off_share = 1.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("cut_off_share"), std::string::npos) << why;
  p.cut_off_share = 0.5;
  p.cut_off_retries = 11;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("cut_off_retries"), std::string::npos) << why;
}

TEST(ExplorationLoop, AGoalTakenUpAgainAfterTheEscapeMoveGetsTheWholeTimeout)
{
  // The robot approaches A to 1 m; A's frontier drops out of reach (a door the dilated map
  // closes) while no path to it is followed (the planner has not taken it up again: with one
  // followed, the goal is kept, the test below), so the loop waits and asks for the escape move,
  // which backs the robot off to 2 m.
  // A is reachable again: a fresh approach, with the whole progress timeout from then, not the
  // rest of the timeout of the first approach.
  LoopParams p = testParams();
  p.progress_timeout = 25.0;
  ExplorationLoop loop{p};
  ASSERT_TRUE(loop.step(ready(0.0, {kA})).send_goal);
  loop.step(ready(5.0, {kA}, GoalStatus::kActive, Pose2D{2, 0, 0}));
  LoopInputs in = ready(10.0, {}, GoalStatus::kNone, Pose2D{2, 0, 0});
  in.unreachable_frontiers = 1;
  EXPECT_TRUE(loop.step(in).cancel_goal);  // the goal's frontier is gone from here
  in = ready(13.5, {}, GoalStatus::kNone, Pose2D{2, 0, 0});
  in.unreachable_frontiers = 1;
  ASSERT_TRUE(loop.step(in).escape_for_unreachable);
  // The move took 15 s; then A again, from 1 m farther than the closest approach.
  LoopCommand cmd = loop.step(ready(31.0, {kA}, GoalStatus::kNone, Pose2D{1, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.0);
  cmd = loop.step(ready(32.0, {kA}, GoalStatus::kActive, Pose2D{1, 0, 0}));
  EXPECT_FALSE(cmd.cancel_goal) << "given up " << (32.0 - 5.0) << " s after the last progress, before the move";
  EXPECT_TRUE(cmd.blacklist.empty());
  // Getting closer than after the move is progress, although not closer than before it.
  cmd = loop.step(ready(50.0, {kA}, GoalStatus::kActive, Pose2D{1.5, 0, 0}));
  EXPECT_FALSE(cmd.cancel_goal);
  cmd = loop.step(ready(70.0, {kA}, GoalStatus::kActive, Pose2D{1.5, 0, 0}));
  EXPECT_FALSE(cmd.cancel_goal);
  // Without progress for the whole timeout it is given up as before.
  cmd = loop.step(ready(76.0, {kA}, GoalStatus::kActive, Pose2D{1.5, 0, 0}));
  EXPECT_TRUE(cmd.cancel_goal);
  EXPECT_EQ(cmd.blacklist.size(), 1u);
}

TEST(ExplorationLoop, DrivingRoundAWallTowardsTheGoalIsProgress)
{
  // The goal lies 3 m away behind a wall; the path round it first leads away. The straight-line
  // distance grows for 40 s while the frontier node's path distance shrinks: progress, no failure.
  LoopParams p = testParams();
  ExplorationLoop loop{p};
  FrontierGoal a = kA;
  a.path_distance = 12.0;
  loop.step(ready(0.0, {a}));
  for (int k = 1; k <= 40; ++k)
  {
    a.path_distance = 12.0 - 0.25 * k;
    const LoopCommand cmd = loop.step(ready(k, {a}, GoalStatus::kActive, Pose2D{-0.2 * k, 0, 0}));
    ASSERT_TRUE(cmd.blacklist.empty()) << "at " << k << " s";
    ASSERT_FALSE(cmd.escape) << "at " << k << " s";
  }
  EXPECT_EQ(loop.failures(), 0u);
  // Standing still, the path distance stays: no progress, the goal is given up in time.
  bool failed = false;
  for (int k = 41; k <= 41 + static_cast<int>(p.progress_timeout) + 2 && !failed; ++k)
    failed = !loop.step(ready(k, {a}, GoalStatus::kActive, Pose2D{-8, 0, 0})).blacklist.empty();
  EXPECT_TRUE(failed);
}

TEST(ExplorationLoop, TooManyConsecutiveFailuresFail)
{
  LoopParams p = testParams();
  p.max_consecutive_failures = 2;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB, kC}));
  loop.step(ready(1.0, {kA, kB, kC}, GoalStatus::kPlanFailed));
  const auto cmd = loop.step(ready(2.0, {kA, kB, kC}, GoalStatus::kPlanFailed));
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.state(), LoopState::kFailed);
  EXPECT_EQ(loop.outcome(), Outcome::kPlannerFailed);
}

TEST(ExplorationLoop, NoProgressWithinTheTimeoutGivesUpOnTheGoal)
{
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB}));
  // Approaching: fine.
  for (int i = 1; i <= 5; ++i)
    EXPECT_TRUE(loop.step(ready(i, {kA, kB}, GoalStatus::kActive, Pose2D{0.4 * i, 0, 0})).blacklist.empty());
  // Stuck at x = 2 (1 m short) from t = 5 on.
  LoopCommand last;
  double t = 5.0;
  while (t < 20.0 && last.blacklist.empty())
  {
    t += 0.5;
    last = loop.step(ready(t, {kA, kB}, GoalStatus::kActive, Pose2D{2.0, 0, 0}));
  }
  ASSERT_EQ(last.blacklist.size(), 1u);
  EXPECT_GT(t, 15.0 - 1e-9);
  EXPECT_LT(t, 16.0 + 1e-9);
  ASSERT_TRUE(last.send_goal);
  EXPECT_DOUBLE_EQ(last.send_goal->y, 5.0);
}

TEST(ExplorationLoop, VanishedFrontierMeansANewGoalWithoutBlame)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  const auto cmd = loop.step(ready(2.0, {kB, kC}, GoalStatus::kActive, Pose2D{1, 0, 0}));
  EXPECT_TRUE(cmd.blacklist.empty());
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  EXPECT_EQ(cmd.why, "the last goal's frontier was explored or moved");
  EXPECT_EQ(loop.failures(), 0u);
}

TEST(ExplorationLoop, SwitchesOnlyForAMuchBetterFrontier)
{
  LoopParams p = testParams();
  p.switch_margin = 1.0;
  p.min_switch_interval = 5.0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB}));
  // A near-equal newcomer (2.5 vs 3.0): keep A.
  const FrontierGoal close_call{Pose2D{0, -2.5, 0}, 2.5};
  EXPECT_FALSE(loop.step(ready(1.0, {close_call, kA}, GoalStatus::kActive, Pose2D{0.5, 0, 0})).send_goal);
  // A much better one (0.5 vs 3.0): switch.
  const FrontierGoal much_better{Pose2D{0, -0.5, 0}, 0.5};
  const auto cmd = loop.step(ready(6.0, {much_better, kA}, GoalStatus::kActive, Pose2D{1.0, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, -0.5);
  EXPECT_EQ(cmd.why, "a frontier of cost 0.50 against the last goal's 3.00");
  EXPECT_EQ(loop.switches(), 1u);
  // And not straight back within the interval, even if A looks much better again.
  const FrontierGoal a_better{Pose2D{3, 0, 0}, -5.0};
  EXPECT_FALSE(loop.step(ready(7.0, {a_better, much_better}, GoalStatus::kActive, Pose2D{1, -0.2, 0})).send_goal);
}

TEST(ExplorationLoop, SwitchMarginGrowsWithTheGoalsCost)
{
  // corridor_a, seed 2: driving to a room 3 m ahead (cost 7.31), a frontier behind the robot of
  // cost 6.28 beat the fixed margin of 1.0; the robot turned back, and came back for that room at
  // the end with a 53 m path. A quarter of 7.31 is 1.83: no switch.
  LoopParams p = testParams();
  p.switch_margin = 1.0;
  p.switch_fraction = 0.25;
  p.min_switch_interval = 5.0;
  const FrontierGoal ahead{Pose2D{3, 0, 0}, 7.31};
  const FrontierGoal behind{Pose2D{-4, 0, 0}, 6.28};
  const FrontierGoal much_better{Pose2D{0, 4, 0}, 5.2};
  {
    ExplorationLoop loop{p};
    loop.step(ready(0.0, {ahead}));
    EXPECT_FALSE(loop.step(ready(6.0, {behind, ahead}, GoalStatus::kActive, Pose2D{0.5, 0, 0})).send_goal);
    // 5.2 + 1.83 < 7.31: a switch.
    const auto cmd = loop.step(ready(12.0, {much_better, ahead}, GoalStatus::kActive, Pose2D{1, 0, 0}));
    ASSERT_TRUE(cmd.send_goal);
    EXPECT_DOUBLE_EQ(cmd.send_goal->y, 4.0);
  }
  // switch_fraction 0: the fixed margin alone, as before.
  p.switch_fraction = 0.0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {ahead}));
  const auto cmd = loop.step(ready(6.0, {behind, ahead}, GoalStatus::kActive, Pose2D{0.5, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, -4.0);
  // Costs below zero (a large gain): the margin is a share of the magnitude.
  p.switch_fraction = 0.5;
  ExplorationLoop negative{p};
  negative.step(ready(0.0, {FrontierGoal{Pose2D{3, 0, 0}, -4.0}}));
  EXPECT_FALSE(negative.step(ready(6.0, {FrontierGoal{Pose2D{-4, 0, 0}, -5.5}, FrontierGoal{Pose2D{3, 0, 0}, -4.0}},
                                   GoalStatus::kActive, Pose2D{0.5, 0, 0}))
                   .send_goal);
  EXPECT_TRUE(negative.step(ready(12.0, {FrontierGoal{Pose2D{-4, 0, 0}, -6.5}, FrontierGoal{Pose2D{3, 0, 0}, -4.0}},
                                  GoalStatus::kActive, Pose2D{1, 0, 0}))
                  .send_goal);
}

TEST(ExplorationLoop, AnEmptyFirstMapIsNoVerdict)
{
  // The first maps know nothing (a lidar spinning up, scans below range_min): wait, then the
  // frontiers of a map that knows something are explored.
  {
    ExplorationLoop loop{LoopParams{}};
    LoopInputs in = ready(0.0, {});
    in.known_area = 0.0;
    EXPECT_FALSE(loop.step(in).finished);
    in.now = 6.0;
    EXPECT_FALSE(loop.step(in).finished);
    in = ready(7.0, {kA});
    in.known_area = 12.0;
    EXPECT_TRUE(loop.step(in).send_goal);
  }
  // A robot whose scans never see anything (started inside an obstacle): no_frontiers after 10 s.
  {
    ExplorationLoop loop{LoopParams{}};
    LoopInputs in = ready(0.0, {});
    in.known_area = 0.0;
    EXPECT_FALSE(loop.step(in).finished);
    in.now = 9.5;
    EXPECT_FALSE(loop.step(in).finished);
    in.now = 10.5;
    EXPECT_TRUE(loop.step(in).finished);
    EXPECT_EQ(loop.outcome(), Outcome::kNoFrontiers);
  }
  // A map that knows a closed room and no frontier: no_frontiers at once.
  {
    ExplorationLoop loop{LoopParams{}};
    LoopInputs in = ready(0.0, {});
    in.known_area = 4.0;
    EXPECT_TRUE(loop.step(in).finished);
    EXPECT_EQ(loop.outcome(), Outcome::kNoFrontiers);
  }
}

TEST(ExplorationLoop, CompletionOutcomes)
{
  {
    ExplorationLoop loop{testParams()};
    const auto cmd = loop.step(ready(0.0, {}));
    EXPECT_TRUE(cmd.finished);
    EXPECT_EQ(loop.outcome(), Outcome::kNoFrontiers);
    EXPECT_EQ(loop.state(), LoopState::kComplete);
  }
  {
    ExplorationLoop loop{testParams()};
    loop.step(ready(0.0, {kA}));
    const auto cmd = loop.step(ready(9.0, {}, GoalStatus::kSucceeded, Pose2D{3, 0, 0}));
    EXPECT_TRUE(cmd.finished);
    EXPECT_EQ(loop.outcome(), Outcome::kComplete);
    EXPECT_FALSE(loop.step(ready(10.0, {kB})).send_goal);  // finished stays finished
  }
}

TEST(ExplorationLoop, MaxTimeStopsAndCancels)
{
  LoopParams p = testParams();
  p.max_time = 100.0;
  ExplorationLoop loop{p};
  EXPECT_FALSE(loop.timeUp(10.0));  // not started
  loop.step(ready(10.0, {kA}));
  EXPECT_FALSE(loop.step(ready(109.0, {kA}, GoalStatus::kActive, Pose2D{2.9, 0, 0})).finished);
  EXPECT_FALSE(loop.timeUp(109.9));
  EXPECT_TRUE(loop.timeUp(110.0));  // what the nodelet asks before it steps (during a recovery)
  const auto cmd = loop.step(ready(110.0, {kA}, GoalStatus::kActive, Pose2D{2.9, 0, 0}));
  EXPECT_TRUE(cmd.finished);
  EXPECT_TRUE(cmd.cancel_goal);
  EXPECT_EQ(loop.state(), LoopState::kStopped);
  EXPECT_EQ(loop.outcome(), Outcome::kMaxTime);
}

TEST(ExplorationLoop, PauseResumeStopRestart)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  loop.pause();
  EXPECT_EQ(loop.state(), LoopState::kPaused);
  EXPECT_FALSE(loop.step(ready(1.0, {kB}, GoalStatus::kActive)).send_goal);
  loop.resume();
  const auto cmd = loop.step(ready(2.0, {kB}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
  loop.stop();
  EXPECT_EQ(loop.state(), LoopState::kStopped);
  EXPECT_EQ(loop.outcome(), Outcome::kStopped);
  EXPECT_FALSE(loop.step(ready(3.0, {kA})).send_goal);
  loop.restart();
  EXPECT_TRUE(loop.step(ready(4.0, {kA})).send_goal);
}

TEST(ExplorationLoop, KeepsItsGoalWhenThePoseIsBrieflyMissing)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA}));
  LoopInputs no_pose = ready(1.0, {kA}, GoalStatus::kActive);
  no_pose.pose.reset();
  const auto cmd = loop.step(no_pose);
  EXPECT_FALSE(cmd.cancel_goal);
  EXPECT_TRUE(loop.goal());
}

TEST(ExplorationLoop, AFrontierStillThereAtAReachedViewpointIsExhausted)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  // A reached; its frontier (a slot seen at a grazing angle) is still reported 0.2 m away.
  const FrontierGoal a_again{Pose2D{3.2, 0, 0}, 0.5};
  auto cmd = loop.step(ready(5.0, {a_again, kB}, GoalStatus::kSucceeded, Pose2D{3, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0) << "went back to the exhausted frontier";
  EXPECT_EQ(loop.exhaustedFrontiers(), 1u);
  // B reached too; only the exhausted one is left: complete, not all_blacklisted.
  cmd = loop.step(ready(9.0, {a_again}, GoalStatus::kSucceeded, Pose2D{0, 5, 0}));
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.outcome(), Outcome::kComplete);

  // Off: the same frontier is taken again.
  LoopParams off = testParams();
  off.exhausted_radius = 0.0;
  ExplorationLoop plain{off};
  plain.step(ready(0.0, {kA, kB}));
  cmd = plain.step(ready(5.0, {a_again, kB}, GoalStatus::kSucceeded, Pose2D{3, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.2);
}

TEST(ExplorationLoop, NeverResendsTheCurrentGoalWhenTheBestRankedFrontierIsExhausted)
{
  // The livelock of issue #10: the frontier node ranks first a frontier the loop has exhausted; a
  // "switch" to it used to select the current goal again, resend it and reset the watchdog.
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  p.min_switch_interval = 0.0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB}));
  const FrontierGoal a_exhausted{Pose2D{3.1, 0, 0}, 0.1};
  ASSERT_TRUE(loop.step(ready(1.0, {a_exhausted, kB}, GoalStatus::kSucceeded, Pose2D{3, 0, 0})).send_goal);
  ASSERT_DOUBLE_EQ(loop.goal()->y, 5.0);
  unsigned resent = 0;
  LoopCommand cmd;
  double t = 1.0;
  // The robot stands still at (3, 0): no approach, no gain.
  while (t < 30.0 && cmd.blacklist.empty())
  {
    t += 0.5;
    cmd = loop.step(ready(t, {a_exhausted, kB}, GoalStatus::kActive, Pose2D{3, 0, 0}));
    resent += cmd.send_goal && cmd.blacklist.empty() ? 1 : 0;
  }
  EXPECT_EQ(resent, 0u) << "the current goal was sent again";
  EXPECT_EQ(loop.switches(), 0u);
  ASSERT_EQ(cmd.blacklist.size(), 1u) << "the watchdog never fired";
  EXPECT_NEAR(t, 11.5, 0.6);
  EXPECT_EQ(loop.lastFailure(), Outcome::kNoProgress);
}

TEST(ExplorationLoop, AFrontierUnreachableForAMomentIsNotAVanishedOne)
{
  // In a doorway the frontier node may call the goal's frontier unreachable for one map (the
  // dilated jambs touch), then reachable again: the goal is kept, not swapped back and forth.
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  ASSERT_DOUBLE_EQ(loop.goal()->x, 3.0);
  LoopInputs in = ready(1.0, {kB}, GoalStatus::kActive, Pose2D{1, 0, 0});
  in.all_frontiers = {kA.viewpoint, kB.viewpoint};
  auto cmd = loop.step(in);
  EXPECT_FALSE(cmd.send_goal);
  EXPECT_FALSE(cmd.cancel_goal);
  EXPECT_DOUBLE_EQ(loop.goal()->x, 3.0);
  // Gone from the whole message: explored, a new goal.
  in = ready(2.0, {kB}, GoalStatus::kActive, Pose2D{1.5, 0, 0});
  in.all_frontiers = {kB.viewpoint};
  cmd = loop.step(in);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0);
}

TEST(ExplorationLoop, FrontiersWithNothingToSeeAreNoGoalsAndDoNotKeepItFromCompleting)
{
  ExplorationLoop loop{testParams()};
  const FrontierGoal sliver{Pose2D{1, 0, 0}, 1.0, 0.2};   // 0.2 m2 to see: below 0.5
  const FrontierGoal room{Pose2D{0, 5, 0}, 5.0, 12.0};
  auto cmd = loop.step(ready(0.0, {sliver, room}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->y, 5.0) << "went to the sliver first";
  EXPECT_EQ(loop.unproductiveFrontiers(), 1u);
  cmd = loop.step(ready(9.0, {sliver}, GoalStatus::kSucceeded, Pose2D{0, 5, 0}));
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.outcome(), Outcome::kComplete);
  // A gain that is not known counts as worth a visit.
  ExplorationLoop other{testParams()};
  const FrontierGoal unknown_gain{Pose2D{1, 0, 0}, 1.0};
  cmd = other.step(ready(0.0, {unknown_gain}));
  ASSERT_TRUE(cmd.send_goal);
}

TEST(ExplorationLoop, DoesNotShuttleBetweenTwoFrontiers)
{
  LoopParams p = testParams();
  p.switch_margin = 1.0;
  p.min_switch_interval = 5.0;
  p.switch_back_block = 60.0;
  ExplorationLoop loop{p};
  const FrontierGoal a{Pose2D{10, 0, 0}, 10.0};
  const FrontierGoal b{Pose2D{-5, 0, 0}, 5.0};
  loop.step(ready(0.0, {a, b}));  // (the frontier node's ranking put A first at first)
  ASSERT_DOUBLE_EQ(loop.goal()->x, 10.0);
  // B becomes much better: switch once.
  auto cmd = loop.step(ready(6.0, {b, a}, GoalStatus::kActive, Pose2D{0.5, 0, 0}));
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, -5.0);
  EXPECT_FALSE(cmd.cancel_goal) << "a switch replaces the goal; it does not stop the robot first";
  // Costs cross back and forth as the robot turns: no switch back to A within the block.
  const FrontierGoal a_cheap{Pose2D{10, 0, 0}, 1.0};
  const FrontierGoal b_dear{Pose2D{-5, 0, 0}, 8.0};
  unsigned sent = 0;
  for (double t = 12.0; t < 60.0; t += 6.0)
  {
    sent += loop.step(ready(t, {a_cheap, b_dear}, GoalStatus::kActive, Pose2D{0.5 - 0.3 * t / 6.0, 0, 0})).send_goal
                ? 1
                : 0;
    sent += loop.step(ready(t + 3, {b, a}, GoalStatus::kActive, Pose2D{0.5 - 0.3 * t / 6.0, 0, 0})).send_goal ? 1 : 0;
  }
  EXPECT_EQ(sent, 0u);
  EXPECT_EQ(loop.switches(), 1u);
  EXPECT_DOUBLE_EQ(loop.goal()->x, -5.0);
}

TEST(ExplorationLoop, ALateSuccessWithTheRobotElsewhereIsNoVisit)
{
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA, kB}));
  // "Succeeded" arrives while the robot is still 2 m from A: A is not exhausted ...
  auto cmd = loop.step(ready(2.0, {kA, kB}, GoalStatus::kSucceeded, Pose2D{1, 0, 0}));
  EXPECT_EQ(loop.exhaustedFrontiers(), 0u);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 3.0) << "A is still to be seen from where it was chosen";
  // ... and a map with only A left is not complete.
  cmd = loop.step(ready(3.0, {kA}, GoalStatus::kActive, Pose2D{1.5, 0, 0}));
  EXPECT_FALSE(cmd.finished);
}

TEST(ExplorationLoop, NewlyKnownAreaIsProgress)
{
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB}));
  // Standing still (say, turning in place) while the map grows: no timeout.
  for (double t = 0.5; t <= 30.0; t += 0.5)
  {
    LoopInputs in = ready(t, {kA, kB}, GoalStatus::kActive, Pose2D{0, 0, 0});
    in.known_area = 10.0 + t;
    ASSERT_TRUE(loop.step(in).blacklist.empty()) << "at t = " << t;
  }
  // The map stops growing: the timeout runs from the last gain.
  LoopCommand cmd;
  double t = 30.0;
  while (t < 60.0 && cmd.blacklist.empty())
  {
    t += 0.5;
    LoopInputs in = ready(t, {kA, kB}, GoalStatus::kActive, Pose2D{0, 0, 0});
    in.known_area = 40.0;
    cmd = loop.step(in);
  }
  ASSERT_EQ(cmd.blacklist.size(), 1u);
  EXPECT_NEAR(t, 40.5, 0.6);
}

TEST(ExplorationLoop, ComingBackToAPlaceIsNoProgress)
{
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  p.min_switch_interval = 0.0;
  ExplorationLoop loop{p};
  const FrontierGoal far{Pose2D{6, 0, 0}, 6.0};
  loop.step(ready(0.0, {far, kB}));
  // The robot gets to 2 m of it, then its frontier vanishes for a moment (B is taken) ...
  loop.step(ready(4.0, {far, kB}, GoalStatus::kActive, Pose2D{4, 0, 0}));
  ASSERT_TRUE(loop.step(ready(5.0, {kB}, GoalStatus::kActive, Pose2D{4, 0, 0})).send_goal);
  // ... and comes back as the best one: taken again, but being 2 m, then 3 m from it (never
  // closer than it was) gains nothing, so the watchdog runs from the last real progress (t = 4).
  ASSERT_TRUE(loop.step(ready(6.0, {far}, GoalStatus::kActive, Pose2D{4, 0, 0})).send_goal);
  LoopCommand cmd;
  double t = 6.0;
  while (t < 30.0 && cmd.blacklist.empty())
  {
    t += 0.5;
    cmd = loop.step(ready(t, {far, kB}, GoalStatus::kActive, Pose2D{3, 0, 0}));
  }
  ASSERT_EQ(cmd.blacklist.size(), 1u);
  EXPECT_NEAR(t, 14.5, 0.6);
}

TEST(ExplorationLoop, ComingBackToAPlaceAfterTheMapGrewIsAFreshApproach)
{
  // ComingBackToAPlaceIsNoProgress, but the map grows after the robot left the place: the return
  // counts from where the robot is when it takes the place again, so a long drive back is progress.
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  p.min_switch_interval = 0.0;
  ExplorationLoop loop{p};
  const FrontierGoal far{Pose2D{6, 0, 0}, 6.0};
  const FrontierGoal behind{Pose2D{-20, 0, 0}, 20.0};
  auto at = [&](double t, std::vector<FrontierGoal> fs, double x, double area) {
    LoopInputs in = ready(t, std::move(fs), GoalStatus::kActive, Pose2D{x, 0, 0});
    in.known_area = area;
    return in;
  };
  loop.step(at(0.0, {far, behind}, 0.0, 10.0));
  loop.step(at(4.0, {far, behind}, 4.0, 10.0));                         // 2 m from it ...
  ASSERT_TRUE(loop.step(at(5.0, {behind}, 4.0, 10.0)).send_goal);      // ... it vanishes: the other one
  ASSERT_TRUE(loop.step(at(6.0, {behind}, -10.0, 20.0)).send_goal == std::nullopt);  // the map grows
  // Far from it now (16 m), it is the best again: approaching it from there is progress, for as
  // long as the drive takes (0.5 m per step, beyond progress_timeout).
  ASSERT_TRUE(loop.step(at(7.0, {far}, -10.0, 20.0)).send_goal);
  double x = -10.0;
  for (double t = 7.5; t <= 30.0; t += 0.5)
  {
    x += 0.25;
    const LoopCommand cmd = loop.step(at(t, {far}, x, 20.0));
    ASSERT_TRUE(cmd.blacklist.empty()) << "given up at t = " << t << ", x = " << x;
  }
}

TEST(ExplorationLoop, AGoalBehindAWallFromOneReachedIsApproachedByItsOwnPath)
{
  // The office: the mouths of two slots on either side of a divider, 0.7 m apart and 18 m apart by
  // path. The robot stood at the first one; the second is then approached through the corridor.
  // Neither the first one's closest approach (0 m) nor its frontier, which lies within
  // frontier_match_radius of the second goal, is the second goal's: each was, and the goal was
  // given up as no_progress 25 s into the drive (twice in one office run).
  LoopParams p = testParams();
  p.progress_timeout = 10.0;
  p.min_switch_interval = 0.0;
  ExplorationLoop loop{p};
  const FrontierGoal here{Pose2D{6, 0, 0}, 6.0, -1.0, 6.0};
  ASSERT_TRUE(loop.step(ready(0.0, {here}, GoalStatus::kNone, Pose2D{0, 0, 0})).send_goal);
  double t = 0.0;
  for (double x = 0.5; x <= 6.0; x += 0.5)  // there, 0.5 m a step
  {
    t += 0.5;
    FrontierGoal h = here;
    h.path_distance = 6.0 - x;
    ASSERT_TRUE(loop.step(ready(t, {h}, GoalStatus::kActive, Pose2D{x, 0, 0})).blacklist.empty());
  }
  // Arrived; its frontier stays (seen as well as it can be) and the one beyond the divider is next.
  t += 0.5;
  FrontierGoal beyond{Pose2D{6, 0.7, 0}, 18.0, -1.0, 18.0};
  FrontierGoal stays = here;
  stays.path_distance = 0.0;
  const LoopCommand next = loop.step(ready(t, {stays, beyond}, GoalStatus::kSucceeded, Pose2D{6, 0, 0}));
  ASSERT_TRUE(next.send_goal);
  ASSERT_NEAR(next.send_goal->y, 0.7, 1e-9);
  // Round through the corridor: its own path distance falls, the first one's grows; the first
  // frontier is listed first (it is the cheaper one, but exhausted).
  for (int k = 1; k <= 70; ++k)
  {
    t += 0.5;
    stays.path_distance = 0.25 * k;
    beyond.path_distance = 18.0 - 0.25 * k;
    const LoopCommand cmd = loop.step(ready(t, {stays, beyond}, GoalStatus::kActive, Pose2D{6, -0.01 * k, 0}));
    ASSERT_TRUE(cmd.blacklist.empty()) << "given up at t = " << t << ", " << beyond.path_distance << " m to go";
    ASSERT_FALSE(cmd.send_goal) << "at t = " << t;
  }
}

TEST(ExplorationLoop, StallsAreRecoveredThenEndTheExplorationAsStalled)
{
  LoopParams p = testParams();
  p.progress_timeout = 1000.0;  // only the loop-level detector acts here
  p.stall_timeout = 20.0;
  p.max_stalls = 2;
  p.max_consecutive_failures = 100;
  ExplorationLoop loop{p};
  std::vector<FrontierGoal> many;
  for (int i = 0; i < 10; ++i)
    many.push_back(FrontierGoal{Pose2D{3.0 + 2.0 * i, 0, 0}, 3.0 + i});
  loop.step(ready(0.0, many));
  unsigned escapes = 0;
  double t = 0.0;
  LoopCommand cmd;
  while (t < 200.0 && !cmd.finished)
  {
    t += 0.5;
    cmd = loop.step(ready(t, many, GoalStatus::kActive, Pose2D{0, 0, 0}));
    if (cmd.escape)
    {
      ++escapes;
      EXPECT_EQ(cmd.blacklist.size(), 1u) << "a stall gives the goal up";
      EXPECT_TRUE(cmd.cancel_goal);
      EXPECT_FALSE(cmd.send_goal) << "the escape move comes first";
      t += 0.5;
      cmd = loop.step(ready(t, many, GoalStatus::kNone, Pose2D{0, 0, 0}));
      EXPECT_TRUE(cmd.send_goal) << "then another frontier";
    }
  }
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(escapes, 2u);
  EXPECT_EQ(loop.stalls(), 3u);
  EXPECT_EQ(loop.outcome(), Outcome::kStalled);
  EXPECT_EQ(loop.state(), LoopState::kFailed);
  EXPECT_NEAR(t, 60.5, 1.1);
}

TEST(ExplorationLoop, ProgressResetsTheStallCount)
{
  LoopParams p = testParams();
  p.progress_timeout = 1000.0;
  p.stall_timeout = 20.0;
  p.max_stalls = 1;
  ExplorationLoop loop{p};
  loop.step(ready(0.0, {kA, kB, kC}));
  LoopCommand cmd;
  double t = 0.0;
  double area = 5.0;
  // Stall, recover, gain, stall, recover, gain ...: never ends.
  while (t < 200.0)
  {
    t += 0.5;
    if (std::fmod(t, 30.0) == 0.0)
      area += 5.0;
    LoopInputs in = ready(t, {kA, kB, kC}, GoalStatus::kActive, Pose2D{0, 0, 0});
    in.known_area = area;
    cmd = loop.step(in);
    ASSERT_FALSE(cmd.finished) << "at t = " << t;
  }
  EXPECT_GT(loop.stalls(), 3u);
}

TEST(LoopParams, ValidationNamesTheValue)
{
  LoopParams p = testParams();
  std::string why;
  EXPECT_TRUE(p.validate(&why)) << why;
  p.progress_timeout = -1.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("progress_timeout -1"), std::string::npos) << why;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(ExplorationLoop, AGoalWhoseFrontierLeftTheWavefrontsReachIsKeptWhileNothingElseIsSelectable)
{
  // doors_a seed 3: driving up to a 0.5 m door, the robot maps its jambs a cell thicker and the
  // frontier node's wavefront no longer passes it; the goal's (narrow) frontier beyond the door
  // leaves the message and the others there are unreachable. The planner still follows its path
  // through the door. Cancelling there and looking from the door ended the run complete at 0.81.
  // (Without a followed path, status none, the goal is dropped: the test above.)
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA}));
  loop.step(ready(1.0, {kA}, GoalStatus::kActive, Pose2D{1, 0, 0}));
  LoopInputs in = ready(2.0, {}, GoalStatus::kActive, Pose2D{2, 0, 0});
  in.unreachable_frontiers = 3;
  in.all_frontiers = {Pose2D{6, 2, 0}, Pose2D{7, -2, 0}, Pose2D{9, 0, 0}};
  auto cmd = loop.step(in);
  EXPECT_TRUE(cmd.kept_goal);
  EXPECT_FALSE(cmd.cancel_goal);
  EXPECT_FALSE(cmd.escape);
  EXPECT_FALSE(cmd.finished);
  ASSERT_TRUE(loop.goal());
  EXPECT_DOUBLE_EQ(loop.goal()->x, 3.0);
  EXPECT_EQ(loop.state(), LoopState::kFollowing);
  in.now = 2.5;
  cmd = loop.step(in);
  EXPECT_FALSE(cmd.kept_goal);  // said once per stretch
  EXPECT_FALSE(cmd.cancel_goal);
  // Through the door, the rooms beyond are in reach again: one of them is taken.
  in = ready(3.0, {FrontierGoal{Pose2D{6, 2, 0}, 2.0}}, GoalStatus::kActive, Pose2D{2.8, 0, 0});
  cmd = loop.step(in);
  ASSERT_TRUE(cmd.send_goal);
  EXPECT_DOUBLE_EQ(cmd.send_goal->x, 6.0);
  EXPECT_EQ(cmd.why, "the last goal's frontier was explored or moved");
  // Once the goal is reached, what is left is judged as ever: unreachable frontiers get the
  // fresh look and the escape move, never a completion on the spot.
  in = ready(8.0, {}, GoalStatus::kSucceeded, Pose2D{6, 2, 0});
  in.unreachable_frontiers = 2;
  cmd = loop.step(in);
  EXPECT_FALSE(cmd.finished);
  EXPECT_EQ(loop.state(), LoopState::kSelecting);
}

TEST(ExplorationLoop, AGoalWhoseFrontierWasExploredIsCancelledWhenNoneIsUnreachable)
{
  // The goal's frontier is gone and nothing is unreachable: explored, and the run is complete.
  ExplorationLoop loop{testParams()};
  loop.step(ready(0.0, {kA}));
  loop.step(ready(1.0, {kA}, GoalStatus::kActive, Pose2D{1, 0, 0}));
  const auto cmd = loop.step(ready(2.0, {}, GoalStatus::kActive, Pose2D{2, 0, 0}));
  EXPECT_FALSE(cmd.kept_goal);
  EXPECT_TRUE(cmd.cancel_goal);
  EXPECT_TRUE(cmd.finished);
  EXPECT_EQ(loop.outcome(), Outcome::kComplete);
}
