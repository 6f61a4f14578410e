#include <gtest/gtest.h>

#include "explorer/polygon.h"

TEST(Polygon, EvenOddRule)
{
  // An L-shaped room: the notch (2..4, 2..4) is outside.
  const std::vector<explorer::Point2> l{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(explorer::insidePolygon(l, 1, 1));
  EXPECT_TRUE(explorer::insidePolygon(l, 3, 1));
  EXPECT_TRUE(explorer::insidePolygon(l, 1, 3));
  EXPECT_FALSE(explorer::insidePolygon(l, 3, 3));
  EXPECT_FALSE(explorer::insidePolygon(l, -1, 1));
  EXPECT_FALSE(explorer::insidePolygon(l, 5, 5));
}

TEST(Polygon, FewerThanThreePointsBoundNothing)
{
  EXPECT_TRUE(explorer::insidePolygon({}, 100, -100));
  EXPECT_TRUE(explorer::insidePolygon({{0, 0}, {1, 1}}, 100, -100));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
