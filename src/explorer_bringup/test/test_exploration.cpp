// Whole-system rostest: the exploration launched by a .test file (explore_sim.launch, possibly with
// faults injected in the simulator) is watched from the outside, as a user would: its latched
// /explorer/done, its status, the collision counter and the results folder it writes. The world
// file is the ground truth the saved map is scored against.
//
// Private parameters (set by each .test file):
//   world              the simulator's world YAML (the ground truth)
//   start_x, start_y   the robot's start [m]
//   results_dir        where the launch writes its results
//   expect_done        true: wait for /explorer/done and check the outcome and the results folder;
//                      false: watch for watch_time [sim s] and check progress only
//   expected_outcomes  comma-separated outcomes accepted in done (default "complete")
//   min_coverage       fraction of the reachable free area (see reachableFree) that the saved map
//                      must know as free (done mode)
//   robot_radius       [m] for the reachable free area
//   max_sim_time       [s] the exploration must end within this much sim time (done mode)
//   min_sim_time       [s] ... and last at least this long (the faults injected are over by then)
//   watch_time         [sim s] how long to watch in progress mode
//   min_distance       [m] the robot must have travelled at least this far
//   min_known_growth   [m2] the known area must have grown by this much after grow_after [sim s]
//   grow_after         [sim s] since the exploration started
//   expect_return      true: the robot ended back at its start (return_to_start)
//   expect_unreachable_frontier  true: the last FrontierArray must hold an unreachable frontier
//   wall_timeout       [s] of wall time before the test gives up
//   teleop_at, teleop_duration  [sim s] from teleop_at s of exploration on, the test node turns the
//                      robot through /cmd_vel for teleop_duration s, as an operator with a teleop
//                      node would: the explorer must pause rather than fight (no command from the
//                      stack meanwhile), then resume and end as expected (0: no teleop)
//   expect_controller_message  text that some /controller/status message must hold (a fault the
//                      controller must have reported; empty: none asked)
//   max_pose_error     [m] bound on the RMS distance between path.csv (where the stack believed the
//                      robot was, tf map -> base_footprint) and the simulator's ground truth
//                      (/base_pose_ground_truth, interpolated at each pose's stamp): the pose
//                      estimate under odometry noise (0: not checked)
#include <explorer_msgs/ControllerStatus.h>
#include <explorer_msgs/ExplorationStatus.h>
#include <explorer_msgs/FrontierArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "explorer_core/inflation.h"
#include "explorer_core/map_io.h"
#include "explorer_core/results_io.h"

namespace
{
struct Watch
{
  std::vector<explorer_msgs::ExplorationStatus> statuses;
  bool done{false};
  explorer_msgs::ExplorationStatus done_msg;
  unsigned contacts{0};
  explorer_msgs::FrontierArray frontiers;
  /// Ground truth (stamp [s], x, y), every kTruthEvery-th message, with max_pose_error only.
  std::vector<std::array<double, 3>> truth;
  unsigned truth_messages{0};
  /// The stamp at which the exploration's elapsed time (path.csv's clock) was 0, from a status once
  /// it has started (stamp and elapsed time are taken at the same instant); NaN until then.
  double elapsed_origin{std::numeric_limits<double>::quiet_NaN()};
};

/// Simulator ground-truth messages (odom_rate 50 Hz) per sample kept: 5 Hz.
constexpr unsigned kTruthEvery = 10;

/// RMS and maximum distance between `path` (elapsed time since `origin`) and `truth` (stamp, x, y;
/// time-ordered), linearly interpolated at each pose's stamp; poses outside the truth's span are
/// skipped. False when no pose could be compared.
bool poseError(const std::vector<explorer_core::TimedPose>& path, const std::vector<std::array<double, 3>>& truth,
               double origin, double* rms, double* max_error, std::size_t* compared)
{
  double sum = 0.0;
  *max_error = 0.0;
  *compared = 0;
  std::size_t j = 0;
  for (const auto& p : path)
  {
    const double t = origin + p.time;
    if (truth.size() < 2 || t < truth.front()[0] || t > truth.back()[0])
      continue;
    while (j + 2 < truth.size() && truth[j + 1][0] < t)
      ++j;
    const auto& a = truth[j];
    const auto& b = truth[j + 1];
    const double f = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 0.0;
    const double e = std::hypot(p.pose.x - (a[1] + f * (b[1] - a[1])), p.pose.y - (a[2] + f * (b[2] - a[2])));
    sum += e * e;
    *max_error = std::max(*max_error, e);
    ++*compared;
  }
  if (*compared == 0)
    return false;
  *rms = std::sqrt(sum / static_cast<double>(*compared));
  return true;
}

std::string param(const std::string& name, const std::string& fallback)
{
  std::string v;
  return ros::param::get("~" + name, v) ? v : fallback;
}

double param(const std::string& name, double fallback)
{
  double v = fallback;
  ros::param::get("~" + name, v);
  return v;
}

/// A boolean parameter (roslaunch turns value="true" into a bool; a string "true" is accepted too).
bool flag(const std::string& name, bool fallback)
{
  bool b = fallback;
  if (ros::param::get("~" + name, b))
    return b;
  std::string v;
  if (ros::param::get("~" + name, v))
    return v == "true";
  return fallback;
}

/// The test's start, to tell this run's results from an earlier run's in the same folder.
const std::time_t kTestStart = std::time(nullptr);

/// Written (non-empty) since the test started.
bool freshFile(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && st.st_size > 0 && st.st_mtime >= kTestStart;
}

/// The world's reachable free area: the free cells that the robot's footprint covers at some pose
/// it can drive to from the start (centres with clearance >= robot_radius, 8-connected to the start
/// cell). Closed rooms, and rooms behind gaps narrower than the robot, are excluded.
cv::Mat reachableFree(const explorer_core::OccupancyGrid& world, double x, double y, double robot_radius,
                      long* count)
{
  const explorer_core::OccupancyThresholds th;
  const auto& g = world.geometry;
  const cv::Mat obstacles = explorer_core::obstacleMask(world, th, true);
  const cv::Mat clear = ~explorer_core::inflate(obstacles, robot_radius, g.resolution);
  *count = 0;
  const auto start = g.worldToCell(x, y);
  if (!g.contains(start) || !clear.at<uint8_t>(start.y, start.x))
    return cv::Mat::zeros(g.height, g.width, CV_8U);
  // The 8-connected component of clear cells holding the start.
  cv::Mat component = clear.clone();
  cv::floodFill(component, cv::Point(start.x, start.y), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 8);
  const cv::Mat centres = component == 128;
  // Under the footprint of a reachable centre, and free in the world.
  const cv::Mat footprint = explorer_core::inflate(centres, robot_radius, g.resolution);
  cv::Mat reachable = footprint & ~obstacles;
  *count = cv::countNonZero(reachable);
  return reachable;
}

class ExplorationTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ros::NodeHandle nh;
    done_sub_ = nh.subscribe<explorer_msgs::ExplorationStatus>(
        "/explorer/done", 1, [this](const explorer_msgs::ExplorationStatus::ConstPtr& m) {
          w_.done = true;
          w_.done_msg = *m;
        });
    status_sub_ = nh.subscribe<explorer_msgs::ExplorationStatus>(
        "/explorer/status", 100,
        [this](const explorer_msgs::ExplorationStatus::ConstPtr& m) {
          if (m->elapsed_time > 0.0)  // elapsed stays 0 before the start (waiting for the map)
            w_.elapsed_origin = m->header.stamp.toSec() - m->elapsed_time;
          w_.statuses.push_back(*m);
          paused_during_teleop_ = paused_during_teleop_ || (teleopActive(m->header.stamp) &&
                                                            m->state == explorer_msgs::ExplorationStatus::PAUSED);
        });
    frontier_sub_ = nh.subscribe<explorer_msgs::FrontierArray>(
        "/frontiers/frontiers", 1, [this](const explorer_msgs::FrontierArray::ConstPtr& m) { w_.frontiers = *m; });
    contact_sub_ = nh.subscribe<std_msgs::UInt32>("/sim/contact_count", 10,
                                                  [this](const std_msgs::UInt32::ConstPtr& m) { w_.contacts = m->data; });
    expected_message_ = param("expect_controller_message", std::string());
    if (!expected_message_.empty())
      controller_sub_ = nh.subscribe<explorer_msgs::ControllerStatus>(
          "/controller/status", 100, [this](const explorer_msgs::ControllerStatus::ConstPtr& m) {
            if (m->message.find(expected_message_) != std::string::npos && controller_message_.empty())
              controller_message_ = m->message;
          });
    max_pose_error_ = param("max_pose_error", 0.0);
    if (max_pose_error_ > 0.0)
      truth_sub_ = nh.subscribe<nav_msgs::Odometry>(
          "/base_pose_ground_truth", 100, [this](const nav_msgs::Odometry::ConstPtr& m) {
            if (w_.truth_messages++ % kTruthEvery == 0)
              w_.truth.push_back({ m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y });
          });
    teleop_at_ = param("teleop_at", 0.0);
    teleop_duration_ = param("teleop_duration", 0.0);
    if (teleop_duration_ > 0.0)
    {
      teleop_pub_ = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
      cmd_sub_ = nh.subscribe("/cmd_vel", 100, &ExplorationTest::onCmd, this);
    }
  }

  /// The stack's commands (anyone's but this node's) while the teleop stand-in drives.
  void onCmd(const ros::MessageEvent<geometry_msgs::Twist const>& event)
  {
    if (event.getPublisherName() == ros::this_node::getName() || teleop_start_.isZero())
      return;
    const ros::Time now = ros::Time::now();
    if (teleopActive(now - ros::Duration(0.5)) && teleopActive(now))
      ++stack_cmds_during_teleop_;
  }

  /// The teleop stand-in: turns the robot in place from teleop_at for teleop_duration [sim s].
  void teleopStep()
  {
    if (!(teleop_duration_ > 0.0) || w_.statuses.empty())
      return;
    const ros::Time now = ros::Time::now();
    if (teleop_start_.isZero())
    {
      if (w_.statuses.back().elapsed_time < teleop_at_ || w_.done)
        return;
      teleop_start_ = now;
      std::printf("[exploration test] teleop from %.1f s of exploration for %.1f s\n",
                  w_.statuses.back().elapsed_time, teleop_duration_);
    }
    if (now > teleop_start_ + ros::Duration(teleop_duration_))
      return;
    geometry_msgs::Twist turn;
    turn.angular.z = 0.5;
    teleop_pub_.publish(turn);
  }

  /// Whether `t` lies in the teleop window (once it has begun).
  bool teleopActive(const ros::Time& t) const
  {
    return !teleop_start_.isZero() && t >= teleop_start_ && t <= teleop_start_ + ros::Duration(teleop_duration_);
  }

  /// Spins until `until()` holds or wall_timeout passes; false on timeout.
  template <typename F>
  bool spinUntil(F until, double wall_timeout)
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < deadline)
    {
      ros::spinOnce();
      teleopStep();
      if (until())
        return true;
      ros::WallDuration(teleop_duration_ > 0.0 ? 0.01 : 0.05).sleep();
    }
    return false;
  }

  /// Known area at the first status at or after `t` [s of exploration]; -1 if none.
  double knownAt(double t) const
  {
    for (const auto& s : w_.statuses)
      if (s.elapsed_time >= t)
        return s.known_area;
    return -1.0;
  }

  Watch w_;
  ros::Subscriber done_sub_, status_sub_, frontier_sub_, contact_sub_, cmd_sub_, controller_sub_, truth_sub_;
  std::string expected_message_, controller_message_;
  ros::Publisher teleop_pub_;
  double teleop_at_{0.0}, teleop_duration_{0.0};
  double max_pose_error_{0.0};
  ros::Time teleop_start_;
  unsigned stack_cmds_during_teleop_{0};
  bool paused_during_teleop_{false};
};

TEST_F(ExplorationTest, ExploresAsExpected)
{
  const std::string world_yaml = param("world", std::string());
  const std::string results = param("results_dir", std::string());
  const bool expect_done = flag("expect_done", true);
  const double wall_timeout = param("wall_timeout", 600.0);
  ASSERT_FALSE(world_yaml.empty()) << "~world not set";
  ASSERT_FALSE(results.empty()) << "~results_dir not set";

  if (!expect_done)
  {
    // Progress mode: the loop must keep working (and not end) for watch_time.
    const double watch_time = param("watch_time", 120.0);
    ASSERT_TRUE(spinUntil(
        [&] { return w_.done || (!w_.statuses.empty() && w_.statuses.back().elapsed_time >= watch_time); },
        wall_timeout))
        << "no status reached " << watch_time << " s of exploration within " << wall_timeout << " s of wall time";
    const auto& last = w_.statuses.back();
    if (w_.done)
      ADD_FAILURE() << "the exploration ended early: " << w_.done_msg.outcome << " after " << w_.done_msg.elapsed_time
                    << " s";
    EXPECT_NE(last.state, explorer_msgs::ExplorationStatus::FAILED);
    EXPECT_GE(last.distance_travelled, param("min_distance", 1.0));
    const double grow_after = param("grow_after", 0.0);
    const double before = knownAt(grow_after);
    ASSERT_GE(before, 0.0) << "no status at " << grow_after << " s";
    EXPECT_GE(last.known_area - before, param("min_known_growth", 1.0))
        << "known area " << before << " m2 at " << grow_after << " s, " << last.known_area << " m2 at "
        << last.elapsed_time << " s";
    EXPECT_EQ(w_.contacts, 0u) << "the robot touched an obstacle";
    return;
  }

  ASSERT_TRUE(spinUntil([&] { return w_.done; }, wall_timeout))
      << "no /explorer/done within " << wall_timeout << " s of wall time; last status: "
      << (w_.statuses.empty() ? std::string("none") :
                                w_.statuses.back().outcome + " at " + std::to_string(w_.statuses.back().elapsed_time));
  const auto& done = w_.done_msg;
  std::stringstream accepted(param("expected_outcomes", std::string("complete")));
  bool outcome_ok = false;
  for (std::string o; std::getline(accepted, o, ',');)
    outcome_ok = outcome_ok || o == done.outcome;
  EXPECT_TRUE(outcome_ok) << "outcome " << done.outcome << " not in {" << param("expected_outcomes", "complete")
                          << "}";
  EXPECT_LE(done.elapsed_time, param("max_sim_time", 1800.0));
  EXPECT_GE(done.elapsed_time, param("min_sim_time", 0.0)) << "ended before the injected faults were over";
  if (!expected_message_.empty())
  {
    EXPECT_FALSE(controller_message_.empty()) << "no /controller/status said \"" << expected_message_ << "\"";
    std::printf("[exploration test] the controller said: %s\n", controller_message_.c_str());
  }
  if (teleop_duration_ > 0.0)
  {
    EXPECT_FALSE(teleop_start_.isZero()) << "the exploration ended before the teleop began";
    EXPECT_TRUE(paused_during_teleop_) << "the explorer did not pause while another node drove the robot";
    EXPECT_EQ(stack_cmds_during_teleop_, 0u) << "the stack published cmd_vel while another node drove the robot";
  }

  // The results folder, as documented for explore_sim.launch, written by this run.
  for (const char* file : { "/map.pgm", "/map.yaml", "/summary.yaml", "/coverage.csv", "/path.csv" })
    EXPECT_TRUE(freshFile(results + file)) << results + file << " missing, empty or older than the test";
  YAML::Node summary;
  ASSERT_NO_THROW(summary = YAML::LoadFile(results + "/summary.yaml")) << results << "/summary.yaml";
  for (const char* key : { "outcome", "sim_time_s", "distance_m", "collisions", "replans", "planning_failures",
                           "known_free_m2", "t50_s", "t90_s", "t95_s", "t99_s" })
    EXPECT_TRUE(summary[key]) << "summary.yaml has no " << key;
  EXPECT_EQ(summary["outcome"].as<std::string>(), done.outcome);
  EXPECT_EQ(summary["collisions"].as<unsigned>(), 0u) << "the robot touched an obstacle";
  EXPECT_EQ(w_.contacts, 0u);
  EXPECT_GE(summary["distance_m"].as<double>(), param("min_distance", 1.0));

  std::ifstream csv(results + "/coverage.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "sim_time_s,known_free_m2,known_m2,distance_m");
  int rows = 0;
  while (std::getline(csv, row))
    rows += !row.empty();
  EXPECT_GE(rows, 2) << "coverage.csv";

  explorer_core::LoadedMap world, map;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(world_yaml, world, error)) << error;
  ASSERT_TRUE(explorer_core::loadMap(results + "/map.yaml", map, error)) << error;
  long reachable = 0;
  const cv::Mat in_reach = reachableFree(world.grid, param("start_x", 0.0), param("start_y", 0.0),
                                         param("robot_radius", 0.177), &reachable);
  if (param("min_coverage", 0.95) <= 0.0 && reachable == 0)
  {
    // A start inside an obstacle (start_in_wall.test): the map and report are there and parse,
    // and there is no reachable area to cover.
    std::printf("[exploration test] %s: %s after %.0f s; the start (%.2f, %.2f) is inside an obstacle\n",
                world_yaml.c_str(), done.outcome.c_str(), done.elapsed_time, param("start_x", 0.0),
                param("start_y", 0.0));
    return;
  }
  ASSERT_GT(reachable, 0) << "the robot cannot stand at its start in " << world_yaml;
  const explorer_core::OccupancyThresholds th;
  const auto& wg = world.grid.geometry;
  const auto& mg = map.grid.geometry;
  long known_free = 0;
  for (int cy = 0; cy < wg.height; ++cy)
    for (int cx = 0; cx < wg.width; ++cx)
    {
      if (!in_reach.at<uint8_t>(cy, cx))
        continue;
      const auto mc = mg.worldToCell(wg.cellCenterX(cx), wg.cellCenterY(cy));
      known_free += mg.contains(mc) && th.isFree(map.grid.at(mc.x, mc.y));
    }
  const double coverage = static_cast<double>(known_free) / static_cast<double>(reachable);
  std::printf("[exploration test] %s: %s after %.0f s, %.1f m, reachable free area known: %.4f (%ld of %ld cells)\n",
              world_yaml.c_str(), done.outcome.c_str(), done.elapsed_time, done.distance_travelled, coverage,
              known_free, reachable);
  EXPECT_GE(coverage, param("min_coverage", 0.95));

  if (flag("expect_return", false))
  {
    // return_to_start: the last pose of path.csv (sim_time_s,x,y,yaw) is back at the start.
    std::ifstream path_csv(results + "/path.csv");
    std::string line, last;
    while (std::getline(path_csv, line))
      if (!line.empty())
        last = line;
    double t = 0, x = 0, y = 0;
    ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf", &t, &x, &y), 3) << "path.csv's last line: " << last;
    EXPECT_LT(std::hypot(x - param("start_x", 0.0), y - param("start_y", 0.0)), 0.5)
        << "ended at (" << x << ", " << y << "), not back at the start";
  }

  if (max_pose_error_ > 0.0)
  {
    // The pose estimate (path.csv, tf map -> base_footprint) against the simulator's ground truth.
    std::vector<explorer_core::TimedPose> path;
    ASSERT_TRUE(explorer_core::readPathCsv(results + "/path.csv", path, error)) << error;
    ASSERT_FALSE(std::isnan(w_.elapsed_origin)) << "no status since the exploration started";
    double rms = 0.0, worst = 0.0;
    std::size_t compared = 0;
    ASSERT_TRUE(poseError(path, w_.truth, w_.elapsed_origin, &rms, &worst, &compared))
        << path.size() << " poses in path.csv, " << w_.truth.size() << " ground-truth samples: none to compare";
    std::printf("[exploration test] pose estimate against ground truth: RMS %.4f m, max %.4f m over %zu poses\n", rms,
                worst, compared);
    EXPECT_LE(rms, max_pose_error_) << "RMS pose error over " << compared << " poses (max " << worst << " m)";
  }

  if (flag("expect_unreachable_frontier", false))
  {
    // A frontier was seen that the robot cannot reach: it is reported, and was never a goal.
    std::size_t unreachable = 0;
    for (const auto& f : w_.frontiers.frontiers)
      unreachable += !f.reachable;
    EXPECT_GT(unreachable, 0u) << "no unreachable frontier among the last " << w_.frontiers.frontiers.size();
  }

  // The plotter writes the PNGs once done is out.
  EXPECT_TRUE(spinUntil([&] { return freshFile(results + "/coverage.png") && freshFile(results + "/path.png"); },
                        60.0))
      << "coverage.png / path.png not written in " << results;
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "exploration_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
