// Loads every shipped mapping config through the parameter loader and validates it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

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
}  // namespace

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
