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
  if (why)
    *why = s.str();
  return s.str().empty();
}

}  // namespace explorer_mapping
