#include "explorer_core/bit_rows.h"

#include <algorithm>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace explorer_core
{
namespace
{
/// The last, partial word of a row (and every word where no vector path applies).
inline void packWordScalar(const int8_t* row, int x0, int n, uint8_t fm, int8_t om, uint64_t& f, uint64_t& o)
{
  f = o = 0;
  for (int i = 0; i < n; ++i)
  {
    const int8_t v = row[x0 + i];
    f |= static_cast<uint64_t>(static_cast<uint8_t>(v) <= fm) << i;
    o |= static_cast<uint64_t>(v >= om) << i;
  }
}

inline void store(int k, uint64_t f, uint64_t o, uint64_t valid, uint64_t* free_bits, uint64_t* unknown_bits,
                  uint64_t* occupied_bits)
{
  if (free_bits)
    free_bits[k] = f;
  if (occupied_bits)
    occupied_bits[k] = o;
  if (unknown_bits)
    unknown_bits[k] = ~(f | o) & valid;
}

// Free: unsigned v <= free_max (negative values wrap above 127); occupied: signed v >= occupied_min.
// One kernel per instruction set, chosen once at run time; each packs the whole 64-cell words of a
// row and returns how many it did.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx512bw"))) int packWordsAvx512(const int8_t* row, int full, uint8_t fm, int8_t om,
                                                       uint64_t* free_bits, uint64_t* unknown_bits,
                                                       uint64_t* occupied_bits)
{
  const __m512i vfm = _mm512_set1_epi8(static_cast<char>(fm));
  const __m512i vom = _mm512_set1_epi8(static_cast<char>(om));
  for (int k = 0; k < full; ++k)
  {
    const __m512i v = _mm512_loadu_si512(reinterpret_cast<const void*>(row + 64 * k));
    const uint64_t f = _mm512_cmple_epu8_mask(v, vfm);
    const uint64_t o = _mm512_cmpge_epi8_mask(v, vom);
    store(k, f, o, ~0ull, free_bits, unknown_bits, occupied_bits);
  }
  return full;
}

__attribute__((target("avx2"))) int packWordsAvx2(const int8_t* row, int full, uint8_t fm, int8_t om,
                                                 uint64_t* free_bits, uint64_t* unknown_bits, uint64_t* occupied_bits)
{
  const __m256i vfm = _mm256_set1_epi8(static_cast<char>(fm));
  const __m256i vom = _mm256_set1_epi8(static_cast<char>(om - 1));
  for (int k = 0; k < full; ++k)
  {
    uint64_t f = 0, o = 0;
    for (int q = 0; q < 2; ++q)
    {
      const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + 64 * k + 32 * q));
      const __m256i isf = _mm256_cmpeq_epi8(_mm256_min_epu8(v, vfm), v);
      const __m256i iso = _mm256_cmpgt_epi8(v, vom);
      f |= static_cast<uint64_t>(static_cast<uint32_t>(_mm256_movemask_epi8(isf))) << (32 * q);
      o |= static_cast<uint64_t>(static_cast<uint32_t>(_mm256_movemask_epi8(iso))) << (32 * q);
    }
    store(k, f, o, ~0ull, free_bits, unknown_bits, occupied_bits);
  }
  return full;
}
#endif

int packWordsSse2(const int8_t* row, int full, uint8_t fm, int8_t om, uint64_t* free_bits, uint64_t* unknown_bits,
                  uint64_t* occupied_bits)
{
#if defined(__SSE2__)
  const __m128i vfm = _mm_set1_epi8(static_cast<char>(fm));
  const __m128i vom = _mm_set1_epi8(static_cast<char>(om - 1));
  for (int k = 0; k < full; ++k)
  {
    uint64_t f = 0, o = 0;
    for (int q = 0; q < 4; ++q)
    {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + 64 * k + 16 * q));
      const __m128i isf = _mm_cmpeq_epi8(_mm_min_epu8(v, vfm), v);
      const __m128i iso = _mm_cmpgt_epi8(v, vom);
      f |= static_cast<uint64_t>(static_cast<uint16_t>(_mm_movemask_epi8(isf))) << (16 * q);
      o |= static_cast<uint64_t>(static_cast<uint16_t>(_mm_movemask_epi8(iso))) << (16 * q);
    }
    store(k, f, o, ~0ull, free_bits, unknown_bits, occupied_bits);
  }
  return full;
#else
  (void)row, (void)full, (void)fm, (void)om, (void)free_bits, (void)unknown_bits, (void)occupied_bits;
  return 0;
#endif
}

using PackWords = int (*)(const int8_t*, int, uint8_t, int8_t, uint64_t*, uint64_t*, uint64_t*);

PackWords choosePackWords()
{
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512bw"))
    return packWordsAvx512;
  if (__builtin_cpu_supports("avx2"))
    return packWordsAvx2;
#endif
  return packWordsSse2;
}
}  // namespace

void packRow(const int8_t* row, int width, const OccupancyThresholds& t, uint64_t* free_bits, uint64_t* unknown_bits,
             uint64_t* occupied_bits)
{
  static const PackWords pack_words = choosePackWords();
  const int words = packedWords(width);
  const uint8_t fm = static_cast<uint8_t>(t.free_max);
  const int8_t om = static_cast<int8_t>(t.occupied_min);
  // om - 1 must not wrap in the SSE2/AVX2 kernels (signed compare against om - 1).
  const int done = om > -128 ? pack_words(row, width / 64, fm, om, free_bits, unknown_bits, occupied_bits) : 0;
  for (int k = done; k < words; ++k)
  {
    const int x0 = k * 64;
    const int n = std::min(64, width - x0);
    uint64_t f, o;
    packWordScalar(row, x0, n, fm, om, f, o);
    store(k, f, o, n == 64 ? ~0ull : ((1ull << n) - 1), free_bits, unknown_bits, occupied_bits);
  }
}

void dilateRowBits(const uint64_t* in, int words, uint64_t* out)
{
  if (words <= 0)
    return;
  if (words == 1)
  {
    out[0] = in[0] | (in[0] << 1) | (in[0] >> 1);
    return;
  }
  // The ends apart, so that the middle loop has no branch and vectorises.
  out[0] = in[0] | (in[0] << 1) | (in[0] >> 1) | (in[1] << 63);
  for (int k = 1; k + 1 < words; ++k)
    out[k] = in[k] | (in[k] << 1) | (in[k - 1] >> 63) | (in[k] >> 1) | (in[k + 1] << 63);
  const int e = words - 1;
  out[e] = in[e] | (in[e] << 1) | (in[e - 1] >> 63) | (in[e] >> 1);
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
