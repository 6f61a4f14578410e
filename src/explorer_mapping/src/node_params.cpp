#include "explorer_mapping/node_params.h"

#include <cmath>
#include <sstream>

namespace explorer_mapping
{
bool MappingNodeParams::validate(std::string* why) const
{
  std::ostringstream s;
  if (map_frame.empty() || odom_frame.empty())
    s << "map_frame '" << map_frame << "' and odom_frame '" << odom_frame << "' must not be empty";
  else if (map_frame == odom_frame)
    s << "map_frame and odom_frame are both '" << map_frame << "'";
  else if (!std::isfinite(map_rate) || !(map_rate > 0.0))
    s << "map_rate " << map_rate << " must be a positive number [Hz]";
  else if (scan_queue_size < 1)
    s << "scan_queue_size " << scan_queue_size << " must be at least 1";
  else if (save_path.empty())
    s << "save_path must not be empty";
  else if (scan_matching && !publish_map_to_odom)
    s << "scan_matching true needs publish_map_to_odom true (the matches are the map -> odom correction; "
         "with another source of map -> odom, turn scan_matching off)";
  else if (!resume_dir.empty() && !publish_map_to_odom)
    s << "resume_dir '" << resume_dir << "' needs publish_map_to_odom true (the resumed map -> odom is the "
         "robot's last pose in the saved map; another source of map -> odom has its own map)";
  else if (!std::isfinite(map_to_odom_rate) || !(map_to_odom_rate > 0.0))
    s << "map_to_odom_rate " << map_to_odom_rate << " must be a positive number [Hz]";
  else if (!std::isfinite(transform_tolerance) || transform_tolerance < 0.0 ||
           transform_tolerance * map_to_odom_rate < 1.0)
    s << "transform_tolerance " << transform_tolerance << " must be >= 1 / map_to_odom_rate ("
      << 1.0 / map_to_odom_rate << " s), or lookups at the latest odometry would extrapolate";
  if (why)
    *why = s.str();
  return s.str().empty();
}

}  // namespace explorer_mapping
