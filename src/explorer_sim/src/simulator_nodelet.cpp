// ROS interface of the simulator: parameters, topics, tf, services; the stepping thread.
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "explorer_core/results_io.h"
#include "explorer_msgs/ContactEvent.h"
#include "explorer_msgs/SetRobotPose.h"
#include "explorer_ros/conversions.h"
#include "explorer_sim/simulator.h"

namespace explorer_sim
{
namespace
{
constexpr int kQueue = 10;
constexpr double kUnmeasured = 1e6;  // covariance of the axes a planar robot does not measure

ros::Time toRosTime(int64_t ns) { return ros::Time().fromNSec(static_cast<uint64_t>(ns)); }

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double x, double y,
                                          double z, double yaw, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.translation.z = z;
  t.transform.rotation = explorer_ros::quaternionFromYaw(yaw);
  return t;
}
}  // namespace

/**
 * Stage-style simulator nodelet (see explorer_sim::Simulator). The stepping thread is the clock
 * source: it advances sim time by fixed physics steps, paced against wall time by speed_factor
 * (0: as fast as it can), and publishes /clock, scan, odom, ground truth and tf stamped in sim time.
 */
class SimulatorNodelet : public nodelet::Nodelet
{
public:
  ~SimulatorNodelet() override
  {
    {
      std::lock_guard<std::mutex> lock(scan_mutex_);
      running_ = false;
    }
    scan_cv_.notify_all();
    if (thread_.joinable())
      thread_.join();
    if (scan_thread_.joinable())
      scan_thread_.join();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    readParams([&](const char* name, auto& value) { pnh.param(name, value, value); }, params_);
    if (!params_.resume_dir.empty())
    {
      explorer_core::TimedPose last;
      std::string error;
      if (explorer_core::readResumePose(params_.resume_dir, last, error))
      {
        params_.start_x = last.pose.x;
        params_.start_y = last.pose.y;
        params_.start_yaw = last.pose.yaw;
        params_.odom_origin = "start";
        NODELET_INFO("sim: resuming from '%s': the robot starts at its last pose (%.2f, %.2f, %.2f rad), odometry "
                     "at zero there",
                     params_.resume_dir.c_str(), last.pose.x, last.pose.y, last.pose.yaw);
      }
      else
        NODELET_ERROR("sim: cannot resume from '%s': %s; starting at start_x/start_y/start_yaw (%.2f, %.2f, %.2f)",
                      params_.resume_dir.c_str(), error.c_str(), params_.start_x, params_.start_y, params_.start_yaw);
    }
    const std::string why = params_.validate();
    if (!why.empty())
    {
      NODELET_FATAL("sim: refusing parameter %s; not starting", why.c_str());
      return;
    }
    if (params_.world.empty())
    {
      NODELET_FATAL("sim: parameter ~world (a map_server YAML) is not set; not starting");
      return;
    }
    World world;
    std::string error;
    if (!World::load(params_.world, params_.unknown_is_obstacle, params_.outside_is_obstacle, world, error))
    {
      NODELET_FATAL("sim: cannot load world: %s; not starting", error.c_str());
      return;
    }
    sim_ = std::make_unique<Simulator>(params_, std::move(world));
    sim_->setDeferredScans(params_.parallel_scan);
    if (sim_->world().overlaps(params_.start_x, params_.start_y, params_.robot_radius))
      NODELET_ERROR("sim: start pose (%.3f, %.3f) puts the robot (radius %.3f m) into an obstacle of %s; it can "
                    "only move out of it",
                    params_.start_x, params_.start_y, params_.robot_radius, params_.world.c_str());
    bool use_sim_time = false;
    ros::param::param("/use_sim_time", use_sim_time, false);
    if (!use_sim_time && params_.speed_factor != 1.0)
      NODELET_WARN("sim: speed_factor %.2f but /use_sim_time is false: other nodes will run on wall time",
                   params_.speed_factor);

    // /clock goes out at clock_rate x speed_factor (500 Hz at speed 5): 10 messages are 20 ms, which
    // a busy machine can stall a subscriber's connection for (the rate rostest then lost 3 of 400).
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 100);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>(params_.odom_topic, kQueue);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>(params_.ground_truth_topic, kQueue);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>(params_.scan_topic, kQueue);
    contacts_pub_ = pnh.advertise<explorer_msgs::ContactEvent>("contacts", kQueue);
    contact_count_pub_ = pnh.advertise<std_msgs::UInt32>("contact_count", 1, true);
    cmd_sub_ = nh.subscribe(params_.cmd_vel_topic, kQueue, &SimulatorNodelet::onCmdVel, this);
    set_pose_srv_ = pnh.advertiseService("set_pose", &SimulatorNodelet::onSetPose, this);
    reset_srv_ = pnh.advertiseService("reset", &SimulatorNodelet::onReset, this);
    tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    if (params_.publish_static_tf)
    {
      static_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
      static_tf_->sendTransform(std::vector<geometry_msgs::TransformStamped>{
          transform(params_.base_frame, params_.base_link_frame, 0.0, 0.0, params_.base_link_z, 0.0, ros::Time(0)),
          transform(params_.base_link_frame, params_.laser_frame, params_.laser_x, params_.laser_y, params_.laser_z,
                    params_.laser_yaw, ros::Time(0))});
    }
    publishContactCount(0);
    NODELET_INFO("sim: world %s (%s), start (%.2f, %.2f, %.2f), physics %.0f Hz, scan %.1f Hz x %d beams, "
                 "speed factor %.1f%s",
                 params_.world.c_str(), sim_->world().geometry().describe().c_str(), params_.start_x, params_.start_y,
                 params_.start_yaw, params_.physics_rate, params_.scan_rate, params_.laser_beams,
                 params_.speed_factor, params_.speed_factor == 0.0 ? " (as fast as possible)" : "");
    running_ = true;
    if (params_.parallel_scan)
      scan_thread_ = std::thread(&SimulatorNodelet::scanLoop, this);
    thread_ = std::thread(&SimulatorNodelet::run, this);
  }

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!sim_->setCommand(msg->linear.x, msg->angular.z))
      NODELET_WARN_THROTTLE(1.0, "sim: ignoring cmd_vel with non-finite linear.x %f / angular.z %f",
                            msg->linear.x, msg->angular.z);
  }

  bool onSetPose(explorer_msgs::SetRobotPose::Request& req, explorer_msgs::SetRobotPose::Response& res)
  {
    std::string why;
    uint32_t count;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      res.success = sim_->setPose(explorer_ros::fromRos(req.pose), req.reset, why);
      count = sim_->contacts();
    }
    res.message = res.success ? "ok" : why;
    if (!res.success)
      NODELET_WARN("sim: set_pose refused: %s", why.c_str());
    else if (req.reset)
      publishContactCount(count);
    return true;
  }

  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sim_->reset();
    }
    publishContactCount(0);
    return true;
  }

  void publishContactCount(uint32_t count)
  {
    std_msgs::UInt32 msg;
    msg.data = count;
    contact_count_pub_.publish(msg);
  }

  /// The stepping thread: steps, publishes what is due, paces against wall time.
  void run()
  {
    using Clock = std::chrono::steady_clock;
    Clock::time_point wall0 = Clock::now();
    int64_t sim0 = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sim0 = sim_->timeNs();
    }
    publishClock(sim0);
    while (running_ && ros::ok())
    {
      StepOutputs out;
      int64_t now_ns;
      explorer_core::Pose2D truth, odom;
      double v, w, odom_v, odom_w;
      uint32_t contacts;
      sensor_msgs::LaserScan::Ptr scan;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        out = sim_->step();
        now_ns = sim_->timeNs();
        truth = sim_->pose();
        odom = sim_->odomPose();
        v = sim_->linearVelocity();
        w = sim_->angularVelocity();
        odom_v = sim_->odomLinearVelocity();
        odom_w = sim_->odomAngularVelocity();
        contacts = sim_->contacts();
        if (out.scan && !params_.parallel_scan)
          scan = makeScan(now_ns, sim_->scan());
      }
      if (out.scan && params_.parallel_scan)
        handOverScan(now_ns);
      const ros::Time stamp = toRosTime(now_ns);
      if (out.clock)
        publishClock(now_ns);
      if (scan)
        scan_pub_.publish(scan);
      if (out.odom)
        publishOdometry(stamp, truth, odom, v, odom_v, w, odom_w);
      if (out.contact)
      {
        explorer_msgs::ContactEvent::Ptr event(new explorer_msgs::ContactEvent);
        event->header.stamp = stamp;
        event->header.frame_id = params_.world_frame;
        event->total_contacts = contacts;
        event->pose = explorer_ros::toRos2D(truth);
        contacts_pub_.publish(event);
        publishContactCount(contacts);
        NODELET_WARN_THROTTLE(1.0, "sim: contact %u at (%.2f, %.2f)", contacts, truth.x, truth.y);
      }
      if (params_.speed_factor > 0.0)
      {
        const auto target =
            wall0 + std::chrono::nanoseconds(static_cast<int64_t>((now_ns - sim0) / params_.speed_factor));
        const auto wall_now = Clock::now();
        if (wall_now - target > std::chrono::seconds(1))
        {
          // Far behind (overloaded machine): continue from here instead of bursting to catch up.
          wall0 = wall_now;
          sim0 = now_ns;
        }
        else
          std::this_thread::sleep_until(target);
      }
    }
  }

  /// Queues the due scan for the scan thread, after the previous one is out (one in flight).
  void handOverScan(int64_t now_ns)
  {
    std::unique_lock<std::mutex> lock(scan_mutex_);
    scan_cv_.wait(lock, [&] { return !scan_pending_ || !running_; });
    {
      std::lock_guard<std::mutex> sim_lock(mutex_);
      scan_pose_ = sim_->scanPose();
    }
    scan_ns_ = now_ns;
    scan_pending_ = true;
    lock.unlock();
    scan_cv_.notify_all();
  }

  /// Scan thread: ray casting runs here, pipelined with the physics steps of the next 1/scan_rate.
  void scanLoop()
  {
    std::vector<float> ranges;
    for (;;)
    {
      explorer_core::Pose2D pose;
      int64_t ns;
      {
        std::unique_lock<std::mutex> lock(scan_mutex_);
        scan_cv_.wait(lock, [&] { return scan_pending_ || !running_; });
        if (!running_)
          return;
        pose = scan_pose_;
        ns = scan_ns_;
      }
      sim_->takeScan(pose, ranges);
      scan_pub_.publish(makeScan(ns, ranges));
      {
        std::lock_guard<std::mutex> lock(scan_mutex_);
        scan_pending_ = false;
      }
      scan_cv_.notify_all();
    }
  }

  sensor_msgs::LaserScan::Ptr makeScan(int64_t now_ns, const std::vector<float>& ranges) const
  {
    sensor_msgs::LaserScan::Ptr msg(new sensor_msgs::LaserScan);
    const LaserModel& laser = sim_->laser();
    msg->header.stamp = toRosTime(now_ns);
    msg->header.frame_id = params_.laser_frame;
    msg->angle_min = static_cast<float>(laser.angleMin());
    msg->angle_max = static_cast<float>(laser.angleMax());
    msg->angle_increment = static_cast<float>(laser.angleIncrement());
    msg->time_increment = 0.0f;
    msg->scan_time = static_cast<float>(1.0 / params_.scan_rate);
    msg->range_min = static_cast<float>(params_.laser_range_min);
    msg->range_max = static_cast<float>(params_.laser_range_max);
    msg->ranges = ranges;
    return msg;
  }

  void publishClock(int64_t now_ns)
  {
    rosgraph_msgs::Clock::Ptr msg(new rosgraph_msgs::Clock);
    msg->clock = toRosTime(now_ns);
    clock_pub_.publish(msg);
  }

  void publishOdometry(const ros::Time& stamp, const explorer_core::Pose2D& truth, const explorer_core::Pose2D& odom,
                       double v, double odom_v, double w, double odom_w)
  {
    auto fill = [&](nav_msgs::Odometry& m, const std::string& frame, const explorer_core::Pose2D& p, double lin,
                    double ang) {
      m.header.stamp = stamp;
      m.header.frame_id = frame;
      m.child_frame_id = params_.base_frame;
      m.pose.pose = explorer_ros::toRos(p);
      m.twist.twist.linear.x = lin;
      m.twist.twist.angular.z = ang;
      for (int i : {14, 21, 28})
        m.pose.covariance[i] = m.twist.covariance[i] = kUnmeasured;
    };
    nav_msgs::Odometry::Ptr odom_msg(new nav_msgs::Odometry);
    fill(*odom_msg, params_.odom_frame, odom, odom_v, odom_w);
    const double var_xy = std::max(1e-6, params_.odom_linear_noise * params_.odom_linear_noise);
    const double var_yaw = std::max(1e-6, params_.odom_angular_noise * params_.odom_angular_noise);
    odom_msg->pose.covariance[0] = odom_msg->pose.covariance[7] = var_xy;
    odom_msg->pose.covariance[35] = var_yaw;
    odom_msg->twist.covariance[0] = odom_msg->twist.covariance[7] = var_xy;
    odom_msg->twist.covariance[35] = var_yaw;
    nav_msgs::Odometry::Ptr truth_msg(new nav_msgs::Odometry);
    fill(*truth_msg, params_.world_frame, truth, v, w);
    odom_pub_.publish(odom_msg);
    truth_pub_.publish(truth_msg);
    if (params_.publish_tf)
      tf_->sendTransform(transform(params_.odom_frame, params_.base_frame, odom.x, odom.y, 0.0, odom.yaw, stamp));
  }

  SimulatorParams params_;
  std::unique_ptr<Simulator> sim_;
  std::mutex mutex_;  ///< guards sim_ between the stepping thread and the callbacks
  std::atomic<bool> running_{false};
  std::thread thread_;
  // Hand-over to the scan thread (parallel_scan).
  std::mutex scan_mutex_;
  std::condition_variable scan_cv_;
  bool scan_pending_{false};
  explorer_core::Pose2D scan_pose_;
  int64_t scan_ns_{0};
  std::thread scan_thread_;
  ros::Publisher clock_pub_, odom_pub_, truth_pub_, scan_pub_, contacts_pub_, contact_count_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer set_pose_srv_, reset_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;
};

}  // namespace explorer_sim

PLUGINLIB_EXPORT_CLASS(explorer_sim::SimulatorNodelet, nodelet::Nodelet)
