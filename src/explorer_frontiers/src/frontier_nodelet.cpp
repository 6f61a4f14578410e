// ROS interface of explorer_frontiers: map + tf in, ranked frontiers and RViz markers out.
//
//   subscribes  map (nav_msgs/OccupancyGrid; a map of the last one's geometry is updated only where
//               it changed)                             tf map_frame -> base_frame
//   publishes   ~frontiers (explorer_msgs/FrontierArray) ~markers (visualization_msgs/MarkerArray)
//   services    ~get_frontiers (explorer_msgs/GetFrontiers): ranked list for the robot's pose now
//               ~blacklist (explorer_msgs/BlacklistGoal): exclude (or clear) a region around a goal
//   params      FrontierParams keys (config/frontiers.yaml, robot_radius from the robot profile),
//               map_frame, base_frame, publish_cells
#include <explorer_msgs/BlacklistGoal.h>
#include <explorer_msgs/FrontierArray.h>
#include <explorer_msgs/GetFrontiers.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "explorer_frontiers/frontier_pipeline.h"
#include "explorer_ros/conversions.h"
#include "explorer_ros/tf_pose.h"

namespace explorer_frontiers
{
namespace
{
constexpr char kMapTopic[] = "map";
constexpr char kFrontiersTopic[] = "frontiers";
constexpr char kMarkersTopic[] = "markers";
constexpr char kGetFrontiersService[] = "get_frontiers";
constexpr char kBlacklistService[] = "blacklist";
/// The planner of stack.launch, beside this node: its narrow_safety_margin must be our inflation_margin.
constexpr char kPlannerMarginParam[] = "planner/narrow_safety_margin";

geometry_msgs::Point point(double x, double y, double z = 0.0)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

std_msgs::ColorRGBA colour(float r, float g, float b, float a = 1.0f)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

/// A distinct hue per cluster id (golden-angle steps), full saturation.
std_msgs::ColorRGBA clusterColour(uint32_t id)
{
  const double h = std::fmod(id * 0.618033988749895, 1.0) * 6.0;
  const float x = static_cast<float>(1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  switch (static_cast<int>(h))
  {
    case 0:
      return colour(1, x, 0);
    case 1:
      return colour(x, 1, 0);
    case 2:
      return colour(0, 1, x);
    case 3:
      return colour(0, x, 1);
    case 4:
      return colour(x, 0, 1);
    default:
      return colour(1, 0, x);
  }
}
}  // namespace

class FrontierNodelet : public nodelet::Nodelet
{
public:
  ~FrontierNodelet() override
  {
    // Services and subscribers stop before the pipeline they call into is destroyed.
    std::lock_guard<std::mutex> lock(mutex_);
    map_sub_.shutdown();
    get_srv_.shutdown();
    blacklist_srv_.shutdown();
  }

private:
  /// inflation_margin must equal the planner's narrow_safety_margin (a frontier is reachable when the
  /// planner can get there at all); both come from different files (frontiers.yaml, planner.yaml),
  /// so a planner beside us in the same namespace is checked at start-up. No planner: nothing to check.
  void checkPlannerMargin(ros::NodeHandle& nh, double inflation_margin)
  {
    const std::string key = nh.resolveName(kPlannerMarginParam);
    double planner_margin = 0.0;
    if (!nh.getParam(kPlannerMarginParam, planner_margin))
      return;
    if (std::abs(planner_margin - inflation_margin) > 1e-9)
      NODELET_ERROR("frontiers: inflation_margin %g (~inflation_margin, config/frontiers.yaml) differs from the "
                    "planner's narrow_safety_margin %g (%s, config/planner.yaml): they must be equal, or frontiers "
                    "are called reachable where the planner cannot go (or missed where it can)",
                    inflation_margin, planner_margin, key.c_str());
  }

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    FrontierParams p;
    p.load([&](const char* key, auto& field) { pnh.param(key, field, field); });
    std::string why;
    if (!p.validate(&why))
    {
      NODELET_FATAL("frontiers: refusing the parameters: %s", why.c_str());
      throw std::invalid_argument("frontiers: " + why);
    }
    FrontierNodeParams node;
    node.load([&](const char* key, auto& field) { pnh.param(key, field, field); });
    map_frame_ = node.map_frame;
    base_frame_ = node.base_frame;
    publish_cells_ = node.publish_cells;
    checkPlannerMargin(nh, p.inflation_margin);
    pipeline_ = std::make_unique<FrontierPipeline>(p);

    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
    frontiers_pub_ = pnh.advertise<explorer_msgs::FrontierArray>(kFrontiersTopic, 1, true);
    markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>(kMarkersTopic, 1);
    get_srv_ = pnh.advertiseService(kGetFrontiersService, &FrontierNodelet::onGetFrontiers, this);
    blacklist_srv_ = pnh.advertiseService(kBlacklistService, &FrontierNodelet::onBlacklist, this);
    map_sub_ = nh.subscribe(kMapTopic, 1, &FrontierNodelet::onMap, this);
    NODELET_INFO("frontiers: strategy %s, dilation %.3f m, %d-neighbourhood, frames %s -> %s", p.strategy.c_str(),
                 p.inflationRadius(), p.neighbourhood, map_frame_.c_str(), base_frame_.c_str());
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg)
  {
    const ros::WallTime t0 = ros::WallTime::now();
    explorer_core::OccupancyGrid grid;
    std::string error;
    if (!explorer_ros::fromRos(*msg, grid, error))
    {
      NODELET_WARN_THROTTLE(5.0, "frontiers: dropping map: %s", error.c_str());
      return;
    }
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_)
      NODELET_WARN_THROTTLE(30.0, "frontiers: map frame '%s' is not map_frame '%s'; using the map's",
                            msg->header.frame_id.c_str(), map_frame_.c_str());
    std::lock_guard<std::mutex> lock(mutex_);
    map_header_ = msg->header;
    if (map_header_.frame_id.empty())
      map_header_.frame_id = map_frame_;
    // Same size, resolution and origin as the last map: only the region that changed is redone
    // (the result equals a full detection); otherwise (the map grew or moved) a full detection.
    const ros::WallTime t_map = ros::WallTime::now();
    if (!pipeline_->setMap(std::move(grid), error))
    {
      NODELET_WARN_THROTTLE(5.0, "frontiers: dropping map: %s", error.c_str());
      return;
    }
    NODELET_DEBUG("frontiers: %s detection on a %dx%d map: %zu frontier cells, %zu clusters, %.2f ms",
                  pipeline_->lastSetMapIncremental() ? "incremental" : "full", msg->info.width, msg->info.height,
                  pipeline_->frontierCellCount(), pipeline_->clusters().size(),
                  (ros::WallTime::now() - t_map).toSec() * 1e3);
    explorer_msgs::FrontierArray out;
    if (!computeLocked(out, error))
      NODELET_WARN_THROTTLE(5.0, "%s", error.c_str());
    out.compute_time = (ros::WallTime::now() - t0).toSec();
    frontiers_pub_.publish(out);
    if (markers_pub_.getNumSubscribers() > 0)
      publishMarkers(out);
  }

  /// Tells the blacklist the time, and says so when it went back (`rosbag play -l` looping, a
  /// simulator reset): its entries keep the time they had left. Caller holds mutex_.
  void followClock(double now)
  {
    const double back = pipeline_->selector().blacklist().followClock(now);
    if (back > 0.0)
      NODELET_WARN("frontiers: time jumped back %.1f s, to %.1f s: the %zu blacklist entries keep the time they had left",
                   back, now, pipeline_->selector().blacklist().entries().size());
  }

  /// Reachability and selection for the current tf pose. False (with error) when there is no
  /// usable pose or map; `out` then holds the clusters, all unreachable.
  bool computeLocked(explorer_msgs::FrontierArray& out, std::string& error)
  {
    const ros::WallTime t0 = ros::WallTime::now();
    explorer_core::Pose2D robot;
    const bool have_pose =
        explorer_ros::lookupPose2D(tf_buffer_, map_header_.frame_id, base_frame_, ros::Time(0), robot, error);
    if (!have_pose)
      robot.x = robot.y = robot.yaw = std::numeric_limits<double>::quiet_NaN();
    const double now = ros::Time::now().toSec();
    followClock(now);
    const FrontierResult r = pipeline_->update(robot, now);
    toMsg(r, out);
    out.compute_time = (ros::WallTime::now() - t0).toSec();
    if (!have_pose)
    {
      error = "frontiers: no robot pose: " + error;
      return false;
    }
    if (r.status != ReachStatus::kOk)
    {
      error = r.message;
      return false;
    }
    return true;
  }

  void toMsg(const FrontierResult& r, explorer_msgs::FrontierArray& out) const
  {
    const explorer_core::GridGeometry& g = pipeline_->grid().geometry;
    out.header.frame_id = map_header_.frame_id;
    out.header.stamp = map_header_.stamp;
    out.selected = r.selected;
    out.strategy = pipeline_->params().strategy;
    out.frontier_cells = static_cast<uint32_t>(r.frontier_cells);
    out.reachable_area =
        r.reachable_cells > 0 ? static_cast<double>(r.reachable_cells) * g.resolution * g.resolution : -1.0;
    out.frontiers.clear();
    out.frontiers.reserve(r.frontiers.size());
    for (const Frontier& f : r.frontiers)
    {
      explorer_msgs::Frontier m;
      m.id = f.id;
      m.viewpoint = explorer_ros::toRos(f.viewpoint);
      m.centroid = point(f.centroid_x, f.centroid_y);
      m.size = static_cast<uint32_t>(f.size());
      m.length = f.size() * g.resolution;
      m.information_gain = f.information_gain;
      m.path_distance = f.path_distance;
      m.heading_change = f.heading_change;
      m.cost = f.reachable ? f.cost : std::numeric_limits<double>::infinity();
      m.reachable = f.reachable;
      m.blacklisted = f.blacklisted;
      if (publish_cells_)
        for (const explorer_core::Cell& c : f.cells)
          m.cells.push_back(point(g.cellCenterX(c.x), g.cellCenterY(c.y)));
      out.frontiers.push_back(std::move(m));
    }
  }

  void publishMarkers(const explorer_msgs::FrontierArray& fa)
  {
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(clear);
    visualization_msgs::Marker base;
    base.header = fa.header;
    base.pose.orientation.w = 1.0;
    base.action = visualization_msgs::Marker::ADD;
    const explorer_core::GridGeometry& g = pipeline_->grid().geometry;

    visualization_msgs::Marker cells = base;  // every frontier cell, coloured by cluster
    cells.ns = "cells";
    cells.type = visualization_msgs::Marker::POINTS;
    cells.scale.x = cells.scale.y = g.resolution;
    const std::vector<Frontier>& clusters = pipeline_->clusters();
    for (const Frontier& f : clusters)
      for (const explorer_core::Cell& c : f.cells)
      {
        cells.points.push_back(point(g.cellCenterX(c.x), g.cellCenterY(c.y)));
        cells.colors.push_back(clusterColour(f.id));
      }
    if (!cells.points.empty())
      ma.markers.push_back(cells);

    int id = 0;
    for (std::size_t i = 0; i < fa.frontiers.size(); ++i)
    {
      const explorer_msgs::Frontier& f = fa.frontiers[i];
      const bool chosen = static_cast<int>(i) == fa.selected;
      visualization_msgs::Marker vp = base;  // viewpoint arrow: green reachable, red blacklisted, grey not
      vp.ns = chosen ? "goal" : "viewpoints";
      vp.id = id++;
      vp.type = visualization_msgs::Marker::ARROW;
      vp.pose = f.viewpoint;
      vp.scale.x = chosen ? 0.6 : 0.3;
      vp.scale.y = vp.scale.z = chosen ? 0.12 : 0.06;
      vp.color = chosen ? colour(0, 0.4f, 1) : (f.blacklisted ? colour(1, 0, 0) : (f.reachable ? colour(0, 0.8f, 0) : colour(0.5f, 0.5f, 0.5f)));
      ma.markers.push_back(vp);
      if (!f.reachable)
        continue;
      visualization_msgs::Marker label = base;  // cost label above the viewpoint
      label.ns = "costs";
      label.id = id++;
      label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      label.pose.position = point(f.viewpoint.position.x, f.viewpoint.position.y, 0.3);
      label.scale.z = 0.2;
      label.color = colour(1, 1, 1);
      char text[32];
      std::snprintf(text, sizeof(text), "%.2f", f.cost);
      label.text = text;
      ma.markers.push_back(label);
    }
    markers_pub_.publish(ma);
  }

  bool onGetFrontiers(explorer_msgs::GetFrontiers::Request&, explorer_msgs::GetFrontiers::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pipeline_->hasMap())
    {
      res.success = false;
      res.message = "frontiers: no valid map yet";
      return true;
    }
    std::string error;
    res.success = computeLocked(res.frontiers, error);
    res.message = res.success ? "ok" : error;
    return true;
  }

  bool onBlacklist(explorer_msgs::BlacklistGoal::Request& req, explorer_msgs::BlacklistGoal::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Blacklist& bl = pipeline_->selector().blacklist();
    const double x = req.position.x, y = req.position.y;
    if (req.clear)
    {
      if (req.radius > 0.0 && std::isfinite(x) && std::isfinite(y))
        bl.removeNear(x, y, req.radius);
      else
        bl.clear();
      res.success = true;
      res.message = "cleared";
      return true;
    }
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(req.radius) || req.radius <= 0.0 ||
        !std::isfinite(req.duration))
    {
      res.success = false;
      res.message = "frontiers: blacklist entry (" + std::to_string(x) + ", " + std::to_string(y) + ") radius " +
                    std::to_string(req.radius) + " duration " + std::to_string(req.duration) + " is not valid";
      NODELET_WARN_THROTTLE(5.0, "%s", res.message.c_str());
      return true;
    }
    const double now = ros::Time::now().toSec();
    followClock(now);
    bl.add(x, y, req.radius, req.duration, now);
    // The blacklisted goal must not stay selected through hysteresis.
    pipeline_->selector().resetHysteresis();
    res.success = true;
    res.message = "blacklisted";
    if (req.duration > 0.0)
      NODELET_INFO("frontiers: blacklisted %.2f m around (%.2f, %.2f) for %.0f s", req.radius, x, y, req.duration);
    else
      NODELET_INFO("frontiers: blacklisted %.2f m around (%.2f, %.2f) for ever", req.radius, x, y);
    return true;
  }

  std::mutex mutex_;
  std::unique_ptr<FrontierPipeline> pipeline_;
  std::string map_frame_, base_frame_;
  bool publish_cells_{false};
  std_msgs::Header map_header_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber map_sub_;
  ros::Publisher frontiers_pub_, markers_pub_;
  ros::ServiceServer get_srv_, blacklist_srv_;
};

}  // namespace explorer_frontiers

PLUGINLIB_EXPORT_CLASS(explorer_frontiers::FrontierNodelet, nodelet::Nodelet)
