// Loads every shipped mapping config through the parameter loader and validates it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer_core/robot_profile.h"

#include "explorer_mapping/log_odds_mapper.h"
#include "explorer_mapping/motion_filter.h"
#include "explorer_mapping/scan_matcher.h"
#include "explorer_mapping/node_params.h"

using explorer_mapping::MapperParams;
using explorer_mapping::MappingNodeParams;

namespace
{
// The keys a loader asks for, collected by running it with a recording getter.
template <class Params>
std::set<std::string> keysOf(Params p)
{
  std::set<std::string> keys;
  explorer_mapping::readParams([&](const char* key, auto&) { keys.insert(key); }, p);
  return keys;
}

template <class Params>
void loadFrom(const YAML::Node& node, Params& p)
{
  explorer_mapping::readParams(
      [&](const char* key, auto& value) {
        if (node[key])
          value = node[key].template as<std::remove_reference_t<decltype(value)>>();
      },
      p);
}

/// "key: default D, YAML Y" for every key of Params whose composed YAML value differs from the default.
template <class Params>
std::vector<std::string> defaultsDiffering(const std::map<std::string, YAML::Node>& yaml)
{
  Params defaults;
  std::vector<std::string> out;
  explorer_mapping::readParams(explorer_core::DefaultsDiffer{yaml, out}, defaults);
  return out;
}
}  // namespace

// What the launch files load into the mapper's namespace (the robot profile, then mapping.yaml) is
// the defaults of its four parameter structs, key for key, with no key that nobody reads: the unit
// tests and the benchmark, which build the structs without a file, run the shipped configuration.
TEST(Config, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const std::string dir = CONFIG_DIR;
  const auto yaml = explorer_core::composeYaml({dir + "/turtlebot2_kobuki.yaml", dir + "/mapping.yaml"});
  for (const auto& d : defaultsDiffering<MapperParams>(yaml))
    ADD_FAILURE() << "MapperParams " << d;
  for (const auto& d : defaultsDiffering<MappingNodeParams>(yaml))
    ADD_FAILURE() << "MappingNodeParams " << d;
  for (const auto& d : defaultsDiffering<explorer_mapping::ScanMatcherParams>(yaml))
    ADD_FAILURE() << "ScanMatcherParams " << d;
  for (const auto& d : defaultsDiffering<explorer_mapping::MotionFilterParams>(yaml))
    ADD_FAILURE() << "MotionFilterParams " << d;
  std::set<std::string> known = keysOf(MapperParams{});
  for (const auto& keys : {keysOf(MappingNodeParams{}), keysOf(explorer_mapping::ScanMatcherParams{}),
                           keysOf(explorer_mapping::MotionFilterParams{})})
    known.insert(keys.begin(), keys.end());
  explorer_core::RobotProfile profile;  // the profile's other keys serve other nodes
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + mapping.yaml";
}

TEST(Config, DefaultsCheckFindsADifferingValue)
{
  const std::map<std::string, YAML::Node> yaml{{"resolution", YAML::Load("0.1")},
                                               {"save_path", YAML::Load("/tmp/m")}};
  const auto mapper = defaultsDiffering<MapperParams>(yaml);
  ASSERT_EQ(mapper.size(), 1u);
  EXPECT_EQ(mapper[0], "resolution: default 0.050000000000000003, YAML 0.10000000000000001");
  const auto node = defaultsDiffering<MappingNodeParams>(yaml);
  ASSERT_EQ(node.size(), 1u);
  EXPECT_EQ(node[0], "save_path: default 'map', YAML '/tmp/m'");
}

TEST(Config, MappingYamlLoadsAndValidates)
{
  const std::string path = std::string(CONFIG_DIR) + "/mapping.yaml";
  YAML::Node node;
  ASSERT_NO_THROW(node = YAML::LoadFile(path)) << path;
  ASSERT_TRUE(node.IsMap()) << path;
  MapperParams mp;
  MappingNodeParams np;
  explorer_mapping::ScanMatcherParams sp;
  explorer_mapping::MotionFilterParams fp;
  ASSERT_NO_THROW(loadFrom(node, mp)) << path;
  ASSERT_NO_THROW(loadFrom(node, np)) << path;
  ASSERT_NO_THROW(loadFrom(node, sp)) << path;
  ASSERT_NO_THROW(loadFrom(node, fp)) << path;
  std::string why;
  EXPECT_TRUE(mp.validate(&why)) << path << ": " << why;
  EXPECT_TRUE(np.validate(&why)) << path << ": " << why;
  EXPECT_TRUE(sp.validate(&why)) << path << ": " << why;
  EXPECT_TRUE(fp.validate(&why)) << path << ": " << why;

  // Every key in the file is one the loaders read (a typo would silently keep the default).
  std::set<std::string> known = keysOf(MapperParams{});
  for (const auto& keys : {keysOf(MappingNodeParams{}), keysOf(explorer_mapping::ScanMatcherParams{}),
                           keysOf(explorer_mapping::MotionFilterParams{})})
    known.insert(keys.begin(), keys.end());
  for (const auto& kv : node)
    EXPECT_TRUE(known.count(kv.first.as<std::string>())) << path << ": unknown key " << kv.first.as<std::string>();
}

TEST(Config, NodeParamsRefuseBadValues)
{
  std::string why;
  MappingNodeParams p;
  EXPECT_TRUE(p.validate(&why)) << why;
  p.map_rate = 0.0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("map_rate"), std::string::npos) << why;
  p = MappingNodeParams{};
  p.scan_queue_size = 0;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("scan_queue_size"), std::string::npos) << why;
  p = MappingNodeParams{};
  p.odom_frame = "map";
  EXPECT_FALSE(p.validate(&why));
  p = MappingNodeParams{};
  p.scan_matching = true;
  p.publish_map_to_odom = false;
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("scan_matching true needs publish_map_to_odom true"), std::string::npos) << why;
  p = MappingNodeParams{};
  p.map_to_odom_rate = 5.0;  // one period (0.2 s) is longer than transform_tolerance 0.1 s
  EXPECT_FALSE(p.validate(&why));
  EXPECT_NE(why.find("transform_tolerance 0.1"), std::string::npos) << why;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
