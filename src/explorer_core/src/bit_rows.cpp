#include "explorer_core/bit_rows.h"

#include <algorithm>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace explorer_core
{
void packRow(const int8_t* row, int width, const OccupancyThresholds& t, uint64_t* free_bits, uint64_t* unknown_bits,
             uint64_t* occupied_bits)
{
  const int words = packedWords(width);
  const uint8_t fm = static_cast<uint8_t>(t.free_max);
  const int8_t om = static_cast<int8_t>(t.occupied_min);
  for (int k = 0; k < words; ++k)
  {
    const int x0 = k * 64;
    uint64_t f = 0, o = 0, valid;
    int x = x0;
#if defined(__SSE2__)
    if (x0 + 64 <= width)
    {
      // Free: unsigned v <= free_max (negative values wrap above 127); occupied: signed v >= om.
      const __m128i vfm = _mm_set1_epi8(static_cast<char>(fm));
      const __m128i vom = _mm_set1_epi8(static_cast<char>(om - 1));
      for (int q = 0; q < 4; ++q)
      {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x0 + 16 * q));
        const __m128i isf = _mm_cmpeq_epi8(_mm_min_epu8(v, vfm), v);
        const __m128i iso = _mm_cmpgt_epi8(v, vom);
        f |= static_cast<uint64_t>(static_cast<uint16_t>(_mm_movemask_epi8(isf))) << (16 * q);
        o |= static_cast<uint64_t>(static_cast<uint16_t>(_mm_movemask_epi8(iso))) << (16 * q);
      }
      x = x0 + 64;
    }
#endif
    for (; x < std::min(width, x0 + 64); ++x)
    {
      const int8_t v = row[x];
      f |= static_cast<uint64_t>(static_cast<uint8_t>(v) <= fm) << (x - x0);
      o |= static_cast<uint64_t>(v >= om) << (x - x0);
    }
    const int n = std::min(64, width - x0);
    valid = n == 64 ? ~0ull : ((1ull << n) - 1);
    if (free_bits)
      free_bits[k] = f;
    if (occupied_bits)
      occupied_bits[k] = o;
    if (unknown_bits)
      unknown_bits[k] = ~(f | o) & valid;
  }
}

void dilateRowBits(const uint64_t* in, int words, uint64_t* out)
{
  for (int k = 0; k < words; ++k)
  {
    const uint64_t prev = k > 0 ? in[k - 1] : 0;
    const uint64_t next = k + 1 < words ? in[k + 1] : 0;
    out[k] = in[k] | (in[k] << 1) | (prev >> 63) | (in[k] >> 1) | (next << 63);
  }
}

InflatedRowStream::InflatedRowStream(const OccupancyGrid& grid, const OccupancyThresholds& thresholds,
                                     const CellDisc& disc)
  : grid_(grid), thresholds_(thresholds), disc_(disc)
{
  words_ = packedWords(grid.geometry.width);
  radius_ = disc.radius_cells;
  ring_rows_ = 2 * radius_ + 2;  // the window of 2R + 1 rows, plus one row of look-ahead in feed mode
  ring_.assign(static_cast<std::size_t>(ring_rows_) * (radius_ + 1) * words_, 0);
  out_.assign(words_, 0);
}

void InflatedRowStream::dilate(int r)
{
  for (int w = 1; w <= radius_; ++w)
    dilateRowBits(slot(r, w - 1), words_, slot(r, w));
}

void InflatedRowStream::load(int r)
{
  uint64_t* d0 = slot(r, 0);
  if (r < grid_.geometry.height)
    packRow(grid_.data.data() + static_cast<std::size_t>(r) * grid_.geometry.width, grid_.geometry.width, thresholds_,
            nullptr, nullptr, d0);
  else
    std::fill(d0, d0 + words_, 0);
  dilate(r);
}

void InflatedRowStream::push(const uint64_t* occupied)
{
  const int r = ++loaded_up_to_;
  std::copy(occupied, occupied + words_, slot(r, 0));
  dilate(r);
}

const uint64_t* InflatedRowStream::inflated(int y)
{
  std::fill(out_.begin(), out_.end(), 0);
  for (int dy = -radius_; dy <= radius_; ++dy)
  {
    const int r = y + dy;
    if (r < 0 || r >= grid_.geometry.height || r > loaded_up_to_)
      continue;
    const uint64_t* src = slot(r, disc_.half_width[dy + radius_]);
    for (int k = 0; k < words_; ++k)
      out_[k] |= src[k];
  }
  return out_.data();
}

const uint64_t* InflatedRowStream::row(int y)
{
  // Rows y - R .. y + R must be in the ring; rows above the grid contribute nothing.
  const int need = y + radius_;
  const int from = std::max(loaded_up_to_ + 1, need - 2 * radius_);
  for (int r = from; r <= need; ++r)
    if (r >= 0)
      load(r);
  loaded_up_to_ = std::max(loaded_up_to_, need);
  return inflated(y);
}

}  // namespace explorer_core
