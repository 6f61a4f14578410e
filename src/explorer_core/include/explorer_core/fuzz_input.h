// Helpers shared by the libFuzzer harnesses (src/*/fuzz/, built only with -DEXPLORER_FUZZ=ON).
// Header-only and ROS-free; included by harnesses, never by the libraries.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_core
{
namespace fuzz
{
/// Any bit pattern of T (NaN, inf, denormals, huge values included).
template <class T>
T anyValue(FuzzedDataProvider& in)
{
  T v{};
  const auto bytes = in.ConsumeBytes<uint8_t>(sizeof(T));
  if (!bytes.empty())
    std::memcpy(&v, bytes.data(), bytes.size());
  return v;
}

/// Mostly a value in [lo, hi], sometimes any bit pattern.
inline double someDouble(FuzzedDataProvider& in, double lo, double hi)
{
  return in.ConsumeIntegralInRange<int>(0, 7) == 0 ? anyValue<double>(in) : in.ConsumeFloatingPointInRange(lo, hi);
}

inline Pose2D somePose(FuzzedDataProvider& in, double lo, double hi)
{
  return Pose2D{someDouble(in, lo, hi), someDouble(in, lo, hi), someDouble(in, -7.0, 7.0)};
}

/// A grid of up to max_side x max_side cells; values free/occupied/unknown, sometimes any int8.
inline OccupancyGrid someGrid(FuzzedDataProvider& in, int max_side)
{
  GridGeometry g;
  g.width = in.ConsumeIntegralInRange<int>(1, max_side);
  g.height = in.ConsumeIntegralInRange<int>(1, max_side);
  g.resolution = in.ConsumeBool() ? 0.05 : in.ConsumeFloatingPointInRange(0.01, 0.5);
  g.origin_x = in.ConsumeFloatingPointInRange(-20.0, 20.0);
  g.origin_y = in.ConsumeFloatingPointInRange(-20.0, 20.0);
  OccupancyGrid grid(g, kUnknown);
  const bool any_values = in.ConsumeBool();
  for (auto& v : grid.data)
  {
    if (in.remaining_bytes() == 0)
      break;
    const uint8_t b = in.ConsumeIntegral<uint8_t>();
    v = any_values ? static_cast<int8_t>(b) : (b < 96 ? kFree : (b < 160 ? kOccupied : kUnknown));
  }
  return grid;
}

[[noreturn]] inline void fail(const char* harness, const std::string& what)
{
  std::fprintf(stderr, "%s: %s\n", harness, what.c_str());
  std::abort();
}
}  // namespace fuzz
}  // namespace explorer_core
