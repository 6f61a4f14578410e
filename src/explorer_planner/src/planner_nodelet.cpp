// PlannerNodelet: the ROS interface of DubinsPlanner. All algorithms live in the core.
//
// Subscribes  map (nav_msgs/OccupancyGrid), move_base_simple/goal (geometry_msgs/PoseStamped),
//             controller/status (explorer_msgs/ControllerStatus), tf map_frame -> base_frame
// Publishes   ~path (nav_msgs/Path, latched; the controller's input), ~tree (MarkerArray),
//             ~stats (explorer_msgs/PlannerStats), ~result (explorer_msgs/NavigationResult: the typed
//             outcome of each goal, keyed by the goal's stamp)
// Services    ~plan (explorer_msgs/PlanPath): a query only, nothing is driven
// Action      move_base (move_base_msgs/MoveBaseAction): plan, publish ~path, replan when the map
//             blocks the path, succeed on the controller's REACHED, abort with a typed text otherwise.
//             A new goal replaces the current one without stopping the robot; queries are planned
//             on a worker thread (NavigationSession holds the state machine). The last goal
//             received is the current one, whatever its stamp (see onActionGoal).
#include <actionlib/server/action_server.h>
#include <boost/make_shared.hpp>
#include <explorer_msgs/ControllerStatus.h>
#include <explorer_msgs/NavigationResult.h>
#include <explorer_msgs/PlanPath.h>
#include <explorer_msgs/PlannerStats.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "explorer_planner/dubins_planner.h"
#include "explorer_planner/navigation_session.h"
#include "explorer_planner/node_params.h"
#include "explorer_ros/conversions.h"
#include "explorer_ros/tf_pose.h"

namespace explorer_planner
{
namespace
{
constexpr char kMapTopic[] = "map";
constexpr char kSimpleGoalTopic[] = "move_base_simple/goal";
constexpr char kControllerStatusTopic[] = "controller/status";
constexpr char kActionName[] = "move_base";
constexpr int kQueue = 1;
constexpr double kThrottle = 5.0;  // [s] between repeated warnings
}  // namespace

class PlannerNodelet : public nodelet::Nodelet
{
public:
  ~PlannerNodelet() override
  {
    {
      std::lock_guard<std::mutex> jobs(job_mutex_);
      stopping_ = true;
    }
    job_cv_.notify_one();
    if (worker_.joinable())
      worker_.join();
    getNodeHandle().getCallbackQueue()->removeByID(reinterpret_cast<uint64_t>(this));  // results not carried out
    if (actionActive())
      action_goal_.setAborted(move_base_msgs::MoveBaseResult(), "ABORTED: the planner is shutting down");
    action_goal_ = ActionGoal();
    action_.reset();
    setOmplLogSink(nullptr);  // the sink refers to this nodelet
  }

private:
  using ActionServer = actionlib::ActionServer<move_base_msgs::MoveBaseAction>;
  using ActionGoal = ActionServer::GoalHandle;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    PlannerParams params;
    auto get = [&](const char* name, auto& value) { return pnh.getParam(name, value); };
    readParams(params, get);
    node_.load([&](const char* name, auto& value) { pnh.param(name, value, value); });
    std::string why;
    if (!params.validate(&why) || !node_.validate(&why))
    {
      NODELET_FATAL("planner: refusing parameters: %s", why.c_str());
      throw std::invalid_argument("planner: " + why);
    }
    setOmplLogSink([this](int level, const std::string& text) {
      if (level >= 3)
        NODELET_ERROR("planner: ompl: %s", text.c_str());
      else if (level == 2)
        NODELET_WARN("planner: ompl: %s", text.c_str());
      else
        NODELET_DEBUG("planner: ompl: %s", text.c_str());
    });
    planner_ = std::make_unique<DubinsPlanner>(params);
    NavParams nav;
    nav.max_replan_failures = node_.max_replan_failures;
    nav.controller_patience = node_.controller_patience;
    nav.use_goal_heading = node_.use_goal_heading;
    session_ = NavigationSession(nav);
    worker_ = std::thread([this] { workerLoop(); });
    tf_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);

    path_pub_ = pnh.advertise<nav_msgs::Path>("path", kQueue, true);
    tree_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("tree", kQueue, true);
    stats_pub_ = pnh.advertise<explorer_msgs::PlannerStats>("stats", 10);
    result_pub_ = pnh.advertise<explorer_msgs::NavigationResult>("result", 10);
    map_sub_ = nh.subscribe(kMapTopic, kQueue, &PlannerNodelet::onMap, this);
    simple_goal_sub_ = nh.subscribe(kSimpleGoalTopic, kQueue, &PlannerNodelet::onSimpleGoal, this);
    status_sub_ = nh.subscribe(kControllerStatusTopic, 10, &PlannerNodelet::onControllerStatus, this);
    plan_srv_ = pnh.advertiseService("plan", &PlannerNodelet::onPlanService, this);
    // Goal and cancel callbacks on this nodelet's queue, no execute thread; the navigation state is
    // shared with the planning worker under mutex_. The plain ActionServer calls them without its
    // lock held.
    action_ = std::make_unique<ActionServer>(
        nh, kActionName, [this](ActionGoal g) { onActionGoal(g); }, [this](ActionGoal g) { onActionCancel(g); }, false);
    action_->start();
    NODELET_INFO("planner: ready (turning_radius %.2f m, clearance %.3f m, %d iterations / %.2f s, frames %s -> %s)",
                 params.turning_radius, params.clearance(), params.max_iterations, params.time_budget,
                 node_.map_frame.c_str(), node_.base_frame.c_str());
  }

  // ---- inputs ----------------------------------------------------------------------------------
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg)
  {
    explorer_core::OccupancyGrid grid;
    std::string error;
    if (!explorer_ros::fromRos(*msg, grid, error))
    {
      NODELET_WARN_THROTTLE(kThrottle, "planner: dropping map: %s", error.c_str());
      return;
    }
    if (!msg->header.frame_id.empty() && msg->header.frame_id != node_.map_frame)
    {
      NODELET_WARN_THROTTLE(kThrottle, "planner: dropping map in frame '%s' (map_frame is '%s')",
                            msg->header.frame_id.c_str(), node_.map_frame.c_str());
      return;
    }
    planner_->setMap(grid);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!session_.active())
      return;
    // Continuous validity checking: replan only when the new map blocks what is left of the path.
    explorer_core::Pose2D robot;
    if (!robotPose(robot))
      return;
    const auto& path = session_.path();
    int blocked = -1;
    if (!path.empty())
    {
      progress_ = nearestIndex(path, robot);
      blocked = planner_->firstBlockedIndex(path, robot, progress_, planner_->params().keepMargin(session_.pathMargin()));
      if (blocked >= 0)
        NODELET_INFO("planner: the map blocks the path at pose %d of %zu (%.2f, %.2f); replanning", blocked,
                     path.size(), path[static_cast<std::size_t>(blocked)].x, path[static_cast<std::size_t>(blocked)].y);
    }
    apply(session_.mapChanged(blocked, robot, nextSeed()));
  }

  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg)
  {
    explorer_core::Pose2D goal;
    std::string error;
    if (!goalInMap(*msg, goal, error))
    {
      NODELET_WARN("planner: ignoring move_base_simple/goal: %s", error.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (actionActive())
      action_goal_.setAborted(move_base_msgs::MoveBaseResult(), "PREEMPTED: by a goal on move_base_simple/goal");
    startNavigation(goal, msg->header.stamp, false);
  }

  /// The last goal received is the current one, whatever its stamp. actionlib's SimpleActionServer
  /// recalled a goal whose stamp was older than the last goal's; after the clock went back
  /// (`rosbag play -l`, a restarted simulator) that was every goal until the clock passed the last
  /// stamp again. Callbacks of one nodelet run one at a time, in the order the goals arrived.
  void onActionGoal(ActionGoal handle)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (actionActive())
      action_goal_.setCanceled(move_base_msgs::MoveBaseResult(), "PREEMPTED: by a new move_base goal");
    handle.setAccepted();
    action_goal_ = handle;
    const auto goal_msg = handle.getGoal();
    const ros::Time stamp = goal_msg->target_pose.header.stamp;
    explorer_core::Pose2D goal;
    std::string error;
    if (!goalInMap(goal_msg->target_pose, goal, error))
    {
      // The previous goal (if any) was replaced by this one, which cannot be driven to: stop. The
      // new goal is current first, so that the previous one's end does not touch the new handle.
      previous_ = current_;
      current_ = GoalInfo{++goal_counter_, stamp, true};
      apply(session_.cancel(NavCode::kPreempted, "preempted by an invalid goal"));
      endGoal(current_, NavCode::kGoalInvalid, error);
      return;
    }
    startNavigation(goal, stamp, true);
  }

  /// A cancel request for an accepted goal (actionlib passes on those of goals still active only).
  /// A new goal replacing the current one does not come here: onActionGoal hands over without
  /// stopping the robot.
  void onActionCancel(ActionGoal handle)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!(handle == action_goal_))
    {
      handle.setCanceled(move_base_msgs::MoveBaseResult(), "CANCELED: by the client (not the current goal)");
      return;
    }
    if (session_.active() && current_.from_action)
      apply(session_.cancel(NavCode::kCanceled, "canceled by the client"));
    if (actionActive())  // nothing was driving it (e.g. it ended a moment ago): it ends here
      action_goal_.setCanceled(move_base_msgs::MoveBaseResult(), "CANCELED: by the client");
  }

  /// The current action goal is accepted and not ended yet.
  bool actionActive() const
  {
    if (!action_goal_.isValid())
      return false;
    const auto status = action_goal_.getGoalStatus().status;
    return status == actionlib_msgs::GoalStatus::ACTIVE || status == actionlib_msgs::GoalStatus::PREEMPTING;
  }

  void onControllerStatus(const explorer_msgs::ControllerStatus::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!session_.active())
      return;
    if (actionActive() && current_.from_action)
    {
      move_base_msgs::MoveBaseFeedback feedback;
      explorer_core::Pose2D robot;
      if (robotPose(robot))
      {
        feedback.base_position.header.frame_id = node_.map_frame;
        feedback.base_position.header.stamp = ros::Time::now();
        feedback.base_position.pose = explorer_ros::toRos(robot);
        action_goal_.publishFeedback(feedback);
      }
    }
    // A status belongs to the path whose stamp it carries; any other path's says nothing here.
    const uint64_t path_id = msg->path_stamp == path_stamp_ ? path_id_ : 0;
    TrackState state = TrackState::kTracking;
    switch (msg->state)
    {
      case explorer_msgs::ControllerStatus::IDLE:
        state = TrackState::kIdle;
        break;
      case explorer_msgs::ControllerStatus::REACHED:
        state = TrackState::kReached;
        break;
      case explorer_msgs::ControllerStatus::BLOCKED:
        state = TrackState::kBlocked;
        break;
      case explorer_msgs::ControllerStatus::FAILED:
        state = TrackState::kFailed;
        break;
      default:
        break;
    }
    apply(session_.controllerStatus(path_id, state, ros::Time::now().toSec(), msg->message));
  }

  bool onPlanService(explorer_msgs::PlanPath::Request& req, explorer_msgs::PlanPath::Response& res)
  {
    PlanRequest request;
    request.use_goal_heading = req.use_goal_heading;
    request.time_budget = req.time_budget;
    std::string error;
    if (!std::isfinite(req.time_budget) || req.time_budget < 0.0)
    {
      res.status = explorer_msgs::PlanPath::Request::INVALID_REQUEST;
      res.message = "planner: time_budget = " + std::to_string(req.time_budget) + ": must be >= 0 (0 = default)";
      return true;
    }
    if (req.start.header.frame_id.empty())
    {
      if (!robotPose(request.start, &error))
      {
        res.status = explorer_msgs::PlanPath::Request::START_INVALID;
        res.message = "planner: no start given and no robot pose: " + error;
        return true;
      }
    }
    else if (!goalInMap(req.start, request.start, error))
    {
      res.status = explorer_msgs::PlanPath::Request::START_INVALID;
      res.message = "planner: start: " + error;
      return true;
    }
    if (!goalInMap(req.goal, request.goal, error))
    {
      res.status = explorer_msgs::PlanPath::Request::GOAL_INVALID;
      res.message = "planner: goal: " + error;
      return true;
    }
    const PlanResult result = planner_->plan(request);
    res.status = static_cast<uint8_t>(result.status);
    res.message = result.message;
    res.path = explorer_ros::toRos(result.path, node_.map_frame, ros::Time::now());
    res.stats = toMsg(result);
    publishDiagnostics(result);
    if (result.status != PlanStatus::kSuccess)
      NODELET_INFO("planner: ~plan: %s: %s", toString(result.status), result.message.c_str());
    return true;
  }

  // ---- navigation (the state machine is NavigationSession; this carries out its actions) ---------
  /// Who a goal belongs to: the stamp its client gave it (the key of its NavigationResult).
  struct GoalInfo
  {
    uint64_t id{0};
    ros::Time stamp;
    bool from_action{false};
  };

  /// Caller holds mutex_.
  void startNavigation(const explorer_core::Pose2D& goal, const ros::Time& stamp, bool from_action)
  {
    previous_ = current_;
    current_ = GoalInfo{++goal_counter_, stamp, from_action};
    explorer_core::Pose2D robot;
    std::string error;
    if (!robotPose(robot, &error))
    {
      apply(session_.cancel(NavCode::kPreempted, "preempted by a new goal"));
      endGoal(current_, NavCode::kStartInvalid, "no robot pose: " + error);
      return;
    }
    NODELET_INFO("planner: new %s goal (%.2f, %.2f, %.2f)", from_action ? "move_base" : "move_base_simple", goal.x,
                 goal.y, goal.yaw);
    apply(session_.start(current_.id, goal, robot, nextSeed()));
  }

  /// Every query of a run gets the next seed: a replan or a retried goal is another tree, not the
  /// same failure again, and a run stays reproducible.
  int nextSeed() { return planner_->params().seed + static_cast<int>(queries_++); }

  /// Carries out what the session asked for. Caller holds mutex_.
  void apply(const NavActions& a)
  {
    if (a.finished)
      endGoal(a.goal_id == current_.id ? current_ : previous_, *a.finished, a.message);
    else if (!a.message.empty())
      NODELET_WARN("planner: %s", a.message.c_str());
    if (a.publish_path)
    {
      // Strictly increasing stamps: the controller's statuses name the path by its stamp.
      ros::Time stamp = ros::Time::now();
      if (stamp <= path_stamp_)
        stamp = path_stamp_ + ros::Duration(0, 1);
      path_stamp_ = stamp;
      path_id_ = a.path_id;
      progress_ = 0;
      path_pub_.publish(explorer_ros::toRos(*a.publish_path, node_.map_frame, path_stamp_));
    }
    if (a.plan)
    {
      {
        std::lock_guard<std::mutex> jobs(job_mutex_);
        job_ = Job{a.plan_job, *a.plan};  // a newer query replaces one not started yet
      }
      job_cv_.notify_one();
    }
  }

  /// The goal ended: its typed result, and the action's when it is the action's current goal.
  void endGoal(const GoalInfo& goal, NavCode code, const std::string& message)
  {
    const std::string text = std::string(toString(code)) + ": " + message;
    publishResult(goal, code, message);
    if (goal.from_action && goal.id == current_.id && actionActive())
    {
      move_base_msgs::MoveBaseResult result;
      if (code == NavCode::kSucceeded)
        action_goal_.setSucceeded(result, text);
      else if (code == NavCode::kCanceled || code == NavCode::kPreempted)
        action_goal_.setCanceled(result, text);  // PREEMPTED to the client
      else
        action_goal_.setAborted(result, text);
    }
    if (code == NavCode::kSucceeded || code == NavCode::kPreempted || code == NavCode::kCanceled)
      NODELET_INFO("planner: goal %s", text.c_str());
    else
      NODELET_WARN("planner: goal aborted: %s", text.c_str());
  }

  void publishResult(const GoalInfo& goal, NavCode code, const std::string& message)
  {
    explorer_msgs::NavigationResult r;
    r.header.stamp = ros::Time::now();
    r.header.frame_id = node_.map_frame;
    r.goal_stamp = goal.stamp;
    r.code = static_cast<uint8_t>(code);
    r.message = message;
    result_pub_.publish(r);
  }

  /// Plans the queries one at a time, off the callback queue: map, goal and controller callbacks
  /// keep running (and the robot keeps driving its current path) while a query searches.
  void workerLoop()
  {
    for (;;)
    {
      Job job;
      {
        std::unique_lock<std::mutex> jobs(job_mutex_);
        job_cv_.wait(jobs, [this] { return stopping_ || job_.id != 0; });
        if (stopping_)
          return;
        job = job_;
        job_ = Job();
      }
      auto r = std::make_shared<const PlanResult>(planner_->plan(job.request));
      // The result is carried out on the nodelet's callback queue, like every other event, so
      // that one thread at a time touches the session and the action's goal handles. (With
      // actionlib's SimpleActionServer, which called our callbacks with its own lock held, ending
      // an action goal under mutex_ from this thread took the two locks the other way round: the
      // TSan pass's lock-order inversion, and a planner that went silent in thin_walls seed 3.)
      const uint64_t id = job.id;
      getNodeHandle().getCallbackQueue()->addCallback(
          boost::make_shared<QueuedCall>([this, id, r] {
            std::lock_guard<std::mutex> lock(mutex_);
            publishDiagnostics(*r);
            apply(session_.planDone(id, *r));
          }),
          reinterpret_cast<uint64_t>(this));
    }
  }

  /// A function run once on a callback queue.
  class QueuedCall : public ros::CallbackInterface
  {
  public:
    explicit QueuedCall(std::function<void()> f) : f_(std::move(f)) {}
    CallResult call() override
    {
      f_();
      return Success;
    }

  private:
    std::function<void()> f_;
  };

  // ---- helpers ---------------------------------------------------------------------------------
  bool robotPose(explorer_core::Pose2D& pose, std::string* why = nullptr)
  {
    std::string error;
    if (explorer_ros::lookupPose2D(*tf_, node_.map_frame, node_.base_frame, ros::Time(0), pose, error,
                                   ros::Duration(node_.tf_timeout)))
      return true;
    NODELET_WARN_THROTTLE(kThrottle, "planner: %s", error.c_str());
    if (why)
      *why = error;
    return false;
  }

  /// A pose in map_frame (transformed through tf when stamped in another frame); false when not finite.
  bool goalInMap(const geometry_msgs::PoseStamped& msg, explorer_core::Pose2D& out, std::string& error)
  {
    explorer_core::Pose2D p = explorer_ros::fromRos(msg.pose);
    if (!explorer_core::isFinite(p))
    {
      error = "pose (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", yaw " + std::to_string(p.yaw) +
              ") is not finite (or its quaternion is zero)";
      return false;
    }
    if (!msg.header.frame_id.empty() && msg.header.frame_id != node_.map_frame)
    {
      explorer_core::Pose2D frame;
      if (!explorer_ros::lookupPose2D(*tf_, node_.map_frame, msg.header.frame_id, ros::Time(0), frame, error,
                                      ros::Duration(node_.tf_timeout)))
        return false;
      p = explorer_core::compose(frame, p);
    }
    out = p;
    return true;
  }

  /// Index of the path pose nearest to the robot, searched from the last progress onwards.
  std::size_t nearestIndex(const std::vector<explorer_core::Pose2D>& path, const explorer_core::Pose2D& robot) const
  {
    std::size_t best = std::min(progress_, path.empty() ? 0 : path.size() - 1);
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = best; i < path.size(); ++i)
    {
      const double d = std::hypot(path[i].x - robot.x, path[i].y - robot.y);
      if (d < best_d)
        best_d = d, best = i;
    }
    return best;
  }

  explorer_msgs::PlannerStats toMsg(const PlanResult& r) const
  {
    explorer_msgs::PlannerStats s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = node_.map_frame;
    s.status = static_cast<uint8_t>(r.status);
    s.iterations = r.stats.iterations;
    s.tree_nodes = r.stats.tree_nodes;
    s.planning_time = r.stats.planning_time;
    s.first_solution_time = r.stats.first_solution_time;
    s.cost = r.stats.cost;
    s.final_length = r.stats.final_length;
    s.lower_bound = r.stats.lower_bound;
    return s;
  }

  void publishDiagnostics(const PlanResult& r)
  {
    stats_pub_.publish(toMsg(r));
    if (!node_.publish_tree || tree_pub_.getNumSubscribers() == 0)
      return;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker tree;
    tree.header.frame_id = node_.map_frame;
    tree.header.stamp = ros::Time::now();
    tree.ns = "rrt_tree";
    tree.id = 0;
    tree.type = visualization_msgs::Marker::LINE_LIST;
    tree.action = visualization_msgs::Marker::ADD;
    tree.pose.orientation.w = 1.0;
    tree.scale.x = 0.01;
    tree.color.r = 0.3f;
    tree.color.g = 0.6f;
    tree.color.b = 1.0f;
    tree.color.a = 0.6f;
    const double r_turn = planner_->params().turning_radius;
    for (const auto& edge : r.tree)
    {
      // Edges are Dubins curves: drawn as a few chords.
      std::vector<explorer_core::Pose2D> pts = sampleDubins(edge.first, edge.second, r_turn, 0.1);
      pts.push_back(edge.second);
      for (std::size_t i = 1; i < pts.size(); ++i)
      {
        geometry_msgs::Point a, b;
        a.x = pts[i - 1].x;
        a.y = pts[i - 1].y;
        b.x = pts[i].x;
        b.y = pts[i].y;
        tree.points.push_back(a);
        tree.points.push_back(b);
      }
    }
    if (tree.points.empty())
      tree.action = visualization_msgs::Marker::DELETE;
    markers.markers.push_back(tree);
    tree_pub_.publish(markers);
  }

  NodeParams node_;
  std::unique_ptr<DubinsPlanner> planner_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<ActionServer> action_;
  ActionGoal action_goal_;  ///< the last move_base goal accepted (guarded by mutex_)
  ros::Publisher path_pub_, tree_pub_, stats_pub_, result_pub_;
  ros::Subscriber map_sub_, simple_goal_sub_, status_sub_;
  ros::ServiceServer plan_srv_;

  // Navigation state, shared by the callbacks and the planning worker: guarded by mutex_.
  std::mutex mutex_;
  NavigationSession session_;
  GoalInfo current_, previous_;
  uint64_t goal_counter_{0};
  ros::Time path_stamp_;  ///< stamp of the last path published ...
  uint64_t path_id_{0};   ///< ... and its id in the session
  std::size_t progress_{0};
  unsigned queries_{0};  ///< move_base queries planned so far (their seeds)

  // The planning worker's one-slot queue.
  struct Job
  {
    uint64_t id{0};  ///< 0: none
    PlanRequest request;
  };
  std::mutex job_mutex_;
  std::condition_variable job_cv_;
  Job job_;
  bool stopping_{false};
  std::thread worker_;
};

}  // namespace explorer_planner

PLUGINLIB_EXPORT_CLASS(explorer_planner::PlannerNodelet, nodelet::Nodelet)
