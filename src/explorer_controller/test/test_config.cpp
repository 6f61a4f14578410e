// Every shipped controller config, merged with the robot profiles, through the yaml loader.
#include <gtest/gtest.h>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer_controller/controller_params.h"
#include "explorer_core/robot_profile.h"

using explorer_controller::ControllerNodeParams;
using explorer_controller::ControllerParams;

namespace
{
// Same key list as the nodelet's loader (forEachParam), reading from YAML instead of rosparam.
template <class Params>
std::set<std::string> load(const YAML::Node& node, Params& p)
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

template <class Params>
std::set<std::string> keysOf()
{
  Params p;
  std::set<std::string> keys;
  explorer_controller::forEachParam(p, [&](const char* name, auto&) { keys.insert(name); });
  return keys;
}

/// "key: default D, YAML Y" for every key of Params whose composed YAML value differs from the default.
template <class Params>
std::vector<std::string> defaultsDiffering(const std::map<std::string, YAML::Node>& yaml)
{
  Params defaults;
  std::vector<std::string> out;
  explorer_controller::forEachParam(defaults, explorer_core::DefaultsDiffer{yaml, out});
  return out;
}

const std::string kDir = CONFIG_DIR;
/// What stack.launch and controller.launch load into the controller's namespace, in order.
const std::vector<std::string> kComposed{kDir + "/turtlebot2_kobuki.yaml", kDir + "/controller.yaml"};
}  // namespace

TEST(Config, ShippedControllerYamlWithEveryRobotProfileIsValid)
{
  const YAML::Node controller = YAML::LoadFile(kDir + "/controller.yaml");
  // Every key is known: a typo would otherwise be silently ignored.
  const std::set<std::string> params = keysOf<ControllerParams>(), nodelet = keysOf<ControllerNodeParams>();
  for (const auto& kv : controller)
  {
    const std::string key = kv.first.as<std::string>();
    EXPECT_TRUE(params.count(key) || nodelet.count(key)) << "unknown key in controller.yaml: " << key;
  }
  EXPECT_GT(controller["control_rate"].as<double>(), 0.0);
  for (const std::string profile : {"turtlebot2_kobuki.yaml"})
  {
    ControllerParams p;
    const std::set<std::string> robot = load(YAML::LoadFile(kDir + "/" + profile), p);
    EXPECT_TRUE(robot.count("robot_radius") && robot.count("max_linear_velocity")) << profile;
    load(controller, p);
    EXPECT_EQ(p.validate(), "") << profile;
    EXPECT_DOUBLE_EQ(p.robot_radius, 0.177);
  }
}

TEST(Config, ShippedControllerYamlIsTheStructDefaults)
{
  // The benchmark and the closed-loop tests run ControllerParams{}: they measure the shipped config.
  // Composed as the launch files load it (robot profile, then controller.yaml), every key is one the
  // nodelet reads (or another node's robot profile key), and every value is the struct default.
  const auto yaml = explorer_core::composeYaml(kComposed);
  for (const auto& d : defaultsDiffering<ControllerParams>(yaml))
    ADD_FAILURE() << "ControllerParams " << d;
  for (const auto& d : defaultsDiffering<ControllerNodeParams>(yaml))
    ADD_FAILURE() << "ControllerNodeParams " << d;
  std::set<std::string> known = keysOf<ControllerParams>();
  const auto nodelet = keysOf<ControllerNodeParams>();
  known.insert(nodelet.begin(), nodelet.end());
  explorer_core::RobotProfile profile;
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + controller.yaml";
}

TEST(Config, NodeletParametersAreValidatedWithTheKeyAndTheValue)
{
  ControllerNodeParams p;
  EXPECT_EQ(p.validate(), "");
  p.override_timeout = -1.0;
  EXPECT_EQ(p.validate(), "override_timeout must be >= 0 (0: never yield), got -1");
  p = ControllerNodeParams();
  p.odom_freeze_hold = 0.0;
  EXPECT_EQ(p.validate(), "odom_freeze_hold must be a positive number, got 0");
  p = ControllerNodeParams();
  p.control_rate = std::nan("");
  EXPECT_NE(p.validate().find("control_rate"), std::string::npos);
  p = ControllerNodeParams();
  p.base_frame.clear();
  EXPECT_NE(p.validate().find("base_frame"), std::string::npos);
}

TEST(Config, DefaultsCheckFindsADifferingValue)
{
  const std::map<std::string, YAML::Node> yaml{{"lookahead_time", YAML::Load("1.5")},
                                               {"base_frame", YAML::Load("base_link")}};
  const auto params = defaultsDiffering<ControllerParams>(yaml);
  ASSERT_EQ(params.size(), 1u);
  EXPECT_EQ(params[0], "lookahead_time: default 1.2, YAML 1.5");
  const auto nodelet = defaultsDiffering<ControllerNodeParams>(yaml);
  ASSERT_EQ(nodelet.size(), 1u);
  EXPECT_EQ(nodelet[0], "base_frame: default 'base_footprint', YAML 'base_link'");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
