// Every shipped controller config, merged with the robot profiles, through the yaml loader.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer_controller/controller_params.h"

using explorer_controller::ControllerParams;

namespace
{
// The nodelet's own keys (not ControllerParams fields).
const std::set<std::string> kNodeletKeys{"control_rate", "odom_timeout", "scan_timeout", "require_scan", "use_map"};

// Same key list as the nodelet's loader (forEachParam), reading from YAML instead of rosparam.
std::set<std::string> load(const YAML::Node& node, ControllerParams& p)
{
  std::set<std::string> used;
  explorer_controller::forEachParam(p, [&](const char* name, auto& field) {
    if (node[name])
    {
      field = node[name].as<std::remove_reference_t<decltype(field)>>();
      used.insert(name);
    }
  });
  return used;
}
}  // namespace

TEST(Config, ShippedControllerYamlWithEveryRobotProfileIsValid)
{
  const std::string dir = CONFIG_DIR;
  const YAML::Node controller = YAML::LoadFile(dir + "/controller.yaml");
  // Every key is known: a typo would otherwise be silently ignored.
  ControllerParams probe;
  const std::set<std::string> used = load(controller, probe);
  for (const auto& kv : controller)
  {
    const std::string key = kv.first.as<std::string>();
    EXPECT_TRUE(used.count(key) || kNodeletKeys.count(key)) << "unknown key in controller.yaml: " << key;
  }
  EXPECT_GT(controller["control_rate"].as<double>(), 0.0);
  for (const std::string profile : {"turtlebot2_kobuki.yaml"})
  {
    ControllerParams p;
    const std::set<std::string> robot = load(YAML::LoadFile(dir + "/" + profile), p);
    EXPECT_TRUE(robot.count("robot_radius") && robot.count("max_linear_velocity")) << profile;
    load(controller, p);
    EXPECT_EQ(p.validate(), "") << profile;
    EXPECT_DOUBLE_EQ(p.robot_radius, 0.177);
  }
}

TEST(Config, ShippedControllerYamlIsTheStructDefaults)
{
  // The benchmark and the closed-loop tests run ControllerParams{}: they measure the shipped config.
  const std::string dir = CONFIG_DIR;
  ControllerParams shipped;
  load(YAML::LoadFile(dir + "/turtlebot2_kobuki.yaml"), shipped);
  load(YAML::LoadFile(dir + "/controller.yaml"), shipped);
  ControllerParams defaults;
  std::vector<std::string> names;
  explorer_controller::forEachParam(defaults, [&](const char* name, auto&) { names.emplace_back(name); });
  std::size_t i = 0;
  std::vector<double> a, b;
  explorer_controller::forEachParam(shipped, [&](const char*, auto& v) { a.push_back(static_cast<double>(v)); });
  explorer_controller::forEachParam(defaults, [&](const char*, auto& v) { b.push_back(static_cast<double>(v)); });
  for (i = 0; i < names.size(); ++i)
    EXPECT_DOUBLE_EQ(a[i], b[i]) << names[i];
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
