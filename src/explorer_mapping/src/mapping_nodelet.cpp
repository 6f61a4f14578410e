// ROS interface of the log-odds mapper: scan + tf in, latched map out, map -> odom, ~save_map.
// With scan_matching each scan is matched against the map first and map -> odom is the correction.
#include <explorer_msgs/SaveMap.h>
#include <geometry_msgs/TransformStamped.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "explorer_core/map_io.h"
#include "explorer_core/results_io.h"
#include "explorer_mapping/log_odds_mapper.h"
#include "explorer_mapping/matching_mapper.h"
#include "explorer_mapping/node_params.h"
#include "explorer_ros/conversions.h"
#include "explorer_ros/tf_pose.h"

namespace explorer_mapping
{
namespace
{
constexpr char kScanTopic[] = "scan";
constexpr char kMapTopic[] = "map";
constexpr char kMetadataTopic[] = "map_metadata";
constexpr char kSaveService[] = "save_map";
constexpr char kResetService[] = "reset";
constexpr double kWarnPeriod = 5.0;  // [s] between repeated warnings
}  // namespace

class MappingNodelet : public nodelet::Nodelet
{
public:
  ~MappingNodelet() override
  {
    timer_.stop();
    tf_timer_.stop();
    filter_.reset();  // before the subscriber and the buffer it refers to
    scan_sub_.unsubscribe();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    MapperParams mp;
    ScanMatcherParams smp;
    MotionFilterParams mfp;
    auto get = [&](const char* key, auto& v) { pnh.param(key, v, v); };
    readParams(get, mp);
    readParams(get, smp);
    readParams(get, mfp);
    readParams(get, params_);
    std::string why;
    if (!params_.validate(&why))
    {
      NODELET_FATAL("mapping: %s", why.c_str());
      throw std::invalid_argument("mapping: " + why);
    }
    try
    {
      if (params_.scan_matching)
      {
        matching_ = std::make_unique<MatchingMapper>(mp, smp, mfp);
        mapper_ = &matching_->mapper();
      }
      else
      {
        plain_mapper_ = std::make_unique<LogOddsMapper>(mp);
        mapper_ = plain_mapper_.get();
      }
    }
    catch (const std::invalid_argument& e)
    {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    pose_frame_ = params_.publish_map_to_odom ? params_.odom_frame : params_.map_frame;
    if (!params_.resume_dir.empty())
      resumeFrom(params_.resume_dir);

    tf_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    if (params_.scan_matching)
    {
      broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
      tf_timer_ = nh.createTimer(ros::Duration(1.0 / params_.map_to_odom_rate), &MappingNodelet::tfTimer, this);
    }
    else if (params_.publish_map_to_odom)
    {
      static_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = params_.map_frame;
      t.child_frame_id = params_.odom_frame;
      t.transform.translation.x = correction_.x;  // identity, unless resumed
      t.transform.translation.y = correction_.y;
      t.transform.rotation.z = std::sin(0.5 * correction_.yaw);
      t.transform.rotation.w = std::cos(0.5 * correction_.yaw);
      static_broadcaster_->sendTransform(t);
    }

    map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>(kMapTopic, 1, true);
    metadata_pub_ = nh.advertise<nav_msgs::MapMetaData>(kMetadataTopic, 1, true);
    save_srv_ = pnh.advertiseService(kSaveService, &MappingNodelet::saveMap, this);
    reset_srv_ = pnh.advertiseService(kResetService, &MappingNodelet::resetMap, this);

    // The filter holds each scan until tf can place its frame in pose_frame_ at the scan's stamp,
    // which is what makes bag playback (tf slightly behind the scans) work.
    scan_sub_.subscribe(nh, kScanTopic, static_cast<uint32_t>(params_.scan_queue_size));
    scan_sub_.registerCallback(&MappingNodelet::checkScanFrame, this);
    filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::LaserScan>>(
        scan_sub_, *tf_, pose_frame_, static_cast<uint32_t>(params_.scan_queue_size), nh);
    filter_->registerCallback(&MappingNodelet::scanCallback, this);
    filter_->registerFailureCallback(
        [this](const sensor_msgs::LaserScan::ConstPtr& m, tf2_ros::FilterFailureReason r) { tfFailure(m, r); });
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.map_rate), &MappingNodelet::publishTimer, this);

    const auto& g = mapper_->geometry();
    NODELET_INFO("mapping: %s map %s, laser pose from %s, %s map -> %s, publishing %s at %.1f Hz",
                 mp.grow ? "growing" : "fixed", g.describe().c_str(), pose_frame_.c_str(),
                 params_.scan_matching ? "scan matching, correcting" :
                                         (params_.publish_map_to_odom ? "publishing identity" : "expecting"),
                 params_.odom_frame.c_str(), map_pub_.getTopic().c_str(), params_.map_rate);
    if (params_.scan_matching)
      NODELET_INFO("mapping: scan matching +-%.2f m, +-%.3f rad, %d levels, min score %.2f; motion filter %.2f m, "
                   "%.2f rad, %.1f s; map -> odom at %.1f Hz, %.2f s ahead",
                   smp.linear_window, smp.angular_window, smp.levels, smp.min_score, mfp.min_translation,
                   mfp.min_rotation, mfp.max_interval, params_.map_to_odom_rate, params_.transform_tolerance);
  }

  /**
   * A resumed exploration: the saved map of `dir` becomes the prior, and map -> odom starts at the
   * last pose of its path (the robot has not moved since, and its odometry restarted at zero).
   * What cannot be read is named, and the mapper starts empty instead: it keeps running.
   */
  void resumeFrom(const std::string& dir)
  {
    explorer_core::LoadedMap prior;
    explorer_core::TimedPose last;
    std::string error;
    long long dropped = 0;
    if (!explorer_core::loadMap(dir + "/map.yaml", prior, error) ||
        !explorer_core::readResumePose(dir, last, error) || !mapper_->loadPrior(prior.grid, &error, &dropped))
    {
      NODELET_ERROR("mapping: cannot resume from '%s': %s; starting with an empty map and map -> odom identity",
                    dir.c_str(), error.c_str());
      return;
    }
    correction_ = last.pose;
    changed_ = true;  // the prior is published at once, before any scan
    if (matching_)
      matching_->setCorrection(last.pose);
    const std::string lost = dropped > 0 ? ", " + std::to_string(dropped) + " cells beyond the bounds dropped" : "";
    NODELET_INFO("mapping: resumed from '%s': prior map %s%s; map -> odom starts at the last pose (%.2f, %.2f, "
                 "%.2f rad) of %.1f s",
                 dir.c_str(), prior.grid.geometry.describe().c_str(), lost.c_str(), last.pose.x, last.pose.y,
                 last.pose.yaw, last.time);
  }

  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    scan_.angle_min = msg->angle_min;
    scan_.angle_max = msg->angle_max;
    scan_.angle_increment = msg->angle_increment;
    scan_.range_min = msg->range_min;
    scan_.range_max = msg->range_max;
    scan_.ranges.assign(msg->ranges.begin(), msg->ranges.end());
    std::string why;
    if (!checkScan(scan_, &why))
    {
      NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: dropping scan from '%s' at %.3f: %s", msg->header.frame_id.c_str(),
                            msg->header.stamp.toSec(), why.c_str());
      return;
    }
    explorer_core::Pose2D pose;
    if (!explorer_ros::lookupPose2D(*tf_, pose_frame_, msg->header.frame_id, msg->header.stamp, pose, why))
    {
      NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: dropping scan at %.3f: %s", msg->header.stamp.toSec(), why.c_str());
      return;
    }
    IntegrationStats stats;
    std::string grown;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (msg->header.stamp < last_stamp_)
        NODELET_WARN_THROTTLE(kWarnPeriod,
                              "mapping: scan stamp %.3f is older than the last one %.3f (time jumped back: a bag "
                              "loop or a restart?); the map is kept and the scan integrated",
                              msg->header.stamp.toSec(), last_stamp_.toSec());
      if (matching_)
      {
        const ScanUpdate u = matching_->addScan(msg->header.stamp.toSec(), pose, scan_);
        if (u.outcome == ScanUpdate::Outcome::kInvalid)
        {
          NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: dropping scan at %.3f: %s", msg->header.stamp.toSec(),
                                u.why.c_str());
          return;
        }
        if (u.outcome == ScanUpdate::Outcome::kFiltered)
          return;
        stats = u.stats;
        correction_ = matching_->correction();
        ++match_counts_[static_cast<int>(u.match.status)];
        if (u.match.status == MatchStatus::kTooFewPoints || u.match.status == MatchStatus::kInvalidInput)
          NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: scan at %.3f not matched (%s: %s), integrated at odometry",
                                msg->header.stamp.toSec(), toString(u.match.status), u.match.why.c_str());
        NODELET_INFO_THROTTLE(30.0,
                              "mapping: scan matching: %ld matched, %ld low score, %ld too few points; last score "
                              "%.2f, map -> odom (%.3f, %.3f, %.4f)",
                              match_counts_[0], match_counts_[1], match_counts_[2], u.match.score, correction_.x,
                              correction_.y, correction_.yaw);
      }
      else  // the laser pose in odom, placed in the map by the static map -> odom (identity unless resumed)
        stats = mapper_->integrate(params_.publish_map_to_odom ? explorer_core::compose(correction_, pose) : pose,
                                   scan_);
      last_stamp_ = msg->header.stamp;
      changed_ = true;
      if (stats.grew)
        grown = mapper_->geometry().describe();
    }
    if (matching_)
      publishCorrection();
    if (stats.grew)
      NODELET_INFO("mapping: map grew to %s", grown.c_str());
    if (stats.clipped)
      NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: beams from (%.2f, %.2f) leave the map bounds and were cut", pose.x,
                            pose.y);
    if (stats.hits + stats.truncated + stats.no_return_cleared == 0)
      NODELET_WARN_THROTTLE(kWarnPeriod,
                            "mapping: scan at %.3f has no usable beam (%d NaN or below range_min %.3f, %d without "
                            "return)",
                            msg->header.stamp.toSec(), stats.invalid, msg->range_min, stats.no_return_skipped);
  }

  // The filter holds a scan until tf can place its frame; one in a frame that tf has never heard
  // of would wait there silently. Said here, as each scan arrives.
  void checkScanFrame(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    if (!tf_->_frameExists(pose_frame_))
      return;
    // At start-up the robot's static transforms can come a moment after odometry: no warning
    // within 2 s of the first scan that found pose_frame_ in tf.
    const ros::WallTime now = ros::WallTime::now();
    if (tf_known_since_.isZero())
      tf_known_since_ = now;
    const std::string& frame = msg->header.frame_id;
    if (frame.empty() || tf_->_frameExists(frame) || (now - tf_known_since_).toSec() < 2.0)
      return;
    NODELET_WARN_THROTTLE(kWarnPeriod,
                          "mapping: scan at %.3f is in frame '%s', which tf has never heard of (it knows '%s'): "
                          "held until a transform to it arrives, and never integrated without one",
                          msg->header.stamp.toSec(), frame.c_str(), pose_frame_.c_str());
  }

  void tfFailure(const sensor_msgs::LaserScan::ConstPtr& msg, tf2_ros::FilterFailureReason reason)
  {
    const char* what = reason == tf2_ros::filter_failure_reasons::OutTheBack ?
                           "older than the tf buffer" :
                           (reason == tf2_ros::filter_failure_reasons::EmptyFrameID ? "empty frame_id" :
                                                                                      "tf not available in time");
    NODELET_WARN_THROTTLE(kWarnPeriod, "mapping: dropping scan at %.3f: no transform %s -> '%s' (%s)",
                          msg->header.stamp.toSec(), pose_frame_.c_str(), msg->header.frame_id.c_str(), what);
  }

  void publishTimer(const ros::TimerEvent&)
  {
    auto map = boost::make_shared<nav_msgs::OccupancyGrid>();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!changed_)
        return;
      mapper_->exportInto(grid_);
      changed_ = false;
      explorer_ros::toRos(grid_, *map);
      map->header.stamp = last_stamp_;
    }
    map->header.frame_id = params_.map_frame;
    map->info.map_load_time = map->header.stamp;
    map_pub_.publish(nav_msgs::OccupancyGrid::ConstPtr(map));
    metadata_pub_.publish(map->info);
  }

  // map -> odom from the current correction, stamped ahead (transform_tolerance) as gmapping does.
  void publishCorrection()
  {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now() + ros::Duration(params_.transform_tolerance);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The timer and a scan in the same instant of sim time would repeat a stamp (TF_REPEATED_DATA).
      if (t.header.stamp + ros::Duration(1.0) < last_tf_stamp_)
        last_tf_stamp_ = ros::Time();  // the clock went back (bag loop, restarted simulator)
      if (t.header.stamp <= last_tf_stamp_)
        return;
      last_tf_stamp_ = t.header.stamp;
      t.transform.translation.x = correction_.x;
      t.transform.translation.y = correction_.y;
      t.transform.rotation.z = std::sin(0.5 * correction_.yaw);
      t.transform.rotation.w = std::cos(0.5 * correction_.yaw);
    }
    t.header.frame_id = params_.map_frame;
    t.child_frame_id = params_.odom_frame;
    broadcaster_->sendTransform(t);
  }

  void tfTimer(const ros::TimerEvent&) { publishCorrection(); }

  /// ~reset: forgets the map (back to the initial bounds, all unknown) and, with scan matching, the
  /// correction, as for a new exploration (the simulator reset, scripts/bench soak). A static
  /// map -> odom stays as it was sent.
  bool resetMap(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (matching_)
      {
        matching_->reset();
        correction_ = matching_->correction();
      }
      else
        mapper_->reset();
      changed_ = true;
    }
    res.success = true;
    res.message = "map reset to " + mapper_->geometry().describe();
    NODELET_INFO("mapping: %s", res.message.c_str());
    return true;
  }

  bool saveMap(explorer_msgs::SaveMap::Request& req, explorer_msgs::SaveMap::Response& res)
  {
    const std::string path = req.path.empty() ? params_.save_path : req.path;
    explorer_core::OccupancyGrid grid;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      mapper_->exportInto(grid_);
      changed_ = true;  // the dirty box is spent; make the next timer publish anyway
      grid = grid_;
    }
    std::string error;
    res.success = explorer_core::saveMap(grid, path, explorer_core::OccupancyThresholds{}, error);
    res.message = res.success ? "saved " + path + ".pgm and " + path + ".yaml (" + grid.geometry.describe() + ")" :
                                error;
    if (res.success)
      NODELET_INFO("mapping: %s", res.message.c_str());
    else
      NODELET_ERROR("mapping: saving the map to %s failed: %s", path.c_str(), error.c_str());
    return true;
  }

  MappingNodeParams params_;
  std::string pose_frame_;
  std::mutex mutex_;  // guards *mapper_, grid_, changed_, last_stamp_, correction_, last_tf_stamp_
  std::unique_ptr<LogOddsMapper> plain_mapper_;  // scan_matching false
  std::unique_ptr<MatchingMapper> matching_;     // scan_matching true
  LogOddsMapper* mapper_{nullptr};               // the map of either
  explorer_core::Pose2D correction_;             // map <- odom (identity without scan matching)
  long match_counts_[4]{0, 0, 0, 0};             // per MatchStatus
  explorer_core::OccupancyGrid grid_;  // last export, updated in its dirty box only
  bool changed_{false};
  ros::Time last_stamp_;
  ros::Time last_tf_stamp_;  // of the last map -> odom sent
  RangeScan scan_;  // scratch, used by the scan callback only (the filter delivers one at a time)

  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_broadcaster_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  ros::WallTime tf_known_since_;  ///< first scan with pose_frame_ known to tf (checkScanFrame)
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::LaserScan>> filter_;
  ros::Publisher map_pub_;
  ros::Publisher metadata_pub_;
  ros::ServiceServer save_srv_, reset_srv_;
  ros::Timer timer_;
  ros::Timer tf_timer_;
};

}  // namespace explorer_mapping

PLUGINLIB_EXPORT_CLASS(explorer_mapping::MappingNodelet, nodelet::Nodelet)
