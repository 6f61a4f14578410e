// PlannerParams: validation, and every shipped config file through the YAML loader.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "explorer_core/yaml_params.h"
#include "explorer_core/robot_profile.h"
#include "explorer_planner/node_params.h"
#include "explorer_planner/planner_params.h"

using namespace explorer_planner;

namespace
{
/// "key: default D, YAML Y" for every key `visit` hands over whose composed YAML value differs
/// from the default; the keys visited are added to `known`.
template <class Visit>
std::vector<std::string> defaultsDiffering(const std::map<std::string, YAML::Node>& yaml, std::set<std::string>& known,
                                           Visit&& visit)
{
  std::vector<std::string> out;
  visit(explorer_core::DefaultsDiffer{yaml, out, &known});
  return out;
}

std::vector<std::string> plannerDefaultsDiffering(const std::map<std::string, YAML::Node>& yaml,
                                                  std::set<std::string>& known)
{
  PlannerParams p;
  return defaultsDiffering(yaml, known, [&](auto&& get) { readParams(p, get); });
}
}  // namespace

TEST(PlannerParams, DefaultsValidate)
{
  std::string why;
  EXPECT_TRUE(PlannerParams().validate(&why)) << why;
}

TEST(PlannerParams, BadValuesAreRefusedWithNameAndValue)
{
  auto refused = [](auto mutate, const std::string& name) {
    PlannerParams p;
    mutate(p);
    std::string why;
    EXPECT_FALSE(p.validate(&why)) << name;
    EXPECT_NE(why.find(name), std::string::npos) << why;
  };
  refused([](PlannerParams& p) { p.turning_radius = 0.0; }, "turning_radius");
  refused([](PlannerParams& p) { p.turning_radius = NAN; }, "turning_radius");
  refused([](PlannerParams& p) { p.robot_radius = -1.0; }, "robot_radius");
  refused([](PlannerParams& p) { p.occupied_min = 10; }, "occupied_min");
  refused([](PlannerParams& p) { p.unknown_policy = "maybe"; }, "unknown_policy");
  refused([](PlannerParams& p) { p.goal_bias = 1.0; }, "goal_bias");
  refused([](PlannerParams& p) { p.rewire_factor = 0.5; }, "rewire_factor");
  refused([](PlannerParams& p) { p.max_iterations = 0; }, "max_iterations");
  refused([](PlannerParams& p) { p.time_budget = 0.0; }, "time_budget");
  refused([](PlannerParams& p) { p.path_spacing = 0.0; }, "path_spacing");
  refused([](PlannerParams& p) { p.seed = -3; }, "seed");
}

TEST(PlannerParams, ShippedConfigsLoadAndValidate)
{
  for (const std::string file : {"planner.yaml", "turtlebot2_kobuki.yaml"})
  {
    PlannerParams p;
    std::string error;
    ASSERT_TRUE(loadParamsYaml(std::string(CONFIG_DIR) + "/" + file, p, error)) << error;
    std::string why;
    EXPECT_TRUE(p.validate(&why)) << file << ": " << why;
  }
  // The robot profile's radius is read through the same key list.
  PlannerParams p;
  std::string error;
  ASSERT_TRUE(loadParamsYaml(std::string(CONFIG_DIR) + "/turtlebot2_kobuki.yaml", p, error)) << error;
  EXPECT_DOUBLE_EQ(p.robot_radius, 0.177);
}

// What stack.launch composes for the planner (the robot profile, then planner.yaml) is the struct
// defaults, key for key, and holds no key that nobody reads: the unit tests, the benchmark and the
// launch files then start from the same configuration.
TEST(PlannerParams, ComposedYamlIsTheStructDefaultsAndHasNoUnknownKey)
{
  const std::string dir = CONFIG_DIR;
  const auto yaml = explorer_core::composeYaml({dir + "/turtlebot2_kobuki.yaml", dir + "/planner.yaml"});
  std::set<std::string> known;
  for (const auto& d : plannerDefaultsDiffering(yaml, known))
    ADD_FAILURE() << "PlannerParams " << d;
  NodeParams node;
  for (const auto& d : defaultsDiffering(yaml, known, [&](auto&& get) { node.load(get); }))
    ADD_FAILURE() << "NodeParams (planner_nodelet) " << d;
  explorer_core::RobotProfile profile;  // the profile's other keys serve other nodes
  profile.forEachKey([&](const char* key, auto&) { known.insert(key); });
  for (const auto& kv : yaml)
    EXPECT_TRUE(known.count(kv.first)) << "unknown key " << kv.first << " in turtlebot2_kobuki.yaml + planner.yaml";
  std::string why;
  EXPECT_TRUE(node.validate(&why)) << why;
}

TEST(PlannerParams, DefaultsCheckFindsADifferingValue)
{
  const std::map<std::string, YAML::Node> yaml{{"max_iterations", YAML::Load("1000")},
                                               {"unknown_policy", YAML::Load("forbidden")}};
  std::set<std::string> known;
  const auto found = plannerDefaultsDiffering(yaml, known);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "unknown_policy: default 'free', YAML 'forbidden'");
  EXPECT_EQ(found[1], "max_iterations: default 5000, YAML 1000");
}

TEST(PlannerParams, LoaderReportsTypeErrorsAndMissingFiles)
{
  PlannerParams p;
  std::string error;
  EXPECT_FALSE(loadParamsYaml("/nonexistent/planner.yaml", p, error));
  EXPECT_FALSE(error.empty());
  const std::string path = testing::TempDir() + "/bad_planner.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("turning_radius: fast\n", f);
  std::fclose(f);
  error.clear();
  EXPECT_FALSE(loadParamsYaml(path, p, error));
  EXPECT_NE(error.find("turning_radius"), std::string::npos) << error;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
