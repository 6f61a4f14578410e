// Loading and saving maps in map_server's format (YAML + image). No ROS here.
#pragma once

#include <string>

#include "explorer_core/grid.h"

namespace explorer_core
{
/// How image pixels become occupancy values, as map_server defines it.
enum class MapMode
{
  kTrinary,  ///< free (0), occupied (100) or unknown (-1)
  kScale,    ///< free, occupied, or 1..99 in between (unknown only for transparent pixels)
  kRaw       ///< the pixel value itself
};

/// The YAML fields of a map_server map.
struct MapMetadata
{
  std::string image;              ///< image path as written in the YAML
  std::string image_path;         ///< resolved path (relative to the YAML's folder)
  double resolution{0.05};        ///< [m/cell]
  double origin[3]{0.0, 0.0, 0.0};  ///< x [m], y [m], yaw [rad] of the lower-left pixel
  bool negate{false};
  double occupied_thresh{0.65};
  double free_thresh{0.196};
  MapMode mode{MapMode::kTrinary};
};

struct LoadedMap
{
  OccupancyGrid grid;
  MapMetadata metadata;
};

/**
 * Loads a map_server map. Pixels become occupancy as map_server does: occ = (255 - mean)/255
 * (mean/255 when negate), occ > occupied_thresh -> 100, occ < free_thresh -> 0, else -1 (trinary)
 * or 1 + 98 (occ - free)/(occupied - free) (scale); image row 0 is the top, so it becomes grid row
 * height - 1. A non-zero origin yaw is refused (the grid is axis-aligned).
 *
 * @param error on failure: "<file>: <field>: <what is wrong>"
 * @return false on any problem; never throws.
 */
bool loadMap(const std::string& yaml_path, LoadedMap& out, std::string& error);

/**
 * Saves a grid as map_server's map_saver does: `<base>.pgm` (254 free, 0 occupied, 205 unknown,
 * top row first) and `<base>.yaml` (trinary, negate 0, occupied_thresh 0.65, free_thresh 0.196).
 * Each file is written to a temporary name and renamed, so an existing map is never left half
 * written.
 * @param base path without extension, e.g. "results/map"
 */
bool saveMap(const OccupancyGrid& grid, const std::string& base, const OccupancyThresholds& thresholds,
             std::string& error);

}  // namespace explorer_core
