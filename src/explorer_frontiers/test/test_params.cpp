// The shipped configuration loads through the YAML loader and validates; bad values are refused
// with their name and value.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer_core/robot_profile.h"
#include "explorer_frontiers/params_yaml.h"

using namespace explorer_frontiers;

namespace
{
const std::string kConfig = FRONTIERS_CONFIG_DIR;

/// The files stack.launch (and playback.launch) load into the frontier nodelet's namespace, in order.
const std::vector<std::string> kComposed{kConfig + "/turtlebot2_kobuki.yaml", kConfig + "/frontiers.yaml"};

/// "key: default D, YAML Y" for every key of `params` (visited by its load()) whose composed YAML
/// value differs from the default-constructed struct's; the keys visited are added to `known`.
template <class Params>
std::vector<std::string> defaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  Params defaults;
  std::vector<std::string> out;
  defaults.load(explorer_core::DefaultsDiffer{yaml, out, &known});
  return out;
}
}  // namespace

TEST(Params, DefaultsValidate)
{
  std::string why;
  EXPECT_TRUE(FrontierParams().validate(&why)) << why;
}

TEST(Params, ShippedConfigAndRobotProfileLoadAndValidate)
{
  for (const char* file : {"frontiers.yaml", "turtlebot2_kobuki.yaml"})
  {
    FrontierParams p;
    std::string err;
    ASSERT_TRUE(loadParamsYaml(std::string(FRONTIERS_CONFIG_DIR) + "/" + file, p, err)) << err;
    EXPECT_TRUE(p.validate(&err)) << file << ": " << err;
  }
  FrontierParams p;
  std::string err;
  ASSERT_TRUE(loadParamsYaml(std::string(FRONTIERS_CONFIG_DIR) + "/turtlebot2_kobuki.yaml", p, err));
  EXPECT_NEAR(p.robot_radius, 0.177, 1e-12);
}

// What the launch files compose for the frontier nodelet is the struct defaults, key for key, and
// holds no key that nobody reads: the tests and the benchmark, which build FrontierParams{}, run the
// shipped configuration.
TEST(Params, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const auto yaml = explorer_core::composeYaml(kComposed);
  std::set<std::string> known;
  for (const auto& d : defaultsDiffering<FrontierParams>(yaml, known))
    ADD_FAILURE() << "FrontierParams " << d;
  for (const auto& d : defaultsDiffering<FrontierNodeParams>(yaml, known))
    ADD_FAILURE() << "FrontierNodeParams " << d;
  explorer_core::RobotProfile profile;  // the profile's other keys serve other nodes
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + frontiers.yaml";
}

// The dilation of the frontier detector is the planner's narrow clearance: a frontier is reachable
// when the planner can get there at all (a 0.5 m door too). Two files hold the two values; the
// frontier nodelet also logs an ERROR at start-up when the planner beside it has another value.
TEST(Params, ShippedInflationMarginIsThePlannersNarrowSafetyMargin)
{
  const YAML::Node frontiers = YAML::LoadFile(kConfig + "/frontiers.yaml");
  const YAML::Node planner = YAML::LoadFile(kConfig + "/planner.yaml");
  ASSERT_TRUE(frontiers["inflation_margin"] && planner["narrow_safety_margin"]);
  EXPECT_EQ(frontiers["inflation_margin"].as<double>(), planner["narrow_safety_margin"].as<double>())
      << "frontiers.yaml inflation_margin " << frontiers["inflation_margin"].as<std::string>()
      << " != planner.yaml narrow_safety_margin " << planner["narrow_safety_margin"].as<std::string>();
}

// A viewpoint is roomy when the planner can reach it with its full margin (safety_margin).
TEST(Params, ShippedViewpointMarginIsThePlannersSafetyMargin)
{
  const YAML::Node frontiers = YAML::LoadFile(kConfig + "/frontiers.yaml");
  const YAML::Node planner = YAML::LoadFile(kConfig + "/planner.yaml");
  ASSERT_TRUE(frontiers["viewpoint_margin"] && planner["safety_margin"]);
  EXPECT_EQ(frontiers["viewpoint_margin"].as<double>(), planner["safety_margin"].as<double>())
      << "frontiers.yaml viewpoint_margin " << frontiers["viewpoint_margin"].as<std::string>()
      << " != planner.yaml safety_margin " << planner["safety_margin"].as<std::string>();
}

TEST(Params, DefaultsCheckFindsADifferingValue)
{
  std::map<std::string, YAML::Node> yaml{{"min_frontier_length", YAML::Load("0.25")},
                                         {"strategy", YAML::Load("nearest")}};
  std::set<std::string> known;
  const auto found = defaultsDiffering<FrontierParams>(yaml, known);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "min_frontier_length: default 0.5, YAML 0.25");
  EXPECT_EQ(found[1], "strategy: default 'combined', YAML 'nearest'");
}

TEST(Params, YamlValuesOverrideDefaultsAndTypeErrorsAreReported)
{
  const std::string path = testing::TempDir() + "frontiers_test.yaml";
  {
    std::ofstream f(path);
    f << "strategy: nearest\nneighbourhood: 4\nw_dist: 2.5\nunrelated_key: 1\n";
  }
  FrontierParams p;
  std::string err;
  ASSERT_TRUE(loadParamsYaml(path, p, err)) << err;
  EXPECT_EQ(p.strategy, "nearest");
  EXPECT_EQ(p.strategyEnum(), Strategy::kNearest);
  EXPECT_EQ(p.neighbourhood, 4);
  EXPECT_NEAR(p.w_dist, 2.5, 1e-12);
  {
    std::ofstream f(path);
    f << "gain_rays: many\n";
  }
  EXPECT_FALSE(loadParamsYaml(path, p, err));
  EXPECT_NE(err.find("gain_rays"), std::string::npos) << err;
  EXPECT_FALSE(loadParamsYaml(path + ".missing", p, err));
}

TEST(Params, BadValuesRefusedWithNameAndValue)
{
  struct Row
  {
    void (*set)(FrontierParams&);
    const char* name;
  };
  const Row rows[] = {
      {[](FrontierParams& p) { p.robot_radius = 0.0; }, "robot_radius"},
      {[](FrontierParams& p) { p.robot_radius = std::nan(""); }, "robot_radius"},
      {[](FrontierParams& p) { p.neighbourhood = 6; }, "neighbourhood 6"},
      {[](FrontierParams& p) { p.free_max = 70; }, "free_max 70"},
      {[](FrontierParams& p) { p.occupied_min = 101; }, "occupied_min 101"},
      {[](FrontierParams& p) { p.max_frontier_extent = 0.0; }, "max_frontier_extent"},
      {[](FrontierParams& p) { p.min_frontier_length = -1.0; }, "min_frontier_length -1"},
      {[](FrontierParams& p) { p.gain_rays = 0; }, "gain_rays 0"},
      {[](FrontierParams& p) { p.gain_wall_gap = -0.5; }, "gain_wall_gap -0.5"},
      {[](FrontierParams& p) { p.gain_wall_gap = 1e12; }, "gain_wall_gap 1e+12"},
      {[](FrontierParams& p) { p.sensor_range = std::numeric_limits<double>::infinity(); }, "sensor_range"},
      {[](FrontierParams& p) { p.strategy = "random"; }, "strategy 'random'"},
      {[](FrontierParams& p) { p.w_gain = -0.1; }, "w_gain -0.1"},
      {[](FrontierParams& p) { p.hysteresis_margin = -1; }, "hysteresis_margin -1"},
  };
  for (const Row& r : rows)
  {
    FrontierParams p;
    r.set(p);
    std::string why;
    EXPECT_FALSE(p.validate(&why)) << r.name;
    EXPECT_NE(why.find(r.name), std::string::npos) << why;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
