// Maps the office world from a drive along maps/office_route.yaml with scans ray-cast on the world
// (explorer_core::castRay, as the simulator does, plus seeded Gaussian noise) and compares the map
// with the world. The same check as the office rostest, without ROS, so model changes show at once.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "explorer_core/map_io.h"
#include "explorer_core/ray_casting.h"
#include "explorer_mapping/log_odds_mapper.h"
#include "map_agreement.h"

using explorer_core::OccupancyGrid;
using explorer_core::Pose2D;
using explorer_mapping::LogOddsMapper;
using explorer_mapping::MapperParams;
using explorer_mapping::RangeScan;

using explorer_mapping_test::Agreement;

TEST(OfficeMapping, DriveAlongTheRouteAgreesWithTheWorld)
{
  explorer_core::LoadedMap world;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(std::string(MAPS_DIR) + "/office.yaml", world, error)) << error;
  const YAML::Node route = YAML::LoadFile(std::string(MAPS_DIR) + "/office_route.yaml");
  ASSERT_TRUE(route["waypoints"] && route["waypoints"].size() >= 2);
  const auto& g = world.grid.geometry;
  auto blocked = [&](int cx, int cy) { return !explorer_core::OccupancyThresholds{}.isFree(world.grid.at(cx, cy)); };

  MapperParams p;
  LogOddsMapper mapper(p);
  const unsigned seed = 1;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);  // the simulator's default
  RangeScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2.0 * M_PI / 360.0;
  scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
  scan.range_min = 0.15;
  scan.range_max = 12.0;
  scan.ranges.resize(360);

  // 0.5 m/s and 1.5 rad/s, 10 scans per second of driving.
  const double step = 0.05, turn_step = 0.15;
  Pose2D pose{route["waypoints"][0][0].as<double>(), route["waypoints"][0][1].as<double>(), 0.0};
  int scans = 0;
  auto scanAt = [&](const Pose2D& q) {
    for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    {
      const double a = q.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const auto hit = explorer_core::castRay(g, q.x, q.y, a, scan.range_max, blocked);
      scan.ranges[i] = hit.hit ? static_cast<float>(std::clamp(hit.range + noise(rng), scan.range_min, scan.range_max)) :
                                 std::numeric_limits<float>::infinity();
    }
    mapper.integrate(q, scan);
    ++scans;
  };
  for (std::size_t k = 1; k < route["waypoints"].size(); ++k)
  {
    const double gx = route["waypoints"][k][0].as<double>(), gy = route["waypoints"][k][1].as<double>();
    const double heading = std::atan2(gy - pose.y, gx - pose.x);
    while (std::abs(explorer_core::normalizeAngle(heading - pose.yaw)) > 1e-9)
    {
      const double d = explorer_core::normalizeAngle(heading - pose.yaw);
      pose.yaw = explorer_core::normalizeAngle(pose.yaw + std::clamp(d, -turn_step, turn_step));
      scanAt(pose);
    }
    while (std::hypot(gx - pose.x, gy - pose.y) > 1e-9)
    {
      const double d = std::min(step, std::hypot(gx - pose.x, gy - pose.y));
      pose.x += d * std::cos(heading);
      pose.y += d * std::sin(heading);
      scanAt(pose);
    }
  }
  const OccupancyGrid map = mapper.exportGrid();
  const Agreement a = explorer_mapping_test::compareWithWorld(map, world.grid);
  std::printf("office: %d scans, %ld of %ld known cells agree (%.4f), %ld of %ld free cells seen (%.3f)\n", scans,
              a.agree, a.known, a.ratio(), a.free_seen, a.free_truth, a.freeSeen());
  std::printf("office: %ld of %ld occupied cells known are occupied\n", a.occ_agree, a.occ_known);
  EXPECT_GE(a.ratio(), 0.98) << "seed " << seed;
  EXPECT_GE(a.freeSeen(), 0.8) << "seed " << seed;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
