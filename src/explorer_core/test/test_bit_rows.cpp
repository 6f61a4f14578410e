#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "explorer_core/bit_rows.h"
#include "explorer_core/inflation.h"

using explorer_core::GridGeometry;
using explorer_core::OccupancyGrid;
using explorer_core::OccupancyThresholds;

namespace
{
bool bit(const uint64_t* bits, int x) { return (bits[x >> 6] >> (x & 63)) & 1u; }

OccupancyGrid randomGrid(int w, int h, std::mt19937& rng)
{
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.05;
  OccupancyGrid grid(g, 0);
  std::uniform_int_distribution<int> u(-1, 100);
  std::uniform_int_distribution<int> pick(0, 99);
  for (auto& v : grid.data)
  {
    const int p = pick(rng);
    v = static_cast<int8_t>(p < 4 ? 100 : (p < 20 ? -1 : (p < 30 ? u(rng) : 0)));
  }
  return grid;
}
}  // namespace

TEST(PackRow, MatchesThresholdsForEveryValueAndWidth)
{
  const OccupancyThresholds t{25, 65};
  for (int width : {1, 63, 64, 65, 130, 200})
  {
    std::vector<int8_t> row(width);
    for (int x = 0; x < width; ++x)
      row[x] = static_cast<int8_t>(x % 102 - 1);  // -1 .. 100
    std::vector<uint64_t> f(explorer_core::packedWords(width)), u(f.size()), o(f.size());
    explorer_core::packRow(row.data(), width, t, f.data(), u.data(), o.data());
    for (int x = 0; x < width; ++x)
    {
      EXPECT_EQ(bit(f.data(), x), t.isFree(row[x])) << width << " " << x;
      EXPECT_EQ(bit(u.data(), x), t.isUnknown(row[x])) << width << " " << x;
      EXPECT_EQ(bit(o.data(), x), t.isOccupied(row[x])) << width << " " << x;
    }
    for (int x = width; x < 64 * static_cast<int>(f.size()); ++x)
      EXPECT_FALSE(bit(f.data(), x) || bit(u.data(), x) || bit(o.data(), x)) << "padding bit " << x;
  }
}

TEST(PackRow, EveryByteValueAndThresholdsOnWideRows)
{
  // Wide rows go through the vector kernels (the best the CPU offers), their tails through the
  // scalar code; both must agree with OccupancyThresholds for every byte, valid or not.
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(-128, 127);
  for (const OccupancyThresholds t : {OccupancyThresholds{25, 65}, OccupancyThresholds{0, 100},
                                      OccupancyThresholds{50, 51}, OccupancyThresholds{100, 100}})
    for (int width : {256, 4000, 4033})
    {
      std::vector<int8_t> row(width);
      for (int x = 0; x < width; ++x)
        row[x] = static_cast<int8_t>(x < 256 ? x - 128 : byte(rng));
      std::vector<uint64_t> f(explorer_core::packedWords(width)), u(f.size()), o(f.size());
      explorer_core::packRow(row.data(), width, t, f.data(), u.data(), o.data());
      for (int x = 0; x < width; ++x)
      {
        ASSERT_EQ(bit(f.data(), x), t.isFree(row[x])) << "seed " << seed << " width " << width << " x " << x;
        ASSERT_EQ(bit(u.data(), x), t.isUnknown(row[x])) << "seed " << seed << " width " << width << " x " << x;
        ASSERT_EQ(bit(o.data(), x), t.isOccupied(row[x])) << "seed " << seed << " width " << width << " x " << x;
      }
      for (int x = width; x < 64 * static_cast<int>(f.size()); ++x)
        ASSERT_FALSE(bit(f.data(), x) || bit(u.data(), x) || bit(o.data(), x)) << "padding bit " << x;
    }
}

TEST(DilateRowBits, MatchesPerCellDilation)
{
  const unsigned seed = 5;
  std::mt19937_64 rng(seed);
  for (int words : {1, 2, 3, 63})
  {
    std::vector<uint64_t> in(words), out(words);
    for (auto& w : in)
      w = rng() & rng();  // sparse-ish bits
    explorer_core::dilateRowBits(in.data(), words, out.data());
    const int n = 64 * words;
    for (int x = 0; x < n; ++x)
    {
      const bool want = bit(in.data(), x) || (x > 0 && bit(in.data(), x - 1)) || (x + 1 < n && bit(in.data(), x + 1));
      ASSERT_EQ(bit(out.data(), x), want) << "seed " << seed << " words " << words << " x " << x;
    }
  }
}

TEST(InflatedRowStream, MatchesInflate)
{
  const unsigned seed = 4242;
  std::mt19937 rng(seed);
  const OccupancyThresholds t;
  for (const double radius : {0.0, 0.05, 0.227, 0.6})
    for (int width : {64, 97, 150})
    {
      const OccupancyGrid grid = randomGrid(width, 37, rng);
      const cv::Mat want = explorer_core::inflate(explorer_core::obstacleMask(grid, t), radius, 0.05);
      explorer_core::InflatedRowStream s(grid, t, explorer_core::CellDisc::make(radius, 0.05));
      for (int y = 0; y < grid.geometry.height; ++y)
      {
        const uint64_t* bits = s.row(y);
        for (int x = 0; x < width; ++x)
          ASSERT_EQ(bit(bits, x), want.at<uint8_t>(y, x) != 0)
              << "seed " << seed << " radius " << radius << " width " << width << " cell " << x << "," << y;
      }
    }
}

TEST(InflatedRowStream, RowsMaySkipAhead)
{
  std::mt19937 rng(7);
  const OccupancyThresholds t;
  const OccupancyGrid grid = randomGrid(80, 50, rng);
  const cv::Mat want = explorer_core::inflate(explorer_core::obstacleMask(grid, t), 0.2, 0.05);
  explorer_core::InflatedRowStream s(grid, t, explorer_core::CellDisc::make(0.2, 0.05));
  for (int y : {3, 4, 20, 21, 49})
  {
    const uint64_t* bits = s.row(y);
    for (int x = 0; x < 80; ++x)
      ASSERT_EQ(bit(bits, x), want.at<uint8_t>(y, x) != 0) << x << "," << y;
  }
}

TEST(InflatedRowStream, FeedModeMatchesInflate)
{
  std::mt19937 rng(99);
  const OccupancyThresholds t;
  // Each radius with rows pushed exactly R ahead, or one further (allowed).
  const std::pair<double, int> cases[] = {{0.0, 0}, {0.0, 1}, {0.227, 0}, {0.227, 1}, {0.5, 1}};
  for (const auto& [radius, ahead] : cases)
  {
    const OccupancyGrid grid = randomGrid(130, 41, rng);
    const cv::Mat want = explorer_core::inflate(explorer_core::obstacleMask(grid, t), radius, 0.05);
    explorer_core::InflatedRowStream s(grid, t, explorer_core::CellDisc::make(radius, 0.05));
    const int words = explorer_core::packedWords(130), r = s.radius();
    std::vector<uint64_t> occ(words);
    int pushed = 0;
    for (int y = 0; y < grid.geometry.height; ++y)
    {
      for (; pushed < std::min(grid.geometry.height, y + r + 1 + ahead); ++pushed)
      {
        explorer_core::packRow(grid.data.data() + pushed * 130, 130, t, nullptr, nullptr, occ.data());
        s.push(occ.data());
      }
      const uint64_t* bits = s.inflated(y);
      for (int x = 0; x < 130; ++x)
        ASSERT_EQ(bit(bits, x), want.at<uint8_t>(y, x) != 0) << "radius " << radius << " ahead " << ahead << " cell " << x << "," << y;
    }
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
