// What the launch files load into the exploration nodelet's namespace (the robot profile, then
// config/explorer.yaml) is the LoopParams and ExplorationNodeParams defaults, key for key, with no
// key that nobody reads: the loop's unit tests start from the shipped configuration.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer/exploration_loop.h"
#include "explorer/node_params.h"
#include "explorer_core/robot_profile.h"

using explorer::ExplorationNodeParams;
using explorer::LoopParams;

namespace
{
std::vector<std::string> loopDefaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  LoopParams p;
  std::vector<std::string> out;
  explorer::forEachParam(p, explorer_core::DefaultsDiffer{yaml, out, &known});
  return out;
}

std::vector<std::string> nodeDefaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  ExplorationNodeParams p;
  std::vector<std::string> out;
  p.load(explorer_core::DefaultsDiffer{yaml, out, &known});
  return out;
}
}  // namespace

TEST(Params, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const std::string dir = CONFIG_DIR;
  const auto yaml = explorer_core::composeYaml({dir + "/turtlebot2_kobuki.yaml", dir + "/explorer.yaml"});
  std::set<std::string> known;
  for (const auto& d : loopDefaultsDiffering(yaml, known))
    ADD_FAILURE() << "LoopParams " << d;
  for (const auto& d : nodeDefaultsDiffering(yaml, known))
    ADD_FAILURE() << "ExplorationNodeParams " << d;
  known.insert("boundary");  // optional polygon, no default (commented out in explorer.yaml)
  explorer_core::RobotProfile profile;  // the profile's other keys serve other nodes
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + explorer.yaml";
  std::string why;
  EXPECT_TRUE(LoopParams{}.validate(&why)) << why;
}

TEST(Params, DefaultsCheckFindsADifferingValue)
{
  const std::map<std::string, YAML::Node> yaml{{"frontier_match_radius", YAML::Load("0.75")},
                                               {"autostart", YAML::Load("false")}};
  std::set<std::string> known;
  const auto loop = loopDefaultsDiffering(yaml, known);
  ASSERT_EQ(loop.size(), 1u);
  EXPECT_EQ(loop[0], "frontier_match_radius: default 1, YAML 0.75");
  const auto node = nodeDefaultsDiffering(yaml, known);
  ASSERT_EQ(node.size(), 1u);
  EXPECT_EQ(node[0], "autostart: default 1, YAML 0");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
