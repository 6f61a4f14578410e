#include "explorer_sim/params.h"

#include <sstream>

namespace explorer_sim
{
namespace
{
template <class T>
std::string bad(const char* name, const T& value, const char* why)
{
  std::ostringstream s;
  s << name << " = " << value << ": " << why;
  return s.str();
}
}  // namespace

std::string SimulatorParams::validate() const
{
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(start_x) || !finite(start_y) || !finite(start_yaw))
    return bad("start_x/start_y/start_yaw", std::to_string(start_x) + ", " + std::to_string(start_y) + ", " +
                                                std::to_string(start_yaw), "must be finite");
  if (!(robot_radius > 0.0))
    return bad("robot_radius", robot_radius, "must be > 0");
  if (!(max_linear_velocity > 0.0))
    return bad("max_linear_velocity", max_linear_velocity, "must be > 0");
  if (!(max_angular_velocity > 0.0))
    return bad("max_angular_velocity", max_angular_velocity, "must be > 0");
  if (!(max_linear_acceleration > 0.0))
    return bad("max_linear_acceleration", max_linear_acceleration, "must be > 0");
  if (!(max_angular_acceleration > 0.0))
    return bad("max_angular_acceleration", max_angular_acceleration, "must be > 0");
  if (!(contact_release_distance >= 0.0))
    return bad("contact_release_distance", contact_release_distance, "must be >= 0");
  if (!(physics_rate >= 10.0 && physics_rate <= 10000.0))
    return bad("physics_rate", physics_rate, "must be in [10, 10000] Hz");
  if (!(scan_rate > 0.0 && scan_rate <= physics_rate))
    return bad("scan_rate", scan_rate, "must be in (0, physics_rate]");
  if (!(odom_rate > 0.0 && odom_rate <= physics_rate))
    return bad("odom_rate", odom_rate, "must be in (0, physics_rate]");
  if (!(clock_rate >= 0.0 && clock_rate <= physics_rate))
    return bad("clock_rate", clock_rate, "must be in [0, physics_rate] (0: every step)");
  if (!(speed_factor >= 0.0 && finite(speed_factor)))
    return bad("speed_factor", speed_factor, "must be >= 0 (0: as fast as possible)");
  if (!(cmd_vel_timeout > 0.0))
    return bad("cmd_vel_timeout", cmd_vel_timeout, "must be > 0");
  for (const auto& [name, value] : {std::pair<const char*, const std::string&>{"cmd_vel_topic", cmd_vel_topic},
                                    {"odom_topic", odom_topic},
                                    {"scan_topic", scan_topic},
                                    {"ground_truth_topic", ground_truth_topic},
                                    {"world_frame", world_frame},
                                    {"odom_frame", odom_frame},
                                    {"base_frame", base_frame},
                                    {"base_link_frame", base_link_frame},
                                    {"laser_frame", laser_frame}})
    if (value.empty())
      return bad(name, "\"\"", "must not be empty");
  if (odom_frame == base_frame || base_frame == base_link_frame || base_link_frame == laser_frame ||
      world_frame == odom_frame)
    return bad("frames", world_frame + ", " + odom_frame + ", " + base_frame + ", " + base_link_frame + ", " +
                             laser_frame, "world/odom, odom/base, base/base_link and base_link/laser must differ");
  if (!finite(base_link_z))
    return bad("base_link_z", base_link_z, "must be finite");
  if (odom_origin != "world" && odom_origin != "start")
    return bad("odom_origin", odom_origin, "must be \"world\" or \"start\"");
  if (!(laser_beams >= 1 && laser_beams <= 100000))
    return bad("laser_beams", laser_beams, "must be in [1, 100000]");
  if (!(laser_fov_deg > 0.0 && laser_fov_deg <= 360.0))
    return bad("laser_fov_deg", laser_fov_deg, "must be in (0, 360]");
  if (!(laser_range_min >= 0.0))
    return bad("laser_range_min", laser_range_min, "must be >= 0");
  if (!(laser_range_max > laser_range_min && finite(laser_range_max)))
    return bad("laser_range_max", laser_range_max, "must be finite and > laser_range_min");
  if (!(laser_noise_stddev >= 0.0))
    return bad("laser_noise_stddev", laser_noise_stddev, "must be >= 0");
  if (!finite(laser_x) || !finite(laser_y) || !finite(laser_z) || !finite(laser_yaw))
    return bad("laser_x/y/z/yaw", laser_x, "must be finite");
  if (!(odom_linear_noise >= 0.0))
    return bad("odom_linear_noise", odom_linear_noise, "must be >= 0");
  if (!(odom_angular_noise >= 0.0))
    return bad("odom_angular_noise", odom_angular_noise, "must be >= 0");
  if (!(odom_linear_scale_error > -0.5 && odom_linear_scale_error < 0.5))
    return bad("odom_linear_scale_error", odom_linear_scale_error, "must be in (-0.5, 0.5)");
  if (!finite(odom_yaw_drift))
    return bad("odom_yaw_drift", odom_yaw_drift, "must be finite");
  // Fault windows: [start, start + duration) of sim time (the freeze: since the first motion).
  const auto window = [&](double start, double duration) {
    return finite(start) && duration >= 0.0 && finite(duration);
  };
  const auto pair = [](double a, double b) { return std::to_string(a) + ", " + std::to_string(b); };
  if (!window(lidar_outage_start, lidar_outage_duration))
    return bad("lidar_outage_start/duration", pair(lidar_outage_start, lidar_outage_duration),
               "must be finite, duration >= 0 (start < 0: no outage)");
  if (!window(odom_outage_start, odom_outage_duration))
    return bad("odom_outage_start/duration", pair(odom_outage_start, odom_outage_duration),
               "must be finite, duration >= 0 (start < 0: no outage)");
  if (!window(odom_freeze_start, odom_freeze_duration))
    return bad("odom_freeze_start/duration", pair(odom_freeze_start, odom_freeze_duration),
               "must be finite, duration >= 0 (start < 0: no freeze)");
  return {};
}

}  // namespace explorer_sim
