#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

#include "explorer/exploration_report.h"

using explorer::ExplorationReport;

TEST(ExplorationReport, DistanceIgnoresJumps)
{
  ExplorationReport r(0.05);
  r.addPose(0.0, {0, 0, 0});
  r.addPose(1.0, {1, 0, 0});
  r.addPose(1.5, {1.01, 0, 0});  // below the spacing: not stored, not lost either
  r.addPose(2.0, {2, 0, 0});
  r.addPose(3.0, {10, 0, 0});  // a teleport
  r.addPose(4.0, {10, 0.5, 0});
  EXPECT_NEAR(r.distance(), 2.5, 1e-9);
  EXPECT_EQ(r.path().size(), 5u);
  r.addPose(5.0, {std::nan(""), 0, 0});
  EXPECT_NEAR(r.distance(), 2.5, 1e-9);
}

TEST(ExplorationReport, TimeToFractionOfTheFinalArea)
{
  ExplorationReport r;
  r.addCoverage(0, 0, 0);
  r.addCoverage(10, 40, 50);
  r.addCoverage(20, 80, 90);
  r.addCoverage(30, 90, 99);
  r.addCoverage(40, 91, 100);
  EXPECT_DOUBLE_EQ(r.timeToFraction(0.5), 10.0);
  EXPECT_DOUBLE_EQ(r.timeToFraction(0.9), 20.0);
  EXPECT_DOUBLE_EQ(r.timeToFraction(0.95), 30.0);
  EXPECT_DOUBLE_EQ(r.timeToFraction(0.99), 30.0);
  EXPECT_DOUBLE_EQ(r.timeToFraction(1.0), 40.0);
  EXPECT_DOUBLE_EQ(ExplorationReport().timeToFraction(0.5), -1.0);
}

TEST(ExplorationReport, MeasureCoverageUsesTheThresholds)
{
  explorer_core::GridGeometry g;
  g.width = 10;
  g.height = 10;
  g.resolution = 0.1;
  explorer_core::OccupancyGrid grid(g, explorer_core::kUnknown);
  for (int x = 0; x < 10; ++x)
    grid.at(x, 0) = 10;  // probabilistic free
  grid.at(0, 1) = 90;
  grid.at(1, 1) = 50;  // unknown
  const auto c = explorer::measureCoverage(grid, explorer_core::OccupancyThresholds());
  EXPECT_NEAR(c.known_free_m2, 0.10, 1e-9);
  EXPECT_NEAR(c.known_m2, 0.11, 1e-9);
}

TEST(ExplorationReport, WritesTheFilesOfTheInterface)
{
  char tmpl[] = "/tmp/explorer_report_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  ExplorationReport r;
  r.addPose(0, {0, 0, 0});
  r.addPose(1, {1, 0, 0});
  r.addCoverage(1, 4, 5);
  std::string error;
  ASSERT_TRUE(r.writeCoverageCsv(dir + "/coverage.csv", error)) << error;
  ASSERT_TRUE(r.writePathCsv(dir + "/path.csv", error)) << error;
  ExplorationReport::Summary s;
  s.outcome = "complete";
  s.sim_time_s = 12.5;
  ASSERT_TRUE(r.writeSummaryYaml(dir + "/summary.yaml", s, error)) << error;
  std::ifstream csv(dir + "/coverage.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header, "sim_time_s,known_free_m2,known_m2,distance_m");
  EXPECT_EQ(row, "1.000,4.000,5.000,1.000");
  std::stringstream summary;
  summary << std::ifstream(dir + "/summary.yaml").rdbuf();
  for (const char* key : {"outcome: complete", "sim_time_s: 12.50", "distance_m: 1.00", "collisions: 0", "replans:",
                          "planning_failures:", "known_free_m2: 4.00", "t50_s: 1.00", "t99_s: 1.00"})
    EXPECT_NE(summary.str().find(key), std::string::npos) << key << " missing from\n" << summary.str();
  EXPECT_FALSE(r.writeSummaryYaml(dir + "/no/such/dir/summary.yaml", s, error));
  EXPECT_NE(error.find("no/such/dir"), std::string::npos);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(ExplorationReport, AResumedReportGoesOnFromTheEarlierRun)
{
  char tmpl[] = "/tmp/explorer_report_resume_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  // The first run: 2 m in 20 s, 2 collisions, 3 goals; stopped (or checkpointed) there.
  ExplorationReport first;
  first.addPose(0, {0, 0, 0});
  first.addPose(10, {1, 0, 0});
  first.addPose(20, {1, 1, 0});
  first.addCoverage(0, 1, 2);
  first.addCoverage(20, 8, 10);
  ExplorationReport::Summary s1;
  s1.outcome = "running";
  s1.sim_time_s = 20;
  s1.collisions = 2;
  s1.goals = 3;
  s1.replans = 4;
  s1.planning_failures = 1;
  std::string error;
  ASSERT_TRUE(first.writeCoverageCsv(dir + "/coverage.csv", error)) << error;
  ASSERT_TRUE(first.writePathCsv(dir + "/path.csv", error)) << error;
  ASSERT_TRUE(first.writeSummaryYaml(dir + "/summary.yaml", s1, error)) << error;

  // The second run counts its own time from 0; the report places it after the first's 20 s.
  ExplorationReport second;
  ASSERT_TRUE(second.resume(dir, error)) << error;
  EXPECT_DOUBLE_EQ(second.timeOffset(), 20.0);
  EXPECT_NEAR(second.distance(), 2.0, 1e-9);
  ASSERT_EQ(second.path().size(), 3u);
  ASSERT_EQ(second.coverage().size(), 2u);
  second.addPose(0, {1, 1, 0});  // where the first stopped: no distance, no jump
  second.addPose(5, {1, 2, 0});
  second.addPose(6, {9, 9, 0});  // a jump (a pose far from the last) is not driven
  second.addCoverage(5, 12, 20);
  EXPECT_NEAR(second.distance(), 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(second.path().back().time, 26.0);
  EXPECT_DOUBLE_EQ(second.coverage().back().time, 25.0);
  // t50 of the final 20 m2 is the second run's sample at 25 s; t50 of a bound met earlier is earlier.
  EXPECT_DOUBLE_EQ(second.timeToFraction(0.5), 20.0);
  EXPECT_DOUBLE_EQ(second.timeToFraction(0.6), 25.0);

  ExplorationReport::Summary s2;
  s2.outcome = "complete";
  s2.sim_time_s = 6;
  s2.collisions = 1;
  s2.goals = 2;
  ASSERT_TRUE(second.writeSummaryYaml(dir + "/summary.yaml", s2, error)) << error;
  std::stringstream summary;
  summary << std::ifstream(dir + "/summary.yaml").rdbuf();
  for (const char* key : {"outcome: complete", "sim_time_s: 26.00", "distance_m: 3.00", "collisions: 3",
                          "goals: 5", "replans: 4", "planning_failures: 1"})
    EXPECT_NE(summary.str().find(key), std::string::npos) << key << " missing from\n" << summary.str();

  // A malformed file is named with its line, and the report stays empty.
  std::ofstream(dir + "/coverage.csv") << "sim_time_s,known_free_m2,known_m2,distance_m\n0,1,2,0\n5,x,2,0\n";
  ExplorationReport third;
  EXPECT_FALSE(third.resume(dir, error));
  EXPECT_NE(error.find("coverage.csv: line 3"), std::string::npos) << error;
  EXPECT_TRUE(third.path().empty());
  EXPECT_DOUBLE_EQ(third.timeOffset(), 0.0);
  std::ofstream(dir + "/coverage.csv") << "sim_time_s,known_free_m2,known_m2,distance_m\n";
  std::ofstream(dir + "/summary.yaml") << "outcome: running\nsim_time_s: 20\n";
  EXPECT_FALSE(third.resume(dir, error));
  EXPECT_NE(error.find("summary.yaml: collisions: missing"), std::string::npos) << error;
  std::system(("rm -rf '" + dir + "'").c_str());
  EXPECT_FALSE(third.resume(dir, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
