// ROS wrapper of AdaptivePurePursuit: the whole ROS interface of explorer_controller.
//
// Subscribes  path (nav_msgs/Path), escape_path (nav_msgs/Path: recovery moves), odom (nav_msgs/Odometry), scan (sensor_msgs/LaserScan),
//             map (nav_msgs/OccupancyGrid, only with ~use_map), tf global_frame -> base_frame.
// Publishes   cmd_vel (geometry_msgs/Twist) at ~control_rate, ~status (explorer_msgs/ControllerStatus),
//             ~markers (visualization_msgs/MarkerArray: lookahead point, checked arc).
// A new path replaces the old one; an empty path stops. cmd_vel from another node (teleop) makes
// it yield: no command, state OVERRIDDEN, until that node has been quiet for ~override_timeout.
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <explorer_msgs/ControllerStatus.h>

#include "explorer_controller/adaptive_pure_pursuit.h"
#include "explorer_controller/command_override.h"
#include "explorer_controller/odometry_watchdog.h"
#include "explorer_ros/conversions.h"
#include "explorer_ros/tf_pose.h"

namespace explorer_controller
{
namespace
{
constexpr char kPathTopic[] = "path";
constexpr char kEscapePathTopic[] = "escape_path";
constexpr char kOdomTopic[] = "odom";
constexpr char kScanTopic[] = "scan";
constexpr char kMapTopic[] = "map";
constexpr char kCmdTopic[] = "cmd_vel";
constexpr char kStatusTopic[] = "status";
constexpr char kMarkerTopic[] = "markers";
constexpr int kQueue = 1;
constexpr double kLogPeriod = 2.0;  // [s] throttle of repeated warnings

static_assert(static_cast<int>(ControllerState::IDLE) == explorer_msgs::ControllerStatus::IDLE, "state map");
static_assert(static_cast<int>(ControllerState::TRACKING) == explorer_msgs::ControllerStatus::TRACKING, "state map");
static_assert(static_cast<int>(ControllerState::ROTATING) == explorer_msgs::ControllerStatus::ROTATING, "state map");
static_assert(static_cast<int>(ControllerState::FINAL_TURN) == explorer_msgs::ControllerStatus::FINAL_TURN,
              "state map");
static_assert(static_cast<int>(ControllerState::REACHED) == explorer_msgs::ControllerStatus::REACHED, "state map");
static_assert(static_cast<int>(ControllerState::BLOCKED) == explorer_msgs::ControllerStatus::BLOCKED, "state map");
static_assert(static_cast<int>(ControllerState::FAILED) == explorer_msgs::ControllerStatus::FAILED, "state map");
static_assert(explorer_msgs::ControllerStatus::OVERRIDDEN > static_cast<int>(ControllerState::FAILED),
              "OVERRIDDEN is the nodelet's own state, after the core's");
}  // namespace

class ControllerNodelet : public nodelet::Nodelet
{
public:
  ~ControllerNodelet() override
  {
    timer_.stop();
    path_sub_.shutdown();
    escape_sub_.shutdown();
    odom_sub_.shutdown();
    scan_sub_.shutdown();
    map_sub_.shutdown();
    cmd_sub_.shutdown();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ControllerParams params;
    forEachParam(params, [&](const char* name, auto& field) { pnh.param(name, field, field); });
    forEachParam(node_, [&](const char* name, auto& field) { pnh.param(name, field, field); });
    global_frame_ = node_.map_frame;
    pnh.param("global_frame", global_frame_, global_frame_);
    std::string why = params.validate();
    if (why.empty())
      why = node_.validate();
    if (why.empty() && global_frame_.empty())
      why = "global_frame must not be empty";
    if (!why.empty())
    {
      // Refused: no command is ever published. Not thrown, so other nodelets in the manager live
      // on; a latched FAILED status says why.
      NODELET_FATAL("controller: refusing parameters: %s; not starting", why.c_str());
      status_pub_ = pnh.advertise<explorer_msgs::ControllerStatus>(kStatusTopic, 1, true);
      explorer_msgs::ControllerStatus status;
      status.header.stamp = ros::Time::now();
      status.state = explorer_msgs::ControllerStatus::FAILED;
      status.message = "refusing parameters: " + why;
      status_pub_.publish(status);
      return;
    }
    controller_ = std::make_unique<AdaptivePurePursuit>(params);
    override_ = std::make_unique<CommandOverride>(node_.override_timeout);
    OdometryWatchdogParams watchdog;
    watchdog.check_distance = node_.odom_check_distance;
    watchdog.hold = node_.odom_freeze_hold;
    watchdog_ = std::make_unique<OdometryWatchdog>(watchdog);

    tf_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);

    cmd_pub_ = nh.advertise<geometry_msgs::Twist>(kCmdTopic, kQueue);
    status_pub_ = pnh.advertise<explorer_msgs::ControllerStatus>(kStatusTopic, kQueue);
    marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>(kMarkerTopic, kQueue);
    path_sub_ = nh.subscribe(kPathTopic, kQueue, &ControllerNodelet::pathCallback, this);
    escape_sub_ = nh.subscribe(kEscapePathTopic, kQueue, &ControllerNodelet::escapePathCallback, this);
    odom_sub_ = nh.subscribe(kOdomTopic, kQueue, &ControllerNodelet::odomCallback, this);
    scan_sub_ = nh.subscribe(kScanTopic, kQueue, &ControllerNodelet::scanCallback, this);
    if (node_.use_map)
      map_sub_ = nh.subscribe(kMapTopic, kQueue, &ControllerNodelet::mapCallback, this);
    if (node_.override_timeout > 0.0)
      cmd_sub_ = nh.subscribe(kCmdTopic, 10, &ControllerNodelet::cmdCallback, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / node_.control_rate), &ControllerNodelet::controlCycle, this);
    NODELET_INFO("controller: pure pursuit in frame '%s' for '%s' at %.1f Hz, cruise %.2f m/s, lookahead %.2f..%.2f m",
                 global_frame_.c_str(), node_.base_frame.c_str(), node_.control_rate, params.desired_linear_velocity,
                 params.min_lookahead, params.max_lookahead);
  }

  void pathCallback(const nav_msgs::Path::ConstPtr& msg) { takePath(msg, false); }
  /// Escape moves out of a tight spot (the exploration loop's recovery): driven slowly, with the
  /// smaller recovery_collision_margin, by the same tracker and the same collision check.
  void escapePathCallback(const nav_msgs::Path::ConstPtr& msg) { takePath(msg, true); }

  void takePath(const nav_msgs::Path::ConstPtr& msg, bool recovery)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_path_.reset();
    pending_recovery_ = recovery;
    pending_stamp_ = msg->header.stamp;
    refused_.clear();
    if (msg->poses.empty())
    {
      NODELET_INFO("controller: empty path: stopping");
      controller_->clearPath();
      path_stamp_ = msg->header.stamp;
      stop_sent_ = false;
      return;
    }
    std::vector<explorer_core::Pose2D> poses = explorer_ros::fromRos(*msg);
    const std::string& frame = msg->header.frame_id;
    if (frame.empty())
      return refusePath("path has no frame_id");
    if (frame != global_frame_)
    {
      // Transformed once, at arrival, with the latest transform.
      explorer_core::Pose2D t;
      std::string error;
      if (!explorer_ros::lookupPose2D(*tf_, global_frame_, frame, ros::Time(0), t, error))
        return refusePath("path in frame '" + frame + "' refused: " + error);
      for (auto& p : poses)
        p = explorer_core::compose(t, p);
    }
    pending_path_ = std::make_unique<std::vector<explorer_core::Pose2D>>(std::move(poses));
  }

  void refusePath(const std::string& why)
  {
    NODELET_ERROR("controller: %s", why.c_str());
    controller_->clearPath();
    path_stamp_ = pending_stamp_;  // the FAILED status is about the refused path
    refused_ = why;
    stop_sent_ = false;
  }

  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& p = msg->pose.pose.position;
    const auto& tw = msg->twist.twist;
    odom_finite_ = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(explorer_ros::yawOf(msg->pose.pose.orientation)) &&
                   std::isfinite(tw.linear.x) && std::isfinite(tw.angular.z);
    odom_pose_ = explorer_ros::fromRos(msg->pose.pose);
    last_odom_ = ros::Time::now();
  }

  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    // The laser's mounting in the base frame, from tf (static; cached per frame).
    auto it = laser_in_base_.find(msg->header.frame_id);
    if (it == laser_in_base_.end())
    {
      explorer_core::Pose2D t;
      std::string error;
      if (!explorer_ros::lookupPose2D(*tf_, node_.base_frame, msg->header.frame_id, ros::Time(0), t, error))
      {
        NODELET_WARN_THROTTLE(kLogPeriod, "controller: scan ignored: %s", error.c_str());
        return;
      }
      it = laser_in_base_.emplace(msg->header.frame_id, t).first;
    }
    const explorer_core::Pose2D& t = it->second;
    const double c = std::cos(t.yaw), s = std::sin(t.yaw);
    std::vector<Point2> points;
    points.reserve(msg->ranges.size());
    for (std::size_t i = 0; i < msg->ranges.size(); ++i)
    {
      const double r = msg->ranges[i];
      if (!std::isfinite(r) || r < msg->range_min || r > msg->range_max)
        continue;
      const double a = msg->angle_min + i * msg->angle_increment;
      const double lx = r * std::cos(a), ly = r * std::sin(a);
      points.push_back(Point2{t.x + c * lx - s * ly, t.y + s * lx + c * ly});
    }
    // Where the robot was when the scan was taken (global frame), so that the points can be
    // carried to where it is at each control cycle: a robot turning in place at 1.5 rad/s turns
    // 0.15 rad between two scans of a 10 Hz lidar, which moves a point 0.2 m away by 3 cm.
    explorer_core::Pose2D at_scan;
    std::string error;
    const bool have_scan_pose =
        explorer_ros::lookupPose2D(*tf_, global_frame_, node_.base_frame, msg->header.stamp, at_scan, error);
    std::lock_guard<std::mutex> lock(mutex_);
    scan_ranges_ = msg->ranges;
    scan_points_ = std::move(points);
    scan_pose_valid_ = have_scan_pose;
    scan_pose_ = at_scan;
    last_scan_ = ros::Time::now();
  }

  /// The last scan's points in the robot frame at `pose` (global frame): motion since the scan
  /// compensated when the robot's pose at the scan's stamp was known. Caller holds mutex_.
  std::vector<Point2> scanPointsAt(const explorer_core::Pose2D& pose) const
  {
    if (!scan_pose_valid_)
      return scan_points_;
    // scan frame (robot at the scan) -> global -> robot now
    const explorer_core::Pose2D rel = explorer_core::compose(explorer_core::inverse(pose), scan_pose_);
    const double c = std::cos(rel.yaw), s = std::sin(rel.yaw);
    std::vector<Point2> out;
    out.reserve(scan_points_.size());
    for (const auto& p : scan_points_)
      out.push_back(Point2{rel.x + c * p.x - s * p.y, rel.y + s * p.x + c * p.y});
    return out;
  }

  /// Every command on our own cmd_vel topic: ours (published by this process's node name) are
  /// ignored, anyone else's holds the controller silent (CommandOverride).
  void cmdCallback(const ros::MessageEvent<geometry_msgs::Twist const>& event)
  {
    const std::string& source = event.getPublisherName();
    if (source.empty() || source == ros::this_node::getName())
      return;
    const auto& msg = *event.getConstMessage();
    std::lock_guard<std::mutex> lock(mutex_);
    if (override_->note(source, msg.linear.x, msg.angular.z, ros::Time::now().toSec()))
      NODELET_WARN("controller: %s publishes cmd_vel too: yielding to it (no command from here until it has "
                   "been quiet for %.1f s)",
                   source.c_str(), override_->timeout());
  }

  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg)
  {
    if (msg->header.frame_id != global_frame_)
    {
      NODELET_WARN_THROTTLE(kLogPeriod, "controller: map in frame '%s', not '%s': not used for the collision check",
                            msg->header.frame_id.c_str(), global_frame_.c_str());
      return;
    }
    explorer_core::OccupancyGrid grid;
    std::string error;
    if (!explorer_ros::fromRos(*msg, grid, error))
    {
      NODELET_WARN_THROTTLE(kLogPeriod, "controller: map refused: %s", error.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->setMap(grid);
  }

  void controlCycle(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    double dt = last_cycle_.isZero() ? 1.0 / node_.control_rate : (now - last_cycle_).toSec();
    last_cycle_ = now;

    explorer_core::Pose2D pose;
    std::string error;
    const bool have_pose = explorer_ros::lookupPose2D(*tf_, global_frame_, node_.base_frame, ros::Time(0), pose, error);
    if (pending_path_)
    {
      if (!have_pose)
      {
        failStop(now, "waiting for the robot pose to start the path: " + error);
        return;
      }
      std::string why;
      path_stamp_ = pending_stamp_;
      if (!controller_->setPath(*pending_path_, pose, &why, pending_recovery_))
        refusePath("path refused: " + why);
      else
        NODELET_INFO("controller: new %spath, %zu poses, %.2f m", pending_recovery_ ? "recovery " : "",
                     pending_path_->size(), controller_->tracker().length());
      pending_path_.reset();
    }
    if (override_->active(now.toSec()))
    {
      // Someone else drives: no command at all (a zero would fight them too); the path is kept.
      controller_->halt();
      explorer_msgs::ControllerStatus status;
      status.header.stamp = now;
      status.header.frame_id = global_frame_;
      status.state = explorer_msgs::ControllerStatus::OVERRIDDEN;
      status.path_stamp = path_stamp_;
      status.message = "cmd_vel from " + override_->source() + ": yielding";
      status_pub_.publish(status);
      stop_sent_ = true;  // nothing to stop: the other driver owns the robot
      return;
    }
    if (override_->ended(now.toSec()))
    {
      NODELET_INFO("controller: %s has been quiet for %.1f s: driving again", override_->source().c_str(),
                   override_->timeout());
      stop_sent_ = false;
    }
    if (!controller_->hasPath())
    {
      ControlOutput idle;
      idle.state = refused_.empty() ? ControllerState::IDLE : ControllerState::FAILED;
      idle.message = refused_.empty() ? "no path" : refused_;
      publish(idle, now, true);
      return;
    }
    if (controller_->state() == ControllerState::REACHED)
    {
      publish(controller_->compute(pose, {}, dt), now, true);
      return;
    }
    // Inputs that make driving unsafe: stop and say why.
    const double odom_age = last_odom_.isZero() ? INFINITY : (now - last_odom_).toSec();
    if (odom_age > node_.odom_timeout)
      return failStop(now, last_odom_.isZero() ? "no odometry yet" : "odometry stale: " + std::to_string(odom_age) + " s old");
    if (!odom_finite_)
      return failStop(now, "odometry has non-finite values");
    const double scan_age = last_scan_.isZero() ? INFINITY : (now - last_scan_).toSec();
    if (node_.require_scan && scan_age > node_.scan_timeout)
      return failStop(now, last_scan_.isZero() ? "no scan yet" : "scan stale: " + std::to_string(scan_age) + " s old");
    if (!have_pose)
      return failStop(now, error);
    // Fresh odometry that does not move while the commands and the scan say the robot does.
    if (watchdog_->update(now.toSec(), dt, last_cmd_linear_, last_cmd_angular_, odom_pose_, scan_ranges_))
      NODELET_ERROR("controller: %s (last command %.2f m/s, %.2f rad/s; odometry %.2f s old)",
                    watchdog_->message().c_str(), last_cmd_linear_, last_cmd_angular_, odom_age);
    if (watchdog_->frozen(now.toSec()))
      return failStop(now, watchdog_->message());

    const ControlOutput out = controller_->compute(
        pose, node_.require_scan || scan_age <= node_.scan_timeout ? scanPointsAt(pose) : std::vector<Point2>{}, dt);
    if (out.state == ControllerState::BLOCKED || out.state == ControllerState::FAILED)
      NODELET_WARN_THROTTLE(kLogPeriod, "controller: %s: %s", toString(out.state), out.message.c_str());
    if (out.state == ControllerState::REACHED && last_state_ != ControllerState::REACHED)
      NODELET_INFO("controller: goal reached");
    publish(out, now, false);
  }

  void failStop(const ros::Time& now, const std::string& why)
  {
    NODELET_WARN_THROTTLE(kLogPeriod, "controller: stopping: %s", why.c_str());
    controller_->halt();
    ControlOutput out;
    out.state = ControllerState::FAILED;
    out.message = why;
    publish(out, now, false);
  }

  /// Publishes cmd_vel (once only for a standing state when stop_once), the status and the markers.
  void publish(const ControlOutput& out, const ros::Time& now, bool stop_once)
  {
    if (!stop_once || !stop_sent_)
    {
      geometry_msgs::Twist cmd;
      cmd.linear.x = out.linear;
      cmd.angular.z = out.angular;
      cmd_pub_.publish(cmd);
      last_cmd_linear_ = out.linear;
      last_cmd_angular_ = out.angular;
    }
    stop_sent_ = stop_once;
    last_state_ = out.state;

    explorer_msgs::ControllerStatus status;
    status.header.stamp = now;
    status.header.frame_id = global_frame_;
    status.state = static_cast<uint8_t>(out.state);
    status.path_stamp = path_stamp_;
    status.progress = out.progress;
    status.cross_track_error = out.cross_track_error;
    status.distance_to_goal = out.distance_to_goal;
    status.linear_velocity = out.linear;
    status.angular_velocity = out.angular;
    if (out.state == ControllerState::TRACKING)
      status.speed_limit = toString(out.speed_limit);
    status.message = out.message;
    status_pub_.publish(status);

    if (marker_pub_.getNumSubscribers() == 0)
      return;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker m;
    m.header = status.header;
    m.ns = "lookahead";
    m.id = 0;
    m.type = visualization_msgs::Marker::SPHERE;
    m.pose.orientation.w = 1.0;
    m.pose.position.x = out.carrot.x;
    m.pose.position.y = out.carrot.y;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    m.color.g = 1.0;
    m.color.a = 1.0;
    m.action = out.lookahead > 0.0 ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    markers.markers.push_back(m);
    visualization_msgs::Marker arc;
    arc.header = status.header;
    arc.ns = "predicted_arc";
    arc.id = 1;
    arc.type = visualization_msgs::Marker::LINE_STRIP;
    arc.pose.orientation.w = 1.0;
    arc.scale.x = 0.02;
    const bool blocked = out.state == ControllerState::BLOCKED;
    arc.color.r = blocked ? 1.0 : 0.2;
    arc.color.g = blocked ? 0.0 : 0.6;
    arc.color.b = blocked ? 0.0 : 1.0;
    arc.color.a = 1.0;
    for (const auto& p : out.predicted_arc)
    {
      geometry_msgs::Point q;
      q.x = p.x;
      q.y = p.y;
      arc.points.push_back(q);
    }
    arc.action = arc.points.size() >= 2 ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    markers.markers.push_back(arc);
    marker_pub_.publish(markers);
  }

  std::unique_ptr<AdaptivePurePursuit> controller_;
  std::unique_ptr<CommandOverride> override_;
  std::unique_ptr<OdometryWatchdog> watchdog_;
  explorer_core::Pose2D odom_pose_;      ///< the odometry's pose (its own frame), for the watchdog
  std::vector<float> scan_ranges_;       ///< the last scan's ranges, for the watchdog
  double last_cmd_linear_{0.0}, last_cmd_angular_{0.0};  ///< the last command sent
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher cmd_pub_, status_pub_, marker_pub_;
  ros::Subscriber path_sub_, escape_sub_, odom_sub_, scan_sub_, map_sub_, cmd_sub_;
  ros::Timer timer_;
  std::mutex mutex_;

  ControllerNodeParams node_;  ///< the nodelet's own parameters, as loaded
  std::string global_frame_;   ///< ~global_frame, default node_.map_frame

  std::unique_ptr<std::vector<explorer_core::Pose2D>> pending_path_;
  ros::Time pending_stamp_;  ///< header.stamp of pending_path_
  bool pending_recovery_{false};  ///< pending_path_ came on escape_path
  /// header.stamp of the path the controller follows (or stopped for): every status carries it,
  /// so that the planner never takes a REACHED of the previous path for the new goal's.
  ros::Time path_stamp_;
  std::string refused_;  // why the last path was refused (FAILED until the next path)
  std::map<std::string, explorer_core::Pose2D> laser_in_base_;
  std::vector<Point2> scan_points_;  ///< last scan, in the robot frame at scan_pose_
  explorer_core::Pose2D scan_pose_;   ///< robot pose (global frame) at the last scan's stamp
  bool scan_pose_valid_{false};
  ros::Time last_odom_, last_scan_, last_cycle_;
  bool odom_finite_{true};
  bool stop_sent_{false};
  ControllerState last_state_{ControllerState::IDLE};
};

}  // namespace explorer_controller

PLUGINLIB_EXPORT_CLASS(explorer_controller::ControllerNodelet, nodelet::Nodelet)
