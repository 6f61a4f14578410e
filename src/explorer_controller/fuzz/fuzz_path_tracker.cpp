// libFuzzer harness: PathTracker and AdaptivePurePursuit on degenerate paths (one pose, repeated
// poses, poses 1 mm apart, NaN and inf, huge coordinates, loops) and arbitrary robot poses, scan
// points and time steps. A refused path must say why; an accepted one must give finite commands.
#include <cmath>
#include <string>
#include <vector>

#include "explorer_controller/adaptive_pure_pursuit.h"
#include "explorer_controller/path_tracker.h"
#include "explorer_core/fuzz_input.h"

using explorer_core::Pose2D;
using explorer_core::fuzz::anyValue;
using explorer_core::fuzz::somePose;

namespace
{
void fail(const std::string& what) { explorer_core::fuzz::fail("fuzz_path_tracker", what); }

bool finite(const explorer_controller::Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

std::vector<Pose2D> somePath(FuzzedDataProvider& in)
{
  std::vector<Pose2D> path;
  const int n = in.ConsumeIntegralInRange<int>(0, in.ConsumeBool() ? 400 : 6);
  for (int i = 0; i < n && in.remaining_bytes() > 0; ++i)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 5))
    {
      case 0:  // the same pose again
        path.push_back(path.empty() ? Pose2D{} : path.back());
        break;
      case 1:  // a hair away from the last one
        path.push_back(path.empty() ? Pose2D{}
                                    : Pose2D{path.back().x + in.ConsumeFloatingPointInRange(-2e-3, 2e-3),
                                             path.back().y + in.ConsumeFloatingPointInRange(-2e-3, 2e-3),
                                             path.back().yaw});
        break;
      default:
        path.push_back(somePose(in, -5.0, 5.0));
    }
  }
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const std::vector<Pose2D> path = somePath(in);
  const Pose2D start = somePose(in, -5.0, 5.0);

  explorer_controller::PathTracker tracker;
  std::string why;
  if (tracker.setPath(path, start, &why))
  {
    if (!std::isfinite(tracker.length()) || tracker.length() < 0.0)
      fail("path length " + std::to_string(tracker.length()));
    for (int i = 0; i < 8 && in.remaining_bytes() > 0; ++i)
    {
      const double x = explorer_core::fuzz::someDouble(in, -6.0, 6.0);
      const double y = explorer_core::fuzz::someDouble(in, -6.0, 6.0);
      const double before = tracker.progress();
      const explorer_controller::PathProjection pr = tracker.update(x, y, in.ConsumeFloatingPointInRange(0.0, 3.0));
      if (tracker.progress() < before)
        fail("progress went back from " + std::to_string(before) + " to " + std::to_string(tracker.progress()));
      const double lookahead = in.ConsumeFloatingPointInRange(0.0, 3.0);
      const explorer_controller::Point2 c = tracker.carrot(x, y, lookahead);
      const explorer_controller::Point2 at = tracker.pointAt(anyValue<double>(in));
      if (std::abs(x) < 1e6 && std::abs(y) < 1e6)  // finite, and squares that do not overflow
      {
        if (!std::isfinite(pr.s) || !finite(pr.point) || !std::isfinite(pr.cross_track))
          fail("non-finite projection of a finite point");
        if (!finite(c))
          fail("non-finite carrot for a finite robot position");
      }
      (void)at;
    }
  }
  else if (why.empty())
    fail("setPath refused a path without saying why");

  explorer_controller::ControllerParams params;
  explorer_controller::AdaptivePurePursuit controller(params);
  const bool accepted = controller.setPath(path, start, &why, in.ConsumeBool());
  if (!accepted && why.empty())
    fail("the controller refused a path without saying why");
  std::vector<explorer_controller::Point2> scan;
  const int points = in.ConsumeIntegralInRange<int>(0, 40);
  for (int i = 0; i < points && in.remaining_bytes() > 0; ++i)
    scan.push_back({explorer_core::fuzz::someDouble(in, -3.0, 3.0), explorer_core::fuzz::someDouble(in, -3.0, 3.0)});
  Pose2D robot = start;
  for (int k = 0; k < 20 && in.remaining_bytes() > 0; ++k)
  {
    if (in.ConsumeIntegralInRange<int>(0, 4) == 0)
      robot = somePose(in, -6.0, 6.0);
    const double dt = explorer_core::fuzz::someDouble(in, 0.0, 0.2);
    const explorer_controller::ControlOutput out = controller.compute(robot, scan, dt);
    if (!std::isfinite(out.linear) || !std::isfinite(out.angular))
      fail("non-finite command v " + std::to_string(out.linear) + ", w " + std::to_string(out.angular));
    if (std::abs(out.linear) > params.max_linear_velocity + 1e-9 || std::abs(out.angular) > params.max_angular_velocity + 1e-9)
      fail("command beyond the limits: v " + std::to_string(out.linear) + ", w " + std::to_string(out.angular));
    if (std::isfinite(out.linear))  // a plausible motion, so that the controller reaches later states
    {
      robot.x += std::cos(robot.yaw) * out.linear * 0.1;
      robot.y += std::sin(robot.yaw) * out.linear * 0.1;
      robot.yaw = explorer_core::normalizeAngle(robot.yaw + out.angular * 0.1);
    }
  }
  return 0;
}
