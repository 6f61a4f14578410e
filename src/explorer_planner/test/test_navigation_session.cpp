// NavigationSession: the planner's goal/replan state machine, driven by hand (no planner, no ROS).
#include <gtest/gtest.h>

#include "explorer_planner/navigation_session.h"

namespace explorer_planner
{
namespace
{
using explorer_core::Pose2D;

PlanResult success(double x_end)
{
  PlanResult r;
  r.status = PlanStatus::kSuccess;
  r.path = {Pose2D{0, 0, 0}, Pose2D{x_end * 0.5, 0, 0}, Pose2D{x_end, 0, 0}};
  return r;
}

PlanResult failure(PlanStatus s)
{
  PlanResult r;
  r.status = s;
  r.message = "no way";
  return r;
}

TEST(NavigationSession, PlansPublishesAndSucceedsOnReached)
{
  NavigationSession s;
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 7);
  ASSERT_TRUE(a.plan);
  EXPECT_EQ(a.plan->seed, 7);
  EXPECT_FALSE(a.publish_path);
  EXPECT_FALSE(a.finished);
  a = s.planDone(a.plan_job, success(2.0));
  ASSERT_TRUE(a.publish_path);
  EXPECT_EQ(a.publish_path->size(), 3u);
  const uint64_t path = a.path_id;
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kTracking, 1.0, "").finished);
  a = s.controllerStatus(path, TrackState::kReached, 2.0, "");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kSucceeded);
  EXPECT_EQ(a.goal_id, 1u);
  EXPECT_FALSE(a.publish_path) << "reached: the controller has stopped already";
  EXPECT_FALSE(s.active());
}

TEST(NavigationSession, NewGoalPreemptsWithoutStoppingAndOldStatusesDoNotCount)
{
  NavigationSession s;
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, success(2.0));
  const uint64_t old_path = a.path_id;
  // A second goal while the first is driven: the first is preempted, no empty path is published.
  a = s.start(2, Pose2D{5, 0, 0}, Pose2D{1, 0, 0}, 2);
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kPreempted);
  EXPECT_EQ(a.goal_id, 1u);
  EXPECT_FALSE(a.publish_path) << "a goal change must not stop the robot";
  ASSERT_TRUE(a.plan);
  const uint64_t job = a.plan_job;
  // The controller still reports REACHED about the old path: not the new goal's success.
  EXPECT_FALSE(s.controllerStatus(old_path, TrackState::kReached, 3.0, "").finished);
  EXPECT_FALSE(s.controllerStatus(0, TrackState::kReached, 3.0, "").finished);
  a = s.planDone(job, success(5.0));
  ASSERT_TRUE(a.publish_path);
  EXPECT_NE(a.path_id, old_path);
  EXPECT_FALSE(s.controllerStatus(old_path, TrackState::kReached, 4.0, "").finished);
  a = s.controllerStatus(a.path_id, TrackState::kReached, 4.0, "");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(a.goal_id, 2u);
}

TEST(NavigationSession, StaleJobResultsAreDropped)
{
  NavigationSession s;
  const NavActions first = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  const NavActions second = s.start(2, Pose2D{4, 0, 0}, Pose2D{}, 2);
  EXPECT_NE(first.plan_job, second.plan_job);
  // The first goal's query comes back late: neither published nor a failure of the second goal.
  NavActions a = s.planDone(first.plan_job, success(2.0));
  EXPECT_FALSE(a.publish_path);
  EXPECT_FALSE(a.finished);
  a = s.planDone(first.plan_job, failure(PlanStatus::kNoSolution));
  EXPECT_FALSE(a.finished);
  EXPECT_TRUE(s.active());
  a = s.planDone(second.plan_job, success(4.0));
  EXPECT_TRUE(a.publish_path);
}

TEST(NavigationSession, FirstPlanFailureFinishesWithTypedCodeAndStops)
{
  NavigationSession s;
  NavActions a = s.start(3, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, failure(PlanStatus::kGoalInvalid));
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kGoalInvalid);
  ASSERT_TRUE(a.publish_path);
  EXPECT_TRUE(a.publish_path->empty());

  a = s.start(4, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, failure(PlanStatus::kStartInvalid));
  EXPECT_EQ(*a.finished, NavCode::kStartInvalid);
  a = s.start(5, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, failure(PlanStatus::kNoSolution));
  EXPECT_EQ(*a.finished, NavCode::kNoSolution);
}

TEST(NavigationSession, BlockedPathIsReplannedAndGivenUpAfterTheAllowedFailures)
{
  NavParams p;
  p.max_replan_failures = 2;
  NavigationSession s(p);
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, success(2.0));
  // A map that does not block the path: nothing to do.
  EXPECT_FALSE(s.mapChanged(-1, Pose2D{}, 2).plan);
  // Blocked: a replan, and the robot keeps its path while it runs.
  a = s.mapChanged(1, Pose2D{0.2, 0, 0}, 3);
  ASSERT_TRUE(a.plan);
  EXPECT_FALSE(a.publish_path);
  // A second blocking map while the replan runs: no second query at once.
  EXPECT_FALSE(s.mapChanged(1, Pose2D{0.3, 0, 0}, 4).plan);
  // The replan fails; the map had blocked the path meanwhile: replanned at once.
  a = s.planDone(a.plan_job, failure(PlanStatus::kNoSolution));
  EXPECT_FALSE(a.finished);
  ASSERT_TRUE(a.plan);
  EXPECT_EQ(a.plan->start.x, 0.3);
  // It fails again: stop in front of the obstacle, wait for a map.
  a = s.planDone(a.plan_job, failure(PlanStatus::kNoSolution));
  EXPECT_FALSE(a.finished);
  ASSERT_TRUE(a.publish_path);
  EXPECT_TRUE(a.publish_path->empty());
  // Stopped: any new map gets another try; the third failure ends the goal.
  a = s.mapChanged(-1, Pose2D{0.3, 0, 0}, 5);
  ASSERT_TRUE(a.plan);
  a = s.planDone(a.plan_job, failure(PlanStatus::kNoSolution));
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kNoSolution);
  EXPECT_EQ(s.replanFailures(), 3);
}

TEST(NavigationSession, SuccessfulReplanResetsTheFailureCount)
{
  NavigationSession s;
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, success(2.0));
  a = s.mapChanged(1, Pose2D{}, 2);
  a = s.planDone(a.plan_job, failure(PlanStatus::kNoSolution));
  EXPECT_EQ(s.replanFailures(), 1);
  a = s.mapChanged(-1, Pose2D{}, 3);
  a = s.planDone(a.plan_job, success(2.0));
  EXPECT_TRUE(a.publish_path);
  EXPECT_EQ(s.replanFailures(), 0);
}

/// A session with `patience` whose goal 1 has its path; `path` is that path's id.
NavigationSession followingWithPatience(double patience, uint64_t* path)
{
  NavParams p;
  p.controller_patience = patience;
  NavigationSession s(p);
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, success(2.0));
  *path = a.path_id;
  return s;
}

TEST(NavigationSession, ControllerBlockedAndPatience)
{
  uint64_t path = 0;
  NavigationSession s = followingWithPatience(5.0, &path);
  NavActions a;
  // FAILED (stale sensors) is waited out for the patience ...
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kFailed, 10.0, "scan stale").finished);
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kFailed, 14.0, "scan stale").finished);
  // ... and the clock restarts once the controller drives again.
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kTracking, 14.5, "").finished);
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kFailed, 15.0, "scan stale").finished);
  a = s.controllerStatus(path, TrackState::kFailed, 20.0, "scan stale");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kControllerFailed);

  a = s.start(2, Pose2D{2, 0, 0}, Pose2D{}, 1);
  a = s.planDone(a.plan_job, success(2.0));
  a = s.controllerStatus(a.path_id, TrackState::kBlocked, 1.0, "obstacle");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kBlocked);
  ASSERT_TRUE(a.publish_path);
  EXPECT_TRUE(a.publish_path->empty());
}

// The clock goes back during a FAILED wait (a bag played in a loop, a simulator reset): the wait
// starts again from the new time instead of lasting the jump longer.
TEST(NavigationSession, APatienceWaitRestartsWhenTheClockGoesBack)
{
  uint64_t path = 0;
  NavigationSession s = followingWithPatience(5.0, &path);
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kFailed, 100.0, "scan stale").finished);
  NavActions a = s.controllerStatus(path, TrackState::kFailed, 3.0, "scan stale");  // back 97 s
  EXPECT_FALSE(a.finished);
  EXPECT_NE(a.message.find("waiting up to"), std::string::npos) << a.message;
  EXPECT_FALSE(s.controllerStatus(path, TrackState::kFailed, 7.5, "scan stale").finished);
  a = s.controllerStatus(path, TrackState::kFailed, 8.0, "scan stale");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kControllerFailed);
}

TEST(NavigationSession, CancelStopsAndIgnoresTheQueryInFlight)
{
  NavigationSession s;
  NavActions a = s.start(1, Pose2D{2, 0, 0}, Pose2D{}, 1);
  const uint64_t job = a.plan_job;
  a = s.cancel(NavCode::kCanceled, "client");
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(*a.finished, NavCode::kCanceled);
  ASSERT_TRUE(a.publish_path);
  EXPECT_TRUE(a.publish_path->empty());
  EXPECT_FALSE(s.planDone(job, success(2.0)).publish_path);
  EXPECT_FALSE(s.cancel(NavCode::kCanceled, "again").finished);
}

TEST(NavigationSession, CodesHaveNames)
{
  EXPECT_STREQ(toString(NavCode::kNoSolution), "NO_SOLUTION");
  EXPECT_EQ(navCodeOf(PlanStatus::kGoalInvalid), NavCode::kGoalInvalid);
  EXPECT_EQ(navCodeOf(PlanStatus::kStartInvalid), NavCode::kStartInvalid);
  EXPECT_EQ(navCodeOf(PlanStatus::kNoSolution), NavCode::kNoSolution);
}

}  // namespace
}  // namespace explorer_planner

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
