// Real-time factor of the whole simulator nodelet running as fast as it can (speed_factor 0),
// with in-process subscribers on /clock, scan, odom, base_pose_ground_truth and /tf so that every
// message is really published. Needs a ROS master (scripts/bench.d/sim starts one).
//
// usage: sim_bench WORLD.yaml [ROUTE.yaml] [--trials N] [--sim-seconds S] [--clock-only]
//        [--param key=value ...]   (--clock-only: subscribe /clock alone, to see what delivery costs)
// Prints key=value lines; the figures are medians over the trials.
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <yaml-cpp/yaml.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "explorer_msgs/SetRobotPose.h"

namespace
{
using WallClock = std::chrono::steady_clock;

struct Lidar
{
  const char* key;
  int beams;
  double fov_deg;
  double range_max;
};

/// Trial bookkeeping, updated from the /clock callback (the moment a message arrives).
struct Trial
{
  std::mutex mutex;
  double span{0.0};  // sim seconds to measure
  int state{0};      // 0 idle, 1 armed, 2 measuring, 3 done
  double sim0{0}, sim1{0};
  double cpu0{0}, cpu1{0};
  WallClock::time_point wall0, wall1;
  std::atomic<long> clocks{0};
  std::vector<double> scan_stamps, odom_stamps;  ///< [s] sim time, guarded by mutex
};

/// CPU time [s] of this whole process (simulator, subscribers, roscpp threads).
double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "sim_bench", ros::init_options::AnonymousName);
  std::string world, route;
  int trials = 7;
  double sim_seconds = 60.0;
  bool clock_only = false;
  std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>> extra;  // --param key=value, set on the nodelet
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--trials" && i + 1 < argc)
      trials = std::max(1, std::atoi(argv[++i]));
    else if (a == "--sim-seconds" && i + 1 < argc)
      sim_seconds = std::max(1.0, std::atof(argv[++i]));
    else if (a == "--clock-only")
      clock_only = true;
    else if (a == "--param" && i + 1 < argc)
    {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos)
      {
        std::fprintf(stderr, "sim_bench: --param wants key=value, got %s\n", kv.c_str());
        return 2;
      }
      // true/false -> bool, an integer -> int, else double.
      const std::string v = kv.substr(eq + 1);
      XmlRpc::XmlRpcValue value;
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v == "true" || v == "false")
        value = XmlRpc::XmlRpcValue(v == "true");
      else if (end && *end == '\0' && !v.empty())
        value = XmlRpc::XmlRpcValue(static_cast<int>(n));
      else
        value = XmlRpc::XmlRpcValue(std::atof(v.c_str()));
      extra.emplace_back(kv.substr(0, eq), value);
    }
    else if (world.empty())
      world = a;
    else
      route = a;
  }
  if (world.empty())
  {
    std::fprintf(stderr, "usage: sim_bench WORLD.yaml [ROUTE.yaml] [--trials N] [--sim-seconds S]\n");
    return 2;
  }
  // Trial poses: the route's waypoints (spread over the world), else the world's origin cell.
  std::vector<std::pair<double, double>> poses;
  if (!route.empty())
  {
    try
    {
      for (const auto& wp : YAML::LoadFile(route)["waypoints"])
        poses.emplace_back(wp[0].as<double>(), wp[1].as<double>());
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "sim_bench: %s: waypoints: %s\n", route.c_str(), e.what());
      return 2;
    }
  }
  if (poses.empty())
    poses.emplace_back(0.0, 0.0);

  // Only the figures on stdout: the nodelet's INFO lines would mix with them.
  if (ros::console::set_logger_level(ROSCONSOLE_ROOT_LOGGER_NAME, ros::console::levels::Warn))
    ros::console::notifyLoggerLevelsChanged();
  ros::NodeHandle nh;
  // As in a real setup; this process keeps wall time (it read /use_sim_time at start-up).
  ros::param::set("/use_sim_time", true);
  Trial trial;
  auto on_clock = [&](const rosgraph_msgs::Clock::ConstPtr& msg) {
    ++trial.clocks;
    const double t = msg->clock.toSec();
    std::lock_guard<std::mutex> lock(trial.mutex);
    if (trial.state == 1)
    {
      trial.state = 2;
      trial.sim0 = t;
      trial.wall0 = WallClock::now();
      trial.cpu0 = cpuSeconds();
      trial.scan_stamps.clear();
      trial.odom_stamps.clear();
    }
    else if (trial.state == 2 && t >= trial.sim0 + trial.span)
    {
      trial.state = 3;
      trial.sim1 = t;
      trial.wall1 = WallClock::now();
      trial.cpu1 = cpuSeconds();
    }
  };
  ros::Subscriber clock_sub = nh.subscribe<rosgraph_msgs::Clock>("/clock", 1000, on_clock);
  ros::Subscriber scan_sub, odom_sub, truth_sub, tf_sub;
  if (!clock_only)
  {
  scan_sub =
      nh.subscribe<sensor_msgs::LaserScan>("scan", 1000, [&](const sensor_msgs::LaserScan::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(trial.mutex);
        trial.scan_stamps.push_back(m->header.stamp.toSec());
      });
  odom_sub =
      nh.subscribe<nav_msgs::Odometry>("odom", 1000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(trial.mutex);
        trial.odom_stamps.push_back(m->header.stamp.toSec());
      });
  truth_sub = nh.subscribe<nav_msgs::Odometry>("base_pose_ground_truth", 1000,
                                                               [&](const nav_msgs::Odometry::ConstPtr&) {});
  tf_sub =
      nh.subscribe<tf2_msgs::TFMessage>("/tf", 1000, [&](const tf2_msgs::TFMessage::ConstPtr&) {});
  }
  ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ros::AsyncSpinner spinner(1);
  spinner.start();

  const std::vector<Lidar> lidars{{"sim_rtf", 360, 360.0, 12.0}, {"sim_rtf_1081", 1081, 270.0, 30.0}};
  std::printf("sim_world=%s\nsim_trials=%d\nsim_trial_sim_seconds=%.0f\nsim_subscribers=%s\n", world.c_str(), trials,
              sim_seconds, clock_only ? "clock" : "clock,scan,odom,base_pose_ground_truth,tf");
  for (const Lidar& lidar : lidars)
  {
    const std::string name = "/sim";
    ros::param::set(name + "/world", world);
    ros::param::set(name + "/speed_factor", 0.0);
    ros::param::set(name + "/start_x", poses[0].first);
    ros::param::set(name + "/start_y", poses[0].second);
    ros::param::set(name + "/laser_beams", lidar.beams);
    ros::param::set(name + "/laser_fov_deg", lidar.fov_deg);
    ros::param::set(name + "/laser_range_max", lidar.range_max);
    ros::param::set(name + "/scan_rate", 10.0);
    // One command per trial keeps the robot turning: no wall-clock command stream to keep up with.
    ros::param::set(name + "/cmd_vel_timeout", 1e6);
    for (const auto& [key, value] : extra)
      ros::param::set(name + "/" + key, value);
    nodelet::Loader loader;
    if (!loader.load(name, "explorer_sim/SimulatorNodelet", ros::names::getRemappings(), {}))
    {
      std::fprintf(stderr, "sim_bench: could not load explorer_sim/SimulatorNodelet\n");
      return 1;
    }
    ros::ServiceClient set_pose = nh.serviceClient<explorer_msgs::SetRobotPose>(name + "/set_pose");
    if (!set_pose.waitForExistence(ros::Duration(10.0)))
    {
      std::fprintf(stderr, "sim_bench: %s/set_pose did not appear\n", name.c_str());
      return 1;
    }
    std::vector<double> rtf, cpu_rtf, scan_rate, odom_rate;
    for (int k = 0; k < trials; ++k)
    {
      explorer_msgs::SetRobotPose srv;
      const auto& p = poses[static_cast<std::size_t>(k) % poses.size()];
      srv.request.pose.x = p.first;
      srv.request.pose.y = p.second;
      srv.request.pose.theta = 0.9 * k;
      srv.request.reset = true;
      if (!set_pose.call(srv) || !srv.response.success)
        std::fprintf(stderr, "sim_bench: set_pose (%.2f, %.2f) failed: %s\n", p.first, p.second,
                     srv.response.message.c_str());
      geometry_msgs::Twist cmd;
      cmd.angular.z = 0.5;
      cmd_pub.publish(cmd);
      {
        std::lock_guard<std::mutex> lock(trial.mutex);
        trial.span = sim_seconds;
        trial.state = 1;
      }
      for (;;)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        std::lock_guard<std::mutex> lock(trial.mutex);
        if (trial.state == 3)
          break;
      }
      const double wall = std::chrono::duration<double>(trial.wall1 - trial.wall0).count();
      const double sim = trial.sim1 - trial.sim0;
      // Let the subscriber queues drain, then count what was stamped within the trial.
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      auto within = [&](const std::vector<double>& v) {
        std::lock_guard<std::mutex> lock(trial.mutex);
        return std::count_if(v.begin(), v.end(), [&](double t) { return t > trial.sim0 && t <= trial.sim1; });
      };
      rtf.push_back(sim / wall);
      cpu_rtf.push_back(sim / (trial.cpu1 - trial.cpu0));
      std::fprintf(stderr, "sim_bench: %s trial %d at (%.2f, %.2f): rtf %.1f, per cpu s %.1f\n", lidar.key, k, p.first,
                   p.second, rtf.back(), cpu_rtf.back());
      scan_rate.push_back(within(trial.scan_stamps) / sim);
      odom_rate.push_back(within(trial.odom_stamps) / sim);
    }
    std::printf("%s=%.1f\n", lidar.key, median(rtf));
    std::printf("%s_min=%.1f\n%s_max=%.1f\n", lidar.key, *std::min_element(rtf.begin(), rtf.end()), lidar.key,
                *std::max_element(rtf.begin(), rtf.end()));
    std::printf("%s_per_cpu_s=%.1f\n", lidar.key, median(cpu_rtf));
    std::printf("%s_scans_per_sim_s=%.2f\n%s_odom_per_sim_s=%.2f\n", lidar.key, median(scan_rate), lidar.key,
                median(odom_rate));
    std::fflush(stdout);
    loader.unload(name);
  }
  spinner.stop();
  return 0;
}
