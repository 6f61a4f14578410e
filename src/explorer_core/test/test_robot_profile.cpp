// The robot profile's defaults are the shipped profile config/turtlebot2_kobuki.yaml, key for key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer_core/robot_profile.h"

using explorer_core::RobotProfile;

TEST(RobotProfile, ShippedProfileIsTheDefaultsAndHasNoUnknownKey)
{
  const std::string path = std::string(CONFIG_DIR) + "/turtlebot2_kobuki.yaml";
  const YAML::Node node = YAML::LoadFile(path);
  ASSERT_TRUE(node.IsMap()) << path;
  RobotProfile shipped;
  std::set<std::string> keys;
  shipped.forEachKey([&](const char* key, auto& field) {
    keys.insert(key);
    ASSERT_TRUE(node[key]) << path << " lacks " << key;
    field = node[key].as<std::decay_t<decltype(field)>>();
  });
  for (const auto& kv : node)
    EXPECT_TRUE(keys.count(kv.first.as<std::string>())) << path << ": unknown key " << kv.first.as<std::string>();
  // Field by field: shipped value == default.
  RobotProfile defaults = explorer_core::defaultRobotProfile();
  std::vector<std::string> names, a, b;
  auto text = [](const auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>)
      return v;
    else
      return std::to_string(v);
  };
  shipped.forEachKey([&](const char* key, auto& v) { names.emplace_back(key), a.push_back(text(v)); });
  defaults.forEachKey([&](const char*, auto& v) { b.push_back(text(v)); });
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << names[i] << ": the default differs from " << path;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
