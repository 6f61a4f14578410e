// libFuzzer harness: LogOddsMapper::integrate on hostile scans (NaN, +-inf, negative and huge
// ranges, angle_increment 0, negative or NaN, angle fields that do not match the beam count,
// thousands of beams) from arbitrary sensor poses, into growing and fixed maps.
#include <limits>
#include <string>
#include <vector>

#include "explorer_core/fuzz_input.h"
#include "explorer_mapping/log_odds_mapper.h"

using explorer_core::fuzz::anyValue;
using explorer_core::fuzz::someDouble;

namespace
{
void fail(const std::string& what) { explorer_core::fuzz::fail("fuzz_scan_integration", what); }

float someRange(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 9))
  {
    case 0: return std::numeric_limits<float>::quiet_NaN();
    case 1: return std::numeric_limits<float>::infinity();
    case 2: return -std::numeric_limits<float>::infinity();
    case 3: return anyValue<float>(in);
    case 4: return -in.ConsumeFloatingPointInRange<float>(0.f, 50.f);
    default: return in.ConsumeFloatingPointInRange<float>(0.f, 40.f);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  explorer_mapping::MapperParams p;
  // Bounded so that one input costs milliseconds, not a 60 m map of 2 cm cells (the growth and
  // clipping logic is the same at any size).
  p.resolution = in.ConsumeBool() ? 0.05 : in.ConsumeFloatingPointInRange(0.05, 0.5);
  p.grow = in.ConsumeBool();
  p.origin_x = in.ConsumeFloatingPointInRange(-30.0, 30.0);
  p.origin_y = in.ConsumeFloatingPointInRange(-30.0, 30.0);
  p.width = in.ConsumeFloatingPointInRange(0.5, 20.0);
  p.height = in.ConsumeFloatingPointInRange(0.5, 20.0);
  p.max_size = in.ConsumeFloatingPointInRange(20.0, 30.0);
  p.max_range = in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange(0.1, 30.0);
  p.clear_no_return = in.ConsumeBool();
  std::string why;
  if (!p.validate(&why))
  {
    if (why.empty())
      fail("validate refused parameters without saying why");
    return 0;
  }
  explorer_mapping::LogOddsMapper mapper(p);

  const int scans = in.ConsumeIntegralInRange<int>(1, 3);
  for (int k = 0; k < scans && in.remaining_bytes() > 0; ++k)
  {
    explorer_mapping::RangeScan scan;
    const int n = in.ConsumeIntegralInRange<int>(0, in.ConsumeBool() ? 5000 : 64);
    scan.angle_min = someDouble(in, -7.0, 7.0);
    switch (in.ConsumeIntegralInRange<int>(0, 3))
    {
      case 0: scan.angle_increment = 0.0; break;
      case 1: scan.angle_increment = anyValue<double>(in); break;
      default: scan.angle_increment = in.ConsumeFloatingPointInRange(-0.1, 0.1); break;
    }
    // Usually consistent with the beam count (so the beams are used), sometimes not.
    scan.angle_max = in.ConsumeBool() ? scan.angle_min + (n - 1) * scan.angle_increment : someDouble(in, -7.0, 7.0);
    scan.range_min = someDouble(in, 0.0, 0.5);
    scan.range_max = someDouble(in, 0.0, 40.0);
    scan.ranges.resize(static_cast<std::size_t>(n));
    for (auto& r : scan.ranges)
      r = in.remaining_bytes() > 0 ? someRange(in) : 1.0f;
    const explorer_core::Pose2D pose = explorer_core::fuzz::somePose(in, -40.0, 40.0);

    const bool usable = explorer_mapping::checkScan(scan, &why);
    if (!usable && why.empty())
      fail("checkScan refused a scan without saying why");
    const explorer_mapping::IntegrationStats st = mapper.integrate(pose, scan);
    const int counted = st.hits + st.truncated + st.no_return_cleared + st.no_return_skipped + st.invalid;
    if (usable && explorer_core::isFinite(pose) && counted != n)
      fail("integrate accounted for " + std::to_string(counted) + " of " + std::to_string(n) + " beams");
  }
  const explorer_core::OccupancyGrid grid = mapper.exportGrid();
  if (!grid.valid(&why))
    fail("exported grid is not valid: " + why);
  if (grid.geometry.width > 0 && (grid.geometry.width * p.resolution > p.max_size + 2 * p.resolution ||
                                  grid.geometry.height * p.resolution > p.max_size + 2 * p.resolution))
    fail("map grew beyond max_size: " + grid.geometry.describe());
  return 0;
}
