// The shipped configuration loads through the YAML loader and validates; bad values are refused
// with their name and value.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "explorer_frontiers/params_yaml.h"

using namespace explorer_frontiers;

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
