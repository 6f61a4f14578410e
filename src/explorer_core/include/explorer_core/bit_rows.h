// Grid rows packed 64 cells to a word, and the inflated obstacles streamed row by row in that form,
// so that whole-grid passes cost a few word operations per 64 cells. No ROS here.
#pragma once

#include <cstdint>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/inflation.h"

namespace explorer_core
{
/// 64-bit words of a packed row of `width` cells: bit (x & 63) of word (x >> 6) is cell x.
inline int packedWords(int width) { return (width + 63) >> 6; }

/**
 * Classifies one grid row (`width` int8 cells) into packed bit masks of free, unknown and
 * occupied cells (OccupancyThresholds); bits past `width` are 0. Any output may be null.
 */
void packRow(const int8_t* row, int width, const OccupancyThresholds& thresholds, uint64_t* free_bits,
             uint64_t* unknown_bits, uint64_t* occupied_bits);

/// out = in | in shifted one cell left | one cell right (a 1x3 dilation); out must not alias in.
void dilateRowBits(const uint64_t* in, int words, uint64_t* out);

/**
 * The inflated obstacle mask of a grid (the set of inflate() and nearObstacle(): cells whose
 * centre lies within the disc of an occupied cell's centre), produced one packed row at a time.
 * A disc is the union of its row spans, so row y is the OR over dy of the occupied bits of row
 * y + dy dilated horizontally by half_width[dy]; each grid row is packed and dilated once, in a
 * ring of 2R + 2 rows. The grid must outlive the stream.
 */
class InflatedRowStream
{
public:
  InflatedRowStream(const OccupancyGrid& grid, const OccupancyThresholds& thresholds, const CellDisc& disc);

  /**
   * Packed inflated bits of row y (0 <= y < height). Successive calls must not decrease y (the
   * cheap case is y, y + 1, ...). The pointer is valid until the next call.
   */
  const uint64_t* row(int y);

  /**
   * Feed mode, instead of row(): hands over the packed occupied bits of the next row (0, 1, ...),
   * e.g. from a packRow() the caller does anyway, so that the grid is read once.
   */
  void push(const uint64_t* occupied);
  /// Feed mode: inflated bits of row y, once rows up to min(height - 1, y + R) and at most one
  /// further were pushed (the ring holds 2R + 2 rows). Valid until the next call.
  const uint64_t* inflated(int y);

  int words() const { return words_; }
  int radius() const { return radius_; }

private:
  /// Dilations 0..R of row r's occupied bits, in ring slot r mod (2R + 2).
  uint64_t* slot(int r, int w) { return ring_.data() + ((static_cast<std::size_t>(r % ring_rows_) * (radius_ + 1) + w) * words_); }
  void load(int r);
  void dilate(int r);

  const OccupancyGrid& grid_;
  OccupancyThresholds thresholds_;
  CellDisc disc_;
  int words_{0};
  int radius_{0};
  int ring_rows_{1};
  int loaded_up_to_{-1};  ///< rows [loaded_up_to_ - 2R, loaded_up_to_] are in the ring
  std::vector<uint64_t> ring_;
  std::vector<uint64_t> out_;
};

}  // namespace explorer_core
