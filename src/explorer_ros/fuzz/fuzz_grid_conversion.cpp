// libFuzzer harness: nav_msgs/OccupancyGrid -> explorer_core::OccupancyGrid (explorer_ros::fromRos)
// with any sizes, origins, resolutions, orientations and data lengths, then the geometry every
// nodelet uses on a received map (world <-> cell at arbitrary points) and the round trip back.
#include <cmath>
#include <string>

#include "explorer_core/fuzz_input.h"
#include "explorer_ros/conversions.h"

using explorer_core::fuzz::anyValue;

namespace
{
void fail(const std::string& what) { explorer_core::fuzz::fail("fuzz_grid_conversion", what); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  nav_msgs::OccupancyGrid msg;
  // Mostly small sizes (so data can match), sometimes any 32-bit value.
  msg.info.width = in.ConsumeBool() ? anyValue<uint32_t>(in) : in.ConsumeIntegralInRange<uint32_t>(0, 300);
  msg.info.height = in.ConsumeBool() ? anyValue<uint32_t>(in) : in.ConsumeIntegralInRange<uint32_t>(0, 300);
  msg.info.resolution = in.ConsumeBool() ? anyValue<float>(in) : in.ConsumeFloatingPointInRange<float>(-1.f, 1.f);
  msg.info.origin.position.x = anyValue<double>(in);
  msg.info.origin.position.y = anyValue<double>(in);
  if (in.ConsumeBool())
  {
    msg.info.origin.orientation.x = anyValue<double>(in);
    msg.info.origin.orientation.y = anyValue<double>(in);
    msg.info.origin.orientation.z = anyValue<double>(in);
    msg.info.origin.orientation.w = anyValue<double>(in);
  }
  else
    msg.info.origin.orientation.w = 1.0;
  const std::size_t expected = static_cast<std::size_t>(msg.info.width) * msg.info.height;
  std::size_t length = expected <= 90000 && in.ConsumeBool() ? expected : in.ConsumeIntegralInRange<std::size_t>(0, 4096);
  msg.data.resize(length);
  for (std::size_t i = 0; i < length && in.remaining_bytes() > 0; ++i)
    msg.data[i] = in.ConsumeIntegral<int8_t>();
  // The points the nodelets look up on a map: robot poses, goals, frontier viewpoints.
  double px[4], py[4];
  for (int i = 0; i < 4; ++i)
  {
    px[i] = anyValue<double>(in);
    py[i] = anyValue<double>(in);
  }

  explorer_core::OccupancyGrid grid;
  std::string error;
  if (!explorer_ros::fromRos(msg, grid, error))
  {
    if (error.empty())
      fail("fromRos refused a map without saying why");
    return 0;
  }
  std::string why;
  if (!grid.valid(&why))
    fail("fromRos accepted a grid that is not valid: " + why);
  const explorer_core::GridGeometry& g = grid.geometry;
  for (int i = 0; i < 4; ++i)
  {
    if (g.containsWorld(px[i], py[i]))
    {
      const explorer_core::Cell c = g.worldToCell(px[i], py[i]);
      if (!g.contains(c))
        fail("containsWorld and worldToCell disagree");
      (void)grid.at(c.x, c.y);
      const double cx = g.cellCenterX(c.x), cy = g.cellCenterY(c.y);
      if (!std::isfinite(cx) || !std::isfinite(cy))
        fail("cell centre of an in-map cell is not finite");
    }
  }
  nav_msgs::OccupancyGrid back;
  explorer_ros::toRos(grid, back);
  if (back.info.width != msg.info.width || back.info.height != msg.info.height || back.data != msg.data)
    fail("round trip changed the grid");
  return 0;
}
