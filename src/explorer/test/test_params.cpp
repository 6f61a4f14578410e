// What the launch files load into the exploration nodelet's namespace (the robot profile, then
// config/explorer.yaml) is the LoopParams and ExplorationNodeParams defaults, key for key, with no
// key that nobody reads: the loop's unit tests start from the shipped configuration.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "explorer/exploration_loop.h"
#include "explorer/node_params.h"
#include "explorer_core/robot_profile.h"

using explorer::ExplorationNodeParams;
using explorer::LoopParams;

namespace
{
template <class T>
std::string text(const T& v)
{
  if constexpr (std::is_same_v<T, std::string>)
    return "'" + v + "'";
  else
  {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
}

/// key -> value of the files loaded in order (a later file overrides, as rosparam load does).
std::map<std::string, YAML::Node> compose(const std::vector<std::string>& files)
{
  std::map<std::string, YAML::Node> out;
  for (const auto& f : files)
    for (const auto& kv : YAML::LoadFile(f))
      out[kv.first.as<std::string>()] = kv.second;
  return out;
}

/// A getter that records the key and adds "key: default D, YAML Y" when the YAML value differs.
struct Differ
{
  const std::map<std::string, YAML::Node>& yaml;
  std::set<std::string>& known;
  std::vector<std::string>& out;

  template <class T>
  void operator()(const char* key, T& field) const
  {
    known.insert(key);
    const auto it = yaml.find(key);
    if (it == yaml.end())
      return;
    const T shipped = it->second.as<T>();
    if (!(shipped == field))
      out.push_back(std::string(key) + ": default " + text(field) + ", YAML " + text(shipped));
  }
};

std::vector<std::string> loopDefaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  LoopParams p;
  std::vector<std::string> out;
  explorer::forEachParam(p, Differ{yaml, known, out});
  return out;
}

std::vector<std::string> nodeDefaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known)
{
  ExplorationNodeParams p;
  std::vector<std::string> out;
  p.load(Differ{yaml, known, out});
  return out;
}
}  // namespace

TEST(Params, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const std::string dir = CONFIG_DIR;
  const auto yaml = compose({dir + "/turtlebot2_kobuki.yaml", dir + "/explorer.yaml"});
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
