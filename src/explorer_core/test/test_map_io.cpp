#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <unistd.h>

#include "explorer_core/map_io.h"
#include "temp_dir_test.h"

using explorer_core::LoadedMap;
using explorer_core::OccupancyThresholds;

namespace
{
class MapIoTest : public explorer_core_test::TempDirTest
{
protected:
  /// A 3x2 image: top row 0 (black), 205 (grey), 254 (white); bottom row 254, 254, 128.
  std::string writeImage(const std::string& name)
  {
    cv::Mat img(2, 3, CV_8U);
    img.at<uint8_t>(0, 0) = 0;
    img.at<uint8_t>(0, 1) = 205;
    img.at<uint8_t>(0, 2) = 254;
    img.at<uint8_t>(1, 0) = 254;
    img.at<uint8_t>(1, 1) = 254;
    img.at<uint8_t>(1, 2) = 128;
    cv::imwrite(dir_ + "/" + name, img);
    return name;
  }

  std::string yaml(const std::string& image, const std::string& extra = "mode: trinary\n")
  {
    return "image: " + image + "\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n" +
           "occupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
  }

};
}  // namespace

TEST_F(MapIoTest, TrinaryRowOrderAndOrigin)
{
  const std::string path = write("m.yaml", yaml(writeImage("m.png")));
  LoadedMap map;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(path, map, error)) << error;
  const auto& g = map.grid.geometry;
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_DOUBLE_EQ(g.resolution, 0.1);
  EXPECT_DOUBLE_EQ(g.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin_y, 2.0);
  // Image top row is the grid's last row.
  EXPECT_EQ(map.grid.at(0, 1), 100);
  EXPECT_EQ(map.grid.at(1, 1), -1);
  EXPECT_EQ(map.grid.at(2, 1), 0);
  EXPECT_EQ(map.grid.at(0, 0), 0);
  EXPECT_EQ(map.grid.at(2, 0), -1);  // occ = 127/255 = 0.498: between the thresholds
}

TEST_F(MapIoTest, ScaleModeAndNegate)
{
  const std::string img = writeImage("m.png");
  LoadedMap map;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(write("s.yaml", yaml(img, "mode: scale\n")), map, error)) << error;
  const double occ = 127.0 / 255.0;
  EXPECT_EQ(map.grid.at(2, 0), static_cast<int>(1 + 98 * (occ - 0.196) / (0.65 - 0.196)));
  std::string negated = yaml(img);
  negated.replace(negated.find("negate: 0"), 9, "negate: 1");
  ASSERT_TRUE(explorer_core::loadMap(write("n.yaml", negated), map, error)) << error;
  EXPECT_EQ(map.grid.at(0, 1), 0);    // black is free when negated
  EXPECT_EQ(map.grid.at(2, 1), 100);  // white is occupied
}

TEST_F(MapIoTest, RawMode)
{
  LoadedMap map;
  std::string error;
  ASSERT_TRUE(explorer_core::loadMap(write("r.yaml", yaml(writeImage("m.png"), "mode: raw\n")), map, error));
  EXPECT_EQ(map.grid.at(2, 0), static_cast<int8_t>(128));
  EXPECT_EQ(map.grid.at(0, 1), 0);
}

TEST_F(MapIoTest, SaveThenLoadRoundTrip)
{
  explorer_core::GridGeometry g;
  g.width = 7;
  g.height = 5;
  g.resolution = 0.05;
  g.origin_x = -3.25;
  g.origin_y = 1.5;
  explorer_core::OccupancyGrid grid(g, explorer_core::kUnknown);
  grid.at(0, 0) = 0;
  grid.at(6, 4) = 100;
  grid.at(3, 2) = 12;  // a SLAM probability: free
  grid.at(4, 2) = 80;  // occupied
  std::string error;
  ASSERT_TRUE(explorer_core::saveMap(grid, dir_ + "/saved", OccupancyThresholds(), error)) << error;
  LoadedMap map;
  ASSERT_TRUE(explorer_core::loadMap(dir_ + "/saved.yaml", map, error)) << error;
  EXPECT_EQ(map.grid.geometry.width, 7);
  EXPECT_EQ(map.grid.geometry.height, 5);
  EXPECT_NEAR(map.grid.geometry.origin_x, -3.25, 1e-9);
  EXPECT_NEAR(map.grid.geometry.origin_y, 1.5, 1e-9);
  EXPECT_EQ(map.grid.at(0, 0), 0);
  EXPECT_EQ(map.grid.at(6, 4), 100);
  EXPECT_EQ(map.grid.at(3, 2), 0);
  EXPECT_EQ(map.grid.at(4, 2), 100);
  EXPECT_EQ(map.grid.at(1, 1), -1);
}

TEST_F(MapIoTest, BadFilesNameTheFileAndField)
{
  LoadedMap map;
  std::string error;
  const std::string img = writeImage("m.png");

  EXPECT_FALSE(explorer_core::loadMap(dir_ + "/absent.yaml", map, error));
  EXPECT_NE(error.find("absent.yaml"), std::string::npos) << error;

  EXPECT_FALSE(explorer_core::loadMap(write("bad.yaml", "image: [unclosed\n"), map, error));
  EXPECT_NE(error.find("bad.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("malformed"), std::string::npos) << error;

  std::string no_res = yaml(img);
  no_res.replace(no_res.find("resolution: 0.1\n"), 16, "");
  EXPECT_FALSE(explorer_core::loadMap(write("nores.yaml", no_res), map, error));
  EXPECT_NE(error.find("resolution: missing"), std::string::npos) << error;

  std::string neg_res = yaml(img);
  neg_res.replace(neg_res.find("0.1\n"), 4, "-0.1\n");
  EXPECT_FALSE(explorer_core::loadMap(write("negres.yaml", neg_res), map, error));
  EXPECT_NE(error.find("resolution"), std::string::npos) << error;

  std::string text_res = yaml(img);
  text_res.replace(text_res.find("0.1\n"), 4, "fine\n");
  EXPECT_FALSE(explorer_core::loadMap(write("textres.yaml", text_res), map, error));
  EXPECT_NE(error.find("resolution"), std::string::npos) << error;

  EXPECT_FALSE(explorer_core::loadMap(write("noimg.yaml", yaml("missing.pgm")), map, error));
  EXPECT_NE(error.find("image"), std::string::npos) << error;
  EXPECT_NE(error.find("missing.pgm"), std::string::npos) << error;

  write("garbage.pgm", "this is not an image");
  EXPECT_FALSE(explorer_core::loadMap(write("garbage.yaml", yaml("garbage.pgm")), map, error));
  EXPECT_NE(error.find("garbage.pgm"), std::string::npos) << error;

  std::string rotated = yaml(img);
  rotated.replace(rotated.find("2.0, 0.0]"), 9, "2.0, 0.5]");
  EXPECT_FALSE(explorer_core::loadMap(write("rot.yaml", rotated), map, error));
  EXPECT_NE(error.find("origin"), std::string::npos) << error;

  EXPECT_FALSE(explorer_core::loadMap(write("mode.yaml", yaml(img, "mode: fancy\n")), map, error));
  EXPECT_NE(error.find("mode"), std::string::npos) << error;
}

TEST_F(MapIoTest, SaveRefusesAnInvalidGridAndKeepsTheOldMap)
{
  explorer_core::GridGeometry g;
  g.width = 2;
  g.height = 2;
  explorer_core::OccupancyGrid good(g, 0);
  std::string error;
  ASSERT_TRUE(explorer_core::saveMap(good, dir_ + "/keep", OccupancyThresholds(), error));
  explorer_core::OccupancyGrid bad(g, 0);
  bad.data.resize(3);
  EXPECT_FALSE(explorer_core::saveMap(bad, dir_ + "/keep", OccupancyThresholds(), error));
  LoadedMap map;
  EXPECT_TRUE(explorer_core::loadMap(dir_ + "/keep.yaml", map, error)) << error;
  EXPECT_FALSE(explorer_core::saveMap(good, dir_ + "/no/such/dir/map", OccupancyThresholds(), error));
  EXPECT_NE(error.find("no/such/dir"), std::string::npos) << error;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
