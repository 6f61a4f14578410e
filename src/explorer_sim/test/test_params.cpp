#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer_core/robot_profile.h"
#include "explorer_sim/params.h"

using explorer_sim::SimulatorParams;

namespace
{
/// Reads `file` through readParams, as the nodelet does from the parameter server; returns the
/// YAML keys that no parameter consumed.
std::set<std::string> loadYaml(const std::string& file, SimulatorParams& p)
{
  const YAML::Node node = YAML::LoadFile(file);
  std::set<std::string> unknown;
  for (const auto& kv : node)
    unknown.insert(kv.first.as<std::string>());
  explorer_sim::readParams(
      [&](const char* name, auto& value) {
        if (node[name])
          value = node[name].as<std::decay_t<decltype(value)>>();
        unknown.erase(name);
      },
      p);
  return unknown;
}

/// "key: default D, YAML Y" for every SimulatorParams key whose composed YAML value differs.
std::vector<std::string> defaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  SimulatorParams defaults;
  std::vector<std::string> out;
  explorer_sim::readParams(explorer_core::DefaultsDiffer{yaml, out, &known}, defaults);
  return out;
}
}  // namespace

// What explore_sim.launch, scripted_mapping.launch and simulator.launch load into the simulator's
// namespace (the robot profile, then sim.yaml) is the SimulatorParams defaults, key for key, with no
// key that nobody reads: the unit tests and sim_bench, which build SimulatorParams{}, simulate the
// shipped robot. (The launch files then set world, start pose, speed and seed per run.)
TEST(Params, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const auto yaml = explorer_core::composeYaml({PROFILE_CONFIG, SIM_CONFIG});
  std::set<std::string> known;
  for (const auto& d : defaultsDiffering(yaml, known))
    ADD_FAILURE() << "SimulatorParams " << d;
  explorer_core::RobotProfile profile;  // the profile's other keys serve other nodes
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + sim.yaml";
}

TEST(Params, DefaultsCheckFindsADifferingValue)
{
  const std::map<std::string, YAML::Node> yaml{{"laser_beams", YAML::Load("720")},
                                               {"odom_origin", YAML::Load("start")}};
  std::set<std::string> known;
  const auto found = defaultsDiffering(yaml, known);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "odom_origin: default 'world', YAML 'start'");
  EXPECT_EQ(found[1], "laser_beams: default 360, YAML 720");
}

TEST(Params, ShippedConfigsLoadAndValidate)
{
  SimulatorParams p;
  const auto unknown = loadYaml(SIM_CONFIG, p);
  EXPECT_TRUE(unknown.empty()) << "unknown key in sim.yaml: " << *unknown.begin();
  EXPECT_EQ(p.validate(), "");
  EXPECT_EQ(p.laser_beams, 360);
  EXPECT_EQ(p.laser_fov_deg, 360.0);
  // The robot profile is loaded into the same namespace; its sim keys must validate too.
  loadYaml(PROFILE_CONFIG, p);
  EXPECT_EQ(p.validate(), "");
  EXPECT_EQ(p.robot_radius, 0.177);
}

// The Kobuki odometry error overlay (loaded over sim.yaml by scripted_mapping/explore_sim
// odom_noise:=...): only odometry keys, all known, valid on top of sim.yaml; sim.yaml stays perfect.
TEST(Params, KobukiOdometryOverlayLoadsOverSimYaml)
{
  SimulatorParams p;
  loadYaml(SIM_CONFIG, p);
  EXPECT_EQ(p.odom_yaw_drift, 0.0);
  EXPECT_EQ(p.odom_linear_scale_error, 0.0);
  const auto unknown = loadYaml(ODOM_KOBUKI_CONFIG, p);
  EXPECT_TRUE(unknown.empty()) << "unknown key in sim_odom_kobuki.yaml: " << *unknown.begin();
  EXPECT_EQ(p.validate(), "");
  EXPECT_EQ(p.odom_yaw_drift, 0.02);
  EXPECT_EQ(p.odom_linear_scale_error, 0.02);
  EXPECT_GT(p.odom_linear_noise, 0.0);
  EXPECT_GT(p.odom_angular_noise, 0.0);
}

TEST(Params, BadValuesAreNamed)
{
  SimulatorParams p;
  EXPECT_EQ(p.validate(), "");
  p.laser_range_max = 0.1;
  EXPECT_NE(p.validate().find("laser_range_max = 0.1"), std::string::npos) << p.validate();
  p = SimulatorParams();
  p.odom_origin = "moon";
  EXPECT_NE(p.validate().find("odom_origin"), std::string::npos);
  p = SimulatorParams();
  p.scan_rate = 500.0;
  EXPECT_NE(p.validate().find("scan_rate"), std::string::npos);
  p = SimulatorParams();
  p.robot_radius = -1.0;
  EXPECT_NE(p.validate().find("robot_radius"), std::string::npos);
  p = SimulatorParams();
  p.base_frame = "";
  EXPECT_NE(p.validate().find("base_frame"), std::string::npos);
  p = SimulatorParams();
  p.speed_factor = -2.0;
  EXPECT_NE(p.validate().find("speed_factor"), std::string::npos);
  // The fault windows: each named, with both of its values.
  p = SimulatorParams();
  p.lidar_outage_duration = -1.0;
  EXPECT_NE(p.validate().find("lidar_outage_start/duration = -1.000000, -1.000000"), std::string::npos)
      << p.validate();
  p = SimulatorParams();
  p.odom_outage_start = std::nan("");
  EXPECT_NE(p.validate().find("odom_outage_start/duration"), std::string::npos) << p.validate();
  p = SimulatorParams();
  p.odom_freeze_duration = std::numeric_limits<double>::infinity();
  EXPECT_NE(p.validate().find("odom_freeze_start/duration"), std::string::npos) << p.validate();
  EXPECT_NE(p.validate().find("no freeze"), std::string::npos) << p.validate();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
