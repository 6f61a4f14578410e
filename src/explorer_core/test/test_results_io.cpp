#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "explorer_core/results_io.h"
#include "temp_dir_test.h"

using explorer_core::TimedPose;

namespace
{
using ResultsIoTest = explorer_core_test::TempDirTest;

TEST_F(ResultsIoTest, APathReadsBackAsWritten)
{
  const std::vector<TimedPose> path{{0.0, {1.0, 2.0, 0.5}}, {1.5, {1.25, -2.0, -3.0}}, {2.0, {0.0, 0.0, 0.0}}};
  std::string error;
  ASSERT_TRUE(explorer_core::writePathCsv(dir_ + "/path.csv", path, error)) << error;
  std::vector<TimedPose> back;
  ASSERT_TRUE(explorer_core::readPathCsv(dir_ + "/path.csv", back, error)) << error;
  ASSERT_EQ(back.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(back[i].time, path[i].time);
    EXPECT_DOUBLE_EQ(back[i].pose.x, path[i].pose.x);
    EXPECT_DOUBLE_EQ(back[i].pose.y, path[i].pose.y);
    EXPECT_DOUBLE_EQ(back[i].pose.yaw, path[i].pose.yaw);
  }
  TimedPose last;
  ASSERT_TRUE(explorer_core::readResumePose(dir_, last, error)) << error;
  EXPECT_DOUBLE_EQ(last.time, 2.0);
  EXPECT_DOUBLE_EQ(last.pose.x, 0.0);
}

TEST_F(ResultsIoTest, ABadPathFileIsRefusedNamingTheFileAndTheLine)
{
  std::vector<TimedPose> path;
  std::string error;
  EXPECT_FALSE(explorer_core::readPathCsv(dir_ + "/missing.csv", path, error));
  EXPECT_NE(error.find("missing.csv: cannot open"), std::string::npos) << error;

  write("header.csv", "t,x,y\n0,1,2,3\n");
  EXPECT_FALSE(explorer_core::readPathCsv(dir_ + "/header.csv", path, error));
  EXPECT_NE(error.find("header.csv: line 1"), std::string::npos) << error;

  for (const std::string row : {"1,2,3", "1,2,3,4,5", "1,2,x,4", "1,2,3,", "1,2,nan,4", "1,,3,4"})
  {
    write("row.csv", "sim_time_s,x,y,yaw\n0,0,0,0\n" + row + "\n");
    EXPECT_FALSE(explorer_core::readPathCsv(dir_ + "/row.csv", path, error)) << row;
    EXPECT_NE(error.find("row.csv: line 3"), std::string::npos) << row << ": " << error;
    EXPECT_NE(error.find(row), std::string::npos) << error;
  }

  write("back.csv", "sim_time_s,x,y,yaw\n5,0,0,0\n4,0,0,0\n");
  EXPECT_FALSE(explorer_core::readPathCsv(dir_ + "/back.csv", path, error));
  EXPECT_NE(error.find("goes back"), std::string::npos) << error;

  // A folder whose path has no pose: nothing to resume from.
  write("path.csv", "sim_time_s,x,y,yaw\n");
  TimedPose last;
  EXPECT_FALSE(explorer_core::readResumePose(dir_, last, error));
  EXPECT_NE(error.find("no pose recorded"), std::string::npos) << error;
}

TEST_F(ResultsIoTest, AnAtomicWriteLeavesTheOldFileWhenItCannotFinish)
{
  const std::string file = write("report.txt", "old\n");
  std::string error;
  // A folder in place of the temporary file: the write cannot open it, and the old file stays.
  ASSERT_EQ(::mkdir((file + ".tmp").c_str(), 0755), 0);
  EXPECT_FALSE(explorer_core::writeFileAtomically(file, [](std::ostream& f) { f << "new\n"; }, error));
  EXPECT_NE(error.find("report.txt"), std::string::npos) << error;
  std::ifstream in(file);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "old");
  ::rmdir((file + ".tmp").c_str());
  ASSERT_TRUE(explorer_core::writeFileAtomically(file, [](std::ostream& f) { f << "new\n"; }, error)) << error;
  std::ifstream again(file);
  std::getline(again, content);
  EXPECT_EQ(content, "new");
}

}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
