// PlannerParams: validation, and every shipped config file through the YAML loader.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "explorer_planner/planner_params.h"

using namespace explorer_planner;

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
