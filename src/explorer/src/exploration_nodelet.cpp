// ROS interface of the exploration loop: frontiers in, move_base goals out, status and results.
#include <actionlib/client/simple_action_client.h>
#include <explorer_msgs/BlacklistGoal.h>
#include <explorer_msgs/ContactEvent.h>
#include <explorer_msgs/ControllerStatus.h>
#include <explorer_msgs/ExplorationStatus.h>
#include <explorer_msgs/FrontierArray.h>
#include <explorer_msgs/NavigationResult.h>
#include <explorer_msgs/PlannerStats.h>
#include <geometry_msgs/PointStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/Marker.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "explorer/escape.h"
#include "explorer/exploration_loop.h"
#include "explorer/exploration_report.h"
#include "explorer/node_params.h"
#include "explorer/polygon.h"
#include "explorer_core/inflation.h"
#include "explorer_core/map_io.h"
#include "explorer_core/robot_profile.h"
#include "explorer_ros/conversions.h"
#include "explorer_ros/tf_pose.h"

namespace explorer
{
namespace
{
using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
}  // namespace

class ExplorationNodelet : public nodelet::Nodelet
{
public:
  ~ExplorationNodelet() override
  {
    timer_.stop();
    status_timer_.stop();
    recovery_timer_.stop();
    checkpoint_timer_.stop();
    // Ctrl-C, SIGTERM or an unload before the exploration ended: what the robot mapped is kept.
    std::lock_guard<std::mutex> lock(mutex_);
    if (loop_ && started_at_ >= 0.0 && !finished_)
    {
      NODELET_WARN("explorer: shutting down before the exploration ended: writing the results as 'stopped'");
      writeResults("stopped");
    }
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    if (!loadParams(pnh))
      return;
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_);
    // The move_base client is made in the first timer callback, not here: its constructor waits
    // for a valid ROS time, and with use_sim_time that is the simulator's /clock. The manager loads
    // nodelets one at a time, so waiting here when the simulator is loaded after us would keep it
    // from ever loading (a start-up deadlock seen in about one launch in five).

    status_pub_ = pnh.advertise<explorer_msgs::ExplorationStatus>("status", 10);
    done_pub_ = pnh.advertise<explorer_msgs::ExplorationStatus>("done", 1, true);
    boundary_pub_ = pnh.advertise<visualization_msgs::Marker>("boundary", 1, true);
    // Escape moves go to the controller as recovery paths (it follows the latest path it got).
    escape_pub_ = nh.advertise<nav_msgs::Path>("escape_path", 1);
    controller_sub_ = nh.subscribe("controller/status", 10, &ExplorationNodelet::onControllerStatus, this);
    map_sub_ = nh.subscribe("map", 1, &ExplorationNodelet::onMap, this);
    frontier_sub_ = nh.subscribe("frontiers", 1, &ExplorationNodelet::onFrontiers, this);
    stats_sub_ = nh.subscribe("planner/stats", 10, &ExplorationNodelet::onPlannerStats, this);
    result_sub_ = nh.subscribe("planner/result", 10, &ExplorationNodelet::onNavigationResult, this);
    contacts_sub_ = nh.subscribe("contact_count", 10, &ExplorationNodelet::onContacts, this);
    clicked_sub_ = nh.subscribe("clicked_point", 10, &ExplorationNodelet::onClickedPoint, this);
    blacklist_client_ = nh.serviceClient<explorer_msgs::BlacklistGoal>("frontiers/blacklist");
    services_.push_back(pnh.advertiseService("start", &ExplorationNodelet::onStart, this));
    services_.push_back(pnh.advertiseService("stop", &ExplorationNodelet::onStop, this));
    services_.push_back(pnh.advertiseService("pause", &ExplorationNodelet::onPause, this));
    services_.push_back(pnh.advertiseService("resume", &ExplorationNodelet::onResume, this));
    services_.push_back(pnh.advertiseService("clear_boundary", &ExplorationNodelet::onClearBoundary, this));
    publishBoundary();

    timer_ = nh.createTimer(ros::Duration(1.0 / rate_), &ExplorationNodelet::onTimer, this);
    recovery_timer_ = nh.createTimer(ros::Duration(0.1), &ExplorationNodelet::onRecoveryTimer, this, false, false);
    status_timer_ = nh.createTimer(ros::Duration(1.0), &ExplorationNodelet::onStatusTimer, this);
    if (checkpoint_period_ > 0.0)
      checkpoint_timer_ = nh.createTimer(ros::Duration(checkpoint_period_), &ExplorationNodelet::onCheckpoint, this);
    NODELET_INFO("explorer: ready (results_dir '%s', max_time %.0f s, %s)", results_dir_.c_str(),
                 loop_params_.max_time, autostart_ ? "starting when the map and tf arrive" : "waiting for ~start");
  }

  bool loadParams(ros::NodeHandle& pnh)
  {
    LoopParams& p = loop_params_;
    auto get = [&](const char* key, auto& field) { pnh.param(key, field, field); };
    forEachParam(p, get);
    ExplorationNodeParams node;
    node.load(get);
    rate_ = node.rate;
    autostart_ = node.autostart;
    return_to_start_ = node.return_to_start;
    results_dir_ = node.results_dir;
    map_frame_ = node.map_frame;
    base_frame_ = node.base_frame;
    robot_radius_ = node.robot_radius;
    recovery_enabled_ = node.recovery;
    checkpoint_period_ = node.checkpoint_period;
    if (!(checkpoint_period_ >= 0.0))
    {
      NODELET_ERROR("explorer: refusing parameters: checkpoint_period %g must be >= 0 (0: off)", checkpoint_period_);
      return false;
    }
    std::vector<double> flat;
    if (pnh.getParam("boundary", flat))
    {
      if (flat.size() % 2 != 0 || (flat.size() > 0 && flat.size() < 6))
      {
        NODELET_ERROR("explorer: boundary has %zu numbers; expected x1, y1, x2, y2, ... (at least 3 points)",
                      flat.size());
        return false;
      }
      for (std::size_t i = 0; i + 1 < flat.size(); i += 2)
        boundary_.push_back(Point2{flat[i], flat[i + 1]});
    }
    std::string why;
    if (!p.validate(&why) || !(rate_ > 0.0))
    {
      NODELET_ERROR("explorer: refusing parameters: %s", why.empty() ? "rate must be > 0" : why.c_str());
      return false;
    }
    loop_ = std::make_unique<ExplorationLoop>(p);
    if (!node.resume_dir.empty() && !resume(node.resume_dir))
      return false;
    running_ = autostart_;
    return true;
  }

  /**
   * Continues the report in `dir` (an earlier run's results: a checkpoint, or the files of a run
   * that was stopped). When the results go to the same folder, its files are first copied into
   * `before_resume_<n>/` there, so that nothing of the earlier run is lost whatever this one
   * writes. False, naming the file and the line, when the report cannot be read: the explorer
   * does not start and writes nothing.
   */
  bool resume(const std::string& dir)
  {
    std::string error;
    if (!report_.resume(dir, error))
    {
      NODELET_ERROR("explorer: cannot resume from '%s': %s; not starting (nothing is written)", dir.c_str(),
                    error.c_str());
      resetReport();
      return false;
    }
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!results_dir_.empty() && fs::equivalent(dir, results_dir_, ec))
    {
      fs::path backup;
      for (int n = 1; backup.empty() || fs::exists(backup, ec); ++n)
        backup = fs::path(dir) / ("before_resume_" + std::to_string(n));
      std::error_code failed;
      if (fs::create_directory(backup, failed))
        for (const auto& entry : fs::directory_iterator(dir, failed))
        {
          if (entry.is_regular_file(ec) && !fs::copy_file(entry.path(), backup / entry.path().filename(), ec))
            failed = ec;
          if (failed)
            break;
        }
      if (failed)
      {
        NODELET_ERROR("explorer: cannot keep a copy of '%s' in '%s' (%s); not starting, so nothing in it is "
                      "overwritten",
                      dir.c_str(), backup.c_str(), failed.message().c_str());
        resetReport();
        return false;
      }
      NODELET_INFO("explorer: the files of the run resumed are kept in %s", backup.c_str());
    }
    resumed_start_ = report_.path().empty() ? std::optional<explorer_core::Pose2D>() : report_.path().front().pose;
    NODELET_INFO("explorer: resuming the report of '%s': %.1f s, %.1f m travelled, %zu coverage samples; max_time "
                 "counts from now",
                 dir.c_str(), report_.timeOffset(), report_.distance(), report_.coverage().size());
    return true;
  }

  // --- inputs -------------------------------------------------------------------------------

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string error;
    explorer_core::OccupancyGrid grid;
    if (!explorer_ros::fromRos(*msg, grid, error))
    {
      NODELET_WARN_THROTTLE(5.0, "explorer: ignoring map: %s", error.c_str());
      return;
    }
    map_ = std::move(grid);
    have_map_ = true;
    coverage_ = measureCoverage(map_, thresholds_);
    if (started_at_ >= 0.0 && !finished_)
      report_.addCoverage(now() - started_at_, coverage_.known_free_m2, coverage_.known_m2);
  }

  void onFrontiers(const explorer_msgs::FrontierArray::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<FrontierGoal> goals;
    blacklisted_frontiers_ = 0;
    unreachable_frontiers_ = 0;
    all_frontiers_.clear();
    for (const auto& f : msg->frontiers)
    {
      const explorer_core::Pose2D vp = explorer_ros::fromRos(f.viewpoint);
      if (!explorer_core::isFinite(vp) || !insidePolygon(boundary_, vp.x, vp.y))
        continue;
      all_frontiers_.push_back(vp);
      // The gain is counted in cells of the map the frontier node saw; ours has the same resolution.
      // (The frontier node computes the gain of reachable frontiers only: an unreachable one's is
      // unknown, not zero.)
      const double gain_area = have_map_ && f.reachable
                                   ? f.information_gain * map_.geometry.resolution * map_.geometry.resolution
                                   : -1.0;
      const bool worth_it = !(loop_params_.min_frontier_gain > 0.0 && gain_area >= 0.0 &&
                              gain_area < loop_params_.min_frontier_gain);
      // A blacklisted frontier counts as such whether reachable from here or not (it was a goal,
      // so it was reachable once): the run ends as all_blacklisted, never complete, while it stays.
      if (f.blacklisted && worth_it)
        ++blacklisted_frontiers_;
      else if (!f.reachable && worth_it)
        ++unreachable_frontiers_;
      if (!f.reachable || f.blacklisted)
        continue;
      goals.push_back(FrontierGoal{vp, f.cost, gain_area, f.path_distance});
    }
    frontiers_ = std::move(goals);
    frontiers_count_ = static_cast<unsigned>(frontiers_->size());
    // 0 is what a publisher that does not fill the field sends (an older frontier node, a bag).
    reachable_area_ = std::isfinite(msg->reachable_area) && msg->reachable_area > 0.0 ? msg->reachable_area : -1.0;
  }

  void onPlannerStats(const explorer_msgs::PlannerStats::ConstPtr&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++plans_;
  }

  /// The planner's typed outcome of a goal, keyed by the goal's stamp: only the current goal's counts.
  void onNavigationResult(const explorer_msgs::NavigationResult::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!goal_active_ || msg->goal_stamp != goal_.header.stamp)
      return;
    result_ = *msg;
    if (msg->code != explorer_msgs::NavigationResult::SUCCEEDED)
      NODELET_WARN("explorer: goal (%.2f, %.2f) ended: code %u: %s", goal_.pose.position.x, goal_.pose.position.y,
                   msg->code, msg->message.c_str());
  }

  void onContacts(const std_msgs::UInt32::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    collisions_ = msg->data;
  }

  void onClickedPoint(const geometry_msgs::PointStamped::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_)
    {
      NODELET_WARN("explorer: clicked point in frame '%s' ignored; the boundary is drawn in '%s'",
                   msg->header.frame_id.c_str(), map_frame_.c_str());
      return;
    }
    boundary_.push_back(Point2{msg->point.x, msg->point.y});
    NODELET_INFO("explorer: boundary point %zu at (%.2f, %.2f)%s", boundary_.size(), msg->point.x, msg->point.y,
                 boundary_.size() >= 3 ? ": exploration is bounded" : "");
    publishBoundary();
  }

  // --- services -----------------------------------------------------------------------------

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || loop_->state() == LoopState::kStopped)
    {
      // A new exploration: a new report, and the frontier node forgets the old one's blacklist.
      loop_->restart();
      finished_ = false;
      started_at_ = -1.0;
      resetReport();
      resumed_start_.reset();
      plans_ = 0;
      reachable_area_ = -1.0;  // the old floor's, until the frontier node speaks of the new map
      if (!clearFrontierBlacklist())
        NODELET_WARN("explorer: the frontier blacklist service did not clear its blacklist for the new exploration");
    }
    running_ = true;
    res.success = true;
    res.message = "exploring";
    return true;
  }

  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    loop_->stop();
    if (move_base_)
      move_base_->cancelAllGoals();
    res.success = true;
    res.message = "stopped";
    return true;
  }

  bool onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    override_paused_ = false;  // the user's pause: only ~resume ends it
    res.success = pauseLocked();
    res.message = res.success ? "paused" : std::string("cannot pause in state ") + toString(loop_->state());
    return true;
  }

  /// Pauses the loop and stops the robot: the goal is cancelled, an escape move ended. True when
  /// the loop is paused. Caller holds mutex_.
  bool pauseLocked()
  {
    loop_->pause();
    if (move_base_)
      move_base_->cancelAllGoals();
    goal_active_ = false;
    escape_pending_ = false;
    if (recovery_)
      endRecovery(true);
    return loop_->state() == LoopState::kPaused;
  }

  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    override_paused_ = false;
    loop_->resume();
    res.success = loop_->state() != LoopState::kPaused;
    res.message = res.success ? "resumed" : "not paused";
    return true;
  }

  bool onClearBoundary(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    boundary_.clear();
    publishBoundary();
    res.success = true;
    res.message = "boundary cleared: exploring without bounds";
    return true;
  }

  // --- the loop -----------------------------------------------------------------------------

  double now() const { return ros::Time::now().toSec(); }

  /// A new report; the escape moves recorded for the old one's trail go with it.
  void resetReport()
  {
    report_ = ExplorationReport();
    escape_spans_.clear();
    escape_end_.reset();
  }

  /// The current goal's status: from the planner's typed result for this very goal (matched by
  /// its stamp), never from text, never from an earlier goal's.
  GoalStatus goalStatus(double now)
  {
    if (!goal_active_)
      return GoalStatus::kNone;
    if (result_)
    {
      switch (result_->code)
      {
        case explorer_msgs::NavigationResult::SUCCEEDED:
          return GoalStatus::kSucceeded;
        case explorer_msgs::NavigationResult::GOAL_INVALID:
        case explorer_msgs::NavigationResult::START_INVALID:
        case explorer_msgs::NavigationResult::NO_SOLUTION:
        case explorer_msgs::NavigationResult::NO_MAP:
          return GoalStatus::kPlanFailed;
        default:  // blocked, controller failed, preempted or cancelled by someone else
          return GoalStatus::kBlocked;
      }
    }
    const auto state = move_base_->getState();
    if (!state.isDone())
    {
      done_without_result_since_ = -1.0;
      return GoalStatus::kActive;
    }
    // The action ended but its typed result has not arrived (or was lost): give it a moment.
    constexpr double kResultWait = 2.0;  // [s]
    if (done_without_result_since_ < 0.0)
      done_without_result_since_ = now;
    if (now - done_without_result_since_ < kResultWait)
      return GoalStatus::kActive;
    NODELET_WARN("explorer: goal ended (%s: %s) without a typed result from the planner", state.toString().c_str(),
                 state.getText().c_str());
    return state == actionlib::SimpleClientGoalState::SUCCEEDED ? GoalStatus::kSucceeded : GoalStatus::kBlocked;
  }

  void onTimer(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_ || finished_)
      return;
    LoopInputs in;
    in.now = now();
    in.map_ready = have_map_;
    explorer_core::Pose2D pose;
    std::string error;
    if (explorer_ros::lookupPose2D(tf_, map_frame_, base_frame_, ros::Time(0), pose, error))
    {
      in.pose = pose;
      if (started_at_ >= 0.0)
        report_.addPose(in.now - started_at_, pose);
      if (escape_end_ && !recovery_ && std::hypot(pose.x - escape_end_->x, pose.y - escape_end_->y) > kTrailJoin)
      {
        if (!escape_spans_.empty())
          escape_spans_.back().second = in.now - started_at_;
        escape_end_.reset();
      }
    }
    else
      NODELET_WARN_THROTTLE(5.0, "explorer: %s", error.c_str());
    if (!move_base_)
      move_base_ = std::make_unique<MoveBaseClient>(getNodeHandle(), "move_base", false);
    if (!move_base_->isServerConnected())
    {
      NODELET_WARN_THROTTLE(10.0, "explorer: waiting for the move_base action server (the planner)");
      return;
    }
    if (started_at_ < 0.0 && in.map_ready && in.pose)
    {
      started_at_ = in.now;
      start_pose_ = resumed_start_ ? *resumed_start_ : *in.pose;  // a resumed run returns to the first start
      NODELET_INFO("explorer: exploration started at (%.2f, %.2f)", pose.x, pose.y);
    }
    in.frontiers = frontiers_;
    in.blacklisted_frontiers = blacklisted_frontiers_;
    in.unreachable_frontiers = unreachable_frontiers_;
    in.all_frontiers = all_frontiers_;
    in.goal_status = goalStatus(in.now);
    in.known_area = coverage_.known_m2;
    in.reachable_area = reachable_area_;

    if (returning_)
    {
      if (in.goal_status != GoalStatus::kActive)
      {
        NODELET_INFO("explorer: return to start %s", in.goal_status == GoalStatus::kSucceeded ? "done" : "failed");
        returning_ = false;
        complete();
      }
      return;
    }

    if (recovery_ && loop_->timeUp(in.now))
    {
      // max_time is kept to the loop's step, not to the end of an escape move (15 s or more).
      NODELET_WARN("explorer: max_time reached during a recovery: stopping it");
      endRecovery(true);
      escape_pending_ = false;
    }
    if (recovery_)
      return;  // the controller drives the escape path; the loop resumes when it is done
    if (escape_pending_ && loop_->timeUp(in.now))
      escape_pending_ = false;
    if (escape_pending_)
    {
      constexpr double kCancelSettle = 1.0;  // [s]
      if (in.now - escape_pending_at_ < kCancelSettle)
        return;
      escape_pending_ = false;
      if (in.pose && startRecovery(*in.pose, escape_retrace_back_))
        return;
    }
    if (recovery_enabled_ && in.pose && !recovery_done_for_goal_ && !loop_->timeUp(in.now) &&
        needsRecovery(in.goal_status, *in.pose))
    {
      recovery_done_for_goal_ = true;
      if (startRecovery(*in.pose))
        return;
    }

    const LoopState before = loop_->state();
    const LoopCommand cmd = loop_->step(in);
    if (cmd.escape_for_unreachable && cmd.cut_off)
      NODELET_WARN("explorer: %zu frontiers left, none reachable from (%.2f, %.2f), where the robot can reach %.1f m2 "
                   "of the %.1f m2 it could before: cut off from where it came; %.0f m back the way it came, then a "
                   "fresh look",
                   in.unreachable_frontiers, pose.x, pose.y, in.reachable_area, loop_->maxReachableArea(),
                   cmd.escape_back);
    else if (cmd.escape_for_unreachable)
      NODELET_WARN("explorer: %zu frontiers left, none reachable from (%.2f, %.2f): an escape move, then a fresh look",
                   in.unreachable_frontiers, pose.x, pose.y);
    else if (cmd.kept_goal && loop_->goal())
      NODELET_INFO("explorer: the goal's frontier is out of the frontier node's reach from (%.2f, %.2f), and %zu "
                   "frontiers left are unreachable: driving on to (%.2f, %.2f), the planner's path", pose.x, pose.y,
                   in.unreachable_frontiers, loop_->goal()->x, loop_->goal()->y);
    else if (cmd.escape)
      NODELET_WARN("explorer: stalled (no new area and no approach for %.0f s, stall %u): giving up the goal",
                   loop_params_.stall_timeout, loop_->stalls());
    apply(cmd);
    if (cmd.escape && !cmd.finished && recovery_enabled_)
    {
      escape_retrace_back_ = cmd.escape_for_unreachable ? cmd.escape_back : 0.0;
      // After the planner has stopped the cancelled goal (its empty path must not arrive after
      // the escape path and cancel it).
      escape_pending_ = true;
      escape_pending_at_ = in.now;
    }
    if (!loop_->goal())
      goal_active_ = false;
    if (loop_->state() != before)
      NODELET_INFO("explorer: %s -> %s", toString(before), toString(loop_->state()));
    if (cmd.finished)
    {
      NODELET_INFO("explorer: finished: %s (%u goals, %u failures); frontiers left: %zu exhausted (seen from their "
                   "viewpoint), %zu showing less than %.2f m2, %zu unreachable, %zu blacklisted",
                   toString(loop_->outcome()), loop_->goalsSent(), loop_->failures(), loop_->exhaustedFrontiers(),
                   loop_->unproductiveFrontiers(), loop_params_.min_frontier_gain, in.unreachable_frontiers,
                   in.blacklisted_frontiers);
      if (loop_->outcome() == Outcome::kNoFrontiers && in.known_area >= 0.0 &&
          in.known_area < ExplorationLoop::kEmptyMapArea)
        NODELET_ERROR("explorer: the map still knows only %.2f m2 around the robot at (%.2f, %.2f): no scan has "
                      "shown anything (is the robot inside an obstacle, or are the scans all below range_min? "
                      "the mapper warns about unusable scans)",
                      in.known_area, in.pose ? in.pose->x : NAN, in.pose ? in.pose->y : NAN);
      if (return_to_start_ && loop_->state() == LoopState::kComplete)
      {
        sendGoal(start_pose_, "exploration complete: back to the start");
        returning_ = true;
        return;
      }
      complete();
    }
  }

  /// Asks the frontier node to forget every blacklist entry; false when it did not.
  bool clearFrontierBlacklist()
  {
    explorer_msgs::BlacklistGoal srv;
    srv.request.radius = 0.0;  // everything
    srv.request.clear = true;
    return blacklist_client_.call(srv) && srv.response.success;
  }

  void apply(const LoopCommand& cmd)
  {
    for (const auto& b : cmd.blacklist)
    {
      explorer_msgs::BlacklistGoal srv;
      srv.request.position.x = b.x;
      srv.request.position.y = b.y;
      srv.request.radius = loop_params_.blacklist_radius;
      srv.request.duration = loop_params_.blacklist_duration;
      NODELET_WARN("explorer: giving up on goal (%.2f, %.2f): %s; blacklisted for %.0f s", b.x, b.y,
                   toString(loop_->lastFailure()),
                   loop_params_.blacklist_duration);
      if (!blacklist_client_.call(srv) || !srv.response.success)
        NODELET_WARN_THROTTLE(10.0, "explorer: the frontier blacklist service did not accept (%.2f, %.2f)", b.x, b.y);
    }
    if (cmd.clear_blacklist_near)
    {
      explorer_msgs::BlacklistGoal srv;
      srv.request.position.x = cmd.clear_blacklist_near->x;
      srv.request.position.y = cmd.clear_blacklist_near->y;
      srv.request.radius = loop_params_.blacklist_radius;
      srv.request.clear = true;
      blacklist_client_.call(srv);
    }
    if (cmd.clear_blacklist_all)
    {
      NODELET_WARN("explorer: only blacklisted frontiers are left: trying them again");
      if (!clearFrontierBlacklist())
        NODELET_WARN("explorer: the frontier blacklist service did not clear its blacklist");
    }
    if (cmd.send_goal)
      sendGoal(*cmd.send_goal, cmd.why);
    else if (cmd.cancel_goal && goal_active_)
    {
      move_base_->cancelGoal();
      goal_active_ = false;
    }
  }

  /// `why`: what the goal replaces, for the log (empty: nothing to say).
  void sendGoal(const explorer_core::Pose2D& goal, const std::string& why)
  {
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = map_frame_;
    // The stamp names the goal: the planner's typed result carries it back. Strictly increasing,
    // so that no result of an earlier goal can be taken for this one's.
    ros::Time stamp = ros::Time::now();
    if (stamp <= goal_.header.stamp)
      stamp = goal_.header.stamp + ros::Duration(0, 1);
    g.target_pose.header.stamp = stamp;
    g.target_pose.pose = explorer_ros::toRos(goal);
    move_base_->sendGoal(g);
    goal_active_ = true;
    result_.reset();
    done_without_result_since_ = -1.0;
    recovery_done_for_goal_ = false;
    goal_ = g.target_pose;
    // The frontier it was chosen for, so that a log says why (a goal that is no frontier's viewpoint,
    // such as the return to the start, has none).
    const FrontierGoal* chosen = nullptr;
    if (frontiers_)
      for (const auto& f : *frontiers_)
        if (std::hypot(f.viewpoint.x - goal.x, f.viewpoint.y - goal.y) < 1e-6)
          chosen = &f;
    const std::string after = why.empty() ? std::string() : " (" + why + ")";
    if (chosen)
      NODELET_INFO("explorer: goal (%.2f, %.2f, %.2f rad): gain %.2f m2, path %.2f m, cost %.2f%s", goal.x, goal.y,
                   goal.yaw, chosen->gain_area, chosen->path_distance, chosen->cost, after.c_str());
    else
      NODELET_INFO("explorer: goal (%.2f, %.2f, %.2f rad)%s", goal.x, goal.y, goal.yaw, after.c_str());
  }

  void complete()
  {
    finished_ = true;
    if (goal_active_ && move_base_)
      move_base_->cancelAllGoals();
    goal_active_ = false;
    writeResults();
    explorer_msgs::ExplorationStatus s = status();
    done_pub_.publish(s);
    NODELET_INFO("explorer: done: %s, %.1f m2 known, %.1f m travelled in %.1f s", s.outcome.c_str(), s.known_area,
                 s.distance_travelled, s.elapsed_time);
  }

  /// While exploring: the map and the report so far (outcome "running"), each file written through
  /// a temporary file and a rename, so a crash or a SIGKILL loses at most one period.
  void onCheckpoint(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (started_at_ >= 0.0 && !finished_)
      writeResults("running");
  }

  /// `outcome` overrides the loop's (a checkpoint, a shutdown).
  void writeResults(const std::string& outcome = std::string())
  {
    if (results_dir_.empty())
      return;
    std::error_code fs_error;
    std::filesystem::create_directories(results_dir_, fs_error);
    if (fs_error || !std::filesystem::is_directory(results_dir_, fs_error))
    {
      NODELET_ERROR("explorer: cannot create results_dir '%s' (%s); no results written", results_dir_.c_str(),
                    fs_error ? fs_error.message().c_str() : "not a directory");
      return;
    }
    std::string error;
    if (have_map_ && !explorer_core::saveMap(map_, results_dir_ + "/map", thresholds_, error))
      NODELET_ERROR("explorer: %s", error.c_str());
    if (have_map_)
      report_.addCoverage(now() - started_at_, coverage_.known_free_m2, coverage_.known_m2);
    ExplorationReport::Summary s;
    s.outcome = outcome.empty() ? toString(loop_->outcome()) : outcome;
    s.sim_time_s = started_at_ >= 0.0 ? now() - started_at_ : 0.0;
    s.collisions = collisions_;
    s.goals = loop_->goalsSent();
    s.replans = plans_ > loop_->goalsSent() ? plans_ - loop_->goalsSent() : 0;
    s.planning_failures = loop_->failures();
    if (!report_.writeCoverageCsv(results_dir_ + "/coverage.csv", error) ||
        !report_.writePathCsv(results_dir_ + "/path.csv", error) ||
        !report_.writeSummaryYaml(results_dir_ + "/summary.yaml", s, error))
      NODELET_ERROR("explorer: %s", error.c_str());
    else if (outcome == "running")
      NODELET_DEBUG("explorer: checkpoint written to %s", results_dir_.c_str());
    else
      NODELET_INFO("explorer: results written to %s", results_dir_.c_str());
  }

  explorer_msgs::ExplorationStatus status() const
  {
    explorer_msgs::ExplorationStatus s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = map_frame_;
    s.state = static_cast<uint8_t>(recovery_ ? LoopState::kRecovering : loop_->state());
    s.outcome = toString(loop_->outcome());
    s.goal = goal_;
    s.frontiers_left = frontiers_count_;
    s.known_area = coverage_.known_m2;
    s.known_free_area = coverage_.known_free_m2;
    s.distance_travelled = report_.distance();
    s.elapsed_time = report_.timeOffset() + (started_at_ >= 0.0 ? now() - started_at_ : 0.0);
    s.replans = plans_ > loop_->goalsSent() ? plans_ - loop_->goalsSent() : 0;
    s.failures = loop_->failures();
    return s;
  }

  void onStatusTimer(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto s = status();
    status_pub_.publish(s);
    if (started_at_ >= 0.0 && !finished_)
      NODELET_INFO_THROTTLE(10.0, "explorer: %s, %.1f m2 known, %u frontiers, %.1f m travelled, %.0f s",
                            toString(loop_->state()), s.known_area, s.frontiers_left, s.distance_travelled,
                            s.elapsed_time);
  }

  // --- recovery: out of a tight spot ---------------------------------------------------------

  /// A goal that ended with the robot stopped against an obstacle (controller blocked, or a start
  /// the planner refuses), or the second goal in a row that the planner found no path to from the
  /// same spot (the robot is wedged where no Dubins path leaves, e.g. between a desk and a wall),
  /// first gets a short escape move, then the loop takes the failure.
  bool needsRecovery(GoalStatus status, const explorer_core::Pose2D& pose)
  {
    if (status == GoalStatus::kSucceeded || status == GoalStatus::kBlocked)
      no_solution_streak_ = 0;
    if (status == GoalStatus::kBlocked)
      return true;
    if (status != GoalStatus::kPlanFailed || !goal_active_ || !result_)
      return false;
    if (result_->code == explorer_msgs::NavigationResult::START_INVALID)
      return true;
    if (result_->code != explorer_msgs::NavigationResult::NO_SOLUTION)
      return false;
    constexpr double kSameSpot = 0.3;  // [m]
    const bool same_spot = no_solution_streak_ > 0 &&
                           std::hypot(pose.x - no_solution_at_.x, pose.y - no_solution_at_.y) <= kSameSpot;
    no_solution_streak_ = same_spot ? no_solution_streak_ + 1 : 1;
    no_solution_at_ = pose;
    return no_solution_streak_ >= 2;
  }

  /// `retrace_back` > 0 [m]: the way the robot came first, to a pose at least this far back along
  /// it, before a straight move (for frontiers that are all unreachable from where it stands).
  bool startRecovery(const explorer_core::Pose2D& pose, double retrace_back = 0.0)
  {
    const bool retrace_first = retrace_back > 0.0;
    if (!have_map_)
      return false;
    const cv::Mat field = explorer_core::distanceField(explorer_core::obstacleMask(map_, thresholds_),
                                                       map_.geometry.resolution);
    std::vector<explorer_core::Pose2D> path;
    // A short straight move first; when none gains clearance (a pocket), a longer one.
    auto straight = [&] {
      auto move = planEscape(field, map_.geometry, pose, robot_radius_, 0.3);
      if (!move)
        move = planEscape(field, map_.geometry, pose, robot_radius_, 0.6);
      if (!move)
        return false;
      NODELET_WARN("explorer: recovering at (%.2f, %.2f): %.2f m towards %.2f rad (+%.2f m clearance)", pose.x,
                   pose.y, move->distance, move->direction, move->clearance_gain);
      path = escapePath(pose, *move);
      return true;
    };
    // The way the robot came in, driven back (its recorded poses of the last few metres).
    auto retrace = [&] {
      // The trail's last 25 m (poses 0.05 m apart): the longest way back a cut-off robot asks
      // for is 16 m (LoopParams::cut_off_retries).
      constexpr std::size_t kRecent = 500;
      constexpr double kRetraceClearance = 0.10;  // [m] beyond robot_radius: the planner's usual margin
      // [m] of the way back at most. Nothing reachable: the robot may stand with room in a pocket
      // whose neck the map has narrowed since it drove in (yujin_rnd_hokuyo): a metre back, or
      // more while it stays cut off, is where it came from.
      const double max_back = std::max(1.2, retrace_back + 0.2);
      const auto trail = wayItCame(report_.path(), escape_spans_, pose, kRecent, kTrailJoin);
      path = retracePath(trail, field, map_.geometry, pose, robot_radius_ + kRetraceClearance, max_back, kTrailJoin,
                         0.03, retrace_back);
      if (path.empty())
        return false;
      NODELET_WARN("explorer: recovering at (%.2f, %.2f): back the way it came, %zu poses to (%.2f, %.2f)", pose.x,
                   pose.y, path.size(), path.back().x, path.back().y);
      return true;
    };
    // Nothing reachable from here, although the robot got here: where it came from is where the
    // frontiers were reachable. Otherwise a straight move is shorter, and the way back is for a
    // funnel that narrows both ways.
    const bool moved = retrace_first ? (retrace() || straight()) : (straight() || retrace());
    if (!moved)
    {
      NODELET_WARN("explorer: stuck at (%.2f, %.2f): neither an escape move nor the way it came gains clearance",
                   pose.x, pose.y);
      return false;
    }
    // The move goes out as a path to the controller, the robot's one source of cmd_vel: its
    // collision check applies, and nothing else commands the robot meanwhile.
    escape_stamp_ = ros::Time::now() + ros::Duration(0, 1);
    escape_pub_.publish(explorer_ros::toRos(path, map_frame_, escape_stamp_));
    recovery_started_at_ = now();
    // 15 s for a move of a metre or so; a longer way back gets 10 s more per metre (0.1 m/s).
    double length = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
      length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    recovery_timeout_ = 15.0 + 10.0 * std::max(0.0, length - 1.0);
    recovery_ = true;
    // The move's poses, and the robot's while it stays where the move ends, are no way it came
    // (report times, as the trail's samples); the interval closes once it has left that place.
    constexpr std::size_t kSpansKept = 64;
    if (escape_spans_.size() >= kSpansKept)
      escape_spans_.erase(escape_spans_.begin());
    if (!escape_spans_.empty() && std::isinf(escape_spans_.back().second))
      escape_spans_.back().second = recovery_started_at_ - started_at_;
    escape_spans_.emplace_back(recovery_started_at_ - started_at_, std::numeric_limits<double>::infinity());
    escape_end_.reset();
    recovery_timer_.start();
    return true;
  }

  /// The controller's word on the escape path (a status names the path it is about).
  /// Also: the controller yields to another cmd_vel publisher (teleop) with OVERRIDDEN. The loop
  /// then pauses rather than fights (no goal, no failure, no stall counted) and resumes, with a
  /// fresh selection from wherever the robot was driven to, at the first other state.
  void onControllerStatus(const explorer_msgs::ControllerStatus::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->state == explorer_msgs::ControllerStatus::OVERRIDDEN)
    {
      if (!override_paused_ && running_ && !finished_ && !returning_ && loop_->state() != LoopState::kPaused &&
          pauseLocked())
      {
        override_paused_ = true;
        NODELET_WARN("explorer: pausing while another node drives the robot (controller: %s); resuming once it "
                     "is done",
                     msg->message.c_str());
      }
      return;
    }
    if (override_paused_)
    {
      override_paused_ = false;
      if (loop_->state() == LoopState::kPaused)
      {
        loop_->resume();
        NODELET_INFO("explorer: the other driver is done: resuming the exploration from where it left the robot");
      }
    }
    if (!recovery_ || msg->path_stamp != escape_stamp_)
      return;
    switch (msg->state)
    {
      case explorer_msgs::ControllerStatus::REACHED:
        NODELET_INFO("explorer: recovery done");
        endRecovery(false);
        break;
      case explorer_msgs::ControllerStatus::BLOCKED:
      case explorer_msgs::ControllerStatus::FAILED:
        NODELET_WARN("explorer: recovery ended early: controller %s: %s",
                     msg->state == explorer_msgs::ControllerStatus::BLOCKED ? "blocked" : "failed",
                     msg->message.c_str());
        endRecovery(true);
        break;
      default:
        break;
    }
  }

  void onRecoveryTimer(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (recovery_ && now() - recovery_started_at_ > recovery_timeout_)
    {
      NODELET_WARN("explorer: recovery ended early: not done after %.0f s", recovery_timeout_);
      endRecovery(true);
    }
  }

  /// With `stop`, the controller gets an empty path (it stops); after REACHED it has stopped.
  void endRecovery(bool stop)
  {
    if (stop)
      escape_pub_.publish(explorer_ros::toRos(std::vector<explorer_core::Pose2D>{}, map_frame_,
                                              ros::Time::now() + ros::Duration(0, 2)));
    recovery_timer_.stop();
    recovery_ = false;
    ++recoveries_;
    escape_end_.reset();
    explorer_core::Pose2D end;
    std::string error;
    if (explorer_ros::lookupPose2D(tf_, map_frame_, base_frame_, ros::Time(0), end, error))
      escape_end_ = end;
    else if (!escape_spans_.empty())
      escape_spans_.back().second = now() - started_at_;
  }

  void publishBoundary()
  {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.ns = "exploration_boundary";
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = boundary_.size() >= 3 ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    m.scale.x = 0.05;
    m.color.r = 1.0;
    m.color.g = 0.6;
    m.color.a = 1.0;
    m.pose.orientation.w = 1.0;
    for (std::size_t i = 0; i <= boundary_.size() && boundary_.size() >= 3; ++i)
    {
      geometry_msgs::Point p;
      p.x = boundary_[i % boundary_.size()].x;
      p.y = boundary_[i % boundary_.size()].y;
      m.points.push_back(p);
    }
    boundary_pub_.publish(m);
  }

  std::mutex mutex_;
  LoopParams loop_params_;
  std::unique_ptr<ExplorationLoop> loop_;
  ExplorationReport report_;
  explorer_core::OccupancyThresholds thresholds_;
  explorer_core::OccupancyGrid map_;
  bool have_map_{false};
  CoverageSample coverage_;  ///< of map_, measured once per map
  std::optional<std::vector<FrontierGoal>> frontiers_;
  unsigned frontiers_count_{0};
  std::size_t blacklisted_frontiers_{0};
  std::size_t unreachable_frontiers_{0};
  std::vector<explorer_core::Pose2D> all_frontiers_;  ///< every viewpoint of the last FrontierArray
  std::vector<Point2> boundary_;
  unsigned plans_{0};
  unsigned collisions_{0};
  double rate_{2.0};
  bool autostart_{true};
  bool running_{false};
  bool finished_{false};
  bool return_to_start_{false};
  bool returning_{false};
  bool goal_active_{false};
  std::optional<explorer_msgs::NavigationResult> result_;  ///< the planner's result for goal_, once it came
  double done_without_result_since_{-1.0};
  double started_at_{-1.0};
  explorer_core::Pose2D start_pose_;
  std::optional<explorer_core::Pose2D> resumed_start_;  ///< the first start of a resumed run
  geometry_msgs::PoseStamped goal_;
  std::string results_dir_, map_frame_, base_frame_;

  tf2_ros::Buffer tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<MoveBaseClient> move_base_;
  ros::Publisher status_pub_, done_pub_, boundary_pub_;
  ros::Subscriber map_sub_, frontier_sub_, stats_sub_, result_sub_, contacts_sub_, clicked_sub_;
  ros::ServiceClient blacklist_client_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer timer_, status_timer_, recovery_timer_, checkpoint_timer_;
  double checkpoint_period_{30.0};  ///< [s] of sim time between checkpoints; 0: none
  ros::Publisher escape_pub_;
  ros::Subscriber controller_sub_;
  ros::Time escape_stamp_;  ///< stamp of the escape path being driven
  bool escape_pending_{false};  ///< a stall asked for an escape move, started once the goal is cancelled
  double escape_pending_at_{0.0};
  double robot_radius_{explorer_core::defaultRobotProfile().robot_radius};
  bool recovery_enabled_{true};
  bool recovery_{false};
  bool recovery_done_for_goal_{false};
  bool override_paused_{false};  ///< paused because the controller yields to another cmd_vel publisher
  unsigned no_solution_streak_{0};       ///< goals in a row without a path from about the same spot
  explorer_core::Pose2D no_solution_at_;  ///< where the last of them failed
  unsigned recoveries_{0};
  double recovery_started_at_{0.0};
  /// Report-time intervals of the escape moves driven: wayItCame leaves their poses out.
  std::vector<std::pair<double, double>> escape_spans_;
  std::optional<explorer_core::Pose2D> escape_end_;  ///< where the last move ended, until the robot leaves it
  static constexpr double kTrailJoin = 0.3;  ///< [m] the robot's trail must pass this close to it
  /// [m] > 0: the pending escape is for unreachable frontiers, and goes at least this far back
  /// the way the robot came
  double escape_retrace_back_{0.0};
  double recovery_timeout_{15.0};  ///< [s] for the escape move being driven
  double reachable_area_{-1.0};  ///< [m^2] of the last frontiers message (FrontierArray::reachable_area)
};

}  // namespace explorer

PLUGINLIB_EXPORT_CLASS(explorer::ExplorationNodelet, nodelet::Nodelet)
