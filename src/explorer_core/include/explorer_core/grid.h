// Occupancy grid with the conventions of nav_msgs/OccupancyGrid, without ROS.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "explorer_core/types.h"

namespace explorer_core
{
/// Cell values, as in nav_msgs/OccupancyGrid: -1 unknown, 0..100 occupancy probability in percent.
constexpr int8_t kUnknown = -1;
constexpr int8_t kFree = 0;
constexpr int8_t kOccupied = 100;

/**
 * Geometry of a row-major grid whose cell (0, 0) has its lower-left corner at (origin_x, origin_y)
 * in the grid's frame; x grows with the column, y with the row (REP-103). The grid is axis-aligned
 * with its frame: a rotated map origin is refused by the loaders, as most ROS consumers ignore it.
 */
struct GridGeometry
{
  int width{0};             ///< cells along x
  int height{0};            ///< cells along y
  double resolution{0.05};  ///< cell size [m]
  double origin_x{0.0};     ///< world x of the lower-left corner of cell (0, 0) [m]
  double origin_y{0.0};     ///< world y of the lower-left corner of cell (0, 0) [m]

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool empty() const { return width <= 0 || height <= 0; }

  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  bool contains(const Cell& c) const { return contains(c.x, c.y); }

  /// Row-major index of an in-bounds cell.
  std::size_t index(int cx, int cy) const
  {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cx);
  }
  std::size_t index(const Cell& c) const { return index(c.x, c.y); }
  Cell cellOf(std::size_t idx) const
  {
    return Cell{static_cast<int>(idx % static_cast<std::size_t>(width)),
                static_cast<int>(idx / static_cast<std::size_t>(width))};
  }

  /// Cell containing the world point (x, y) [m]; may lie outside the grid (check contains()). A
  /// point more than INT_MAX cells away gets INT_MAX or INT_MIN (a cell beyond that side), NaN
  /// gets INT_MIN: never in the grid.
  Cell worldToCell(double x, double y) const
  {
    return Cell{floorToCell((x - origin_x) / resolution), floorToCell((y - origin_y) / resolution)};
  }
  /// floor(g) as an int, saturated (a double beyond the int range must not be cast: that is
  /// undefined behaviour, and x86 turns it into INT_MIN, the wrong side).
  static int floorToCell(double g)
  {
    const double f = std::floor(g);
    if (!(f > static_cast<double>(std::numeric_limits<int>::min())))
      return std::numeric_limits<int>::min();  // also NaN
    if (f >= static_cast<double>(std::numeric_limits<int>::max()))
      return std::numeric_limits<int>::max();
    return static_cast<int>(f);
  }
  /// Continuous grid coordinates [cells] of a world point: cell (i, j) spans [i, i+1) x [j, j+1).
  double worldToGridX(double x) const { return (x - origin_x) / resolution; }
  double worldToGridY(double y) const { return (y - origin_y) / resolution; }

  /// World coordinates [m] of the centre of a cell.
  double cellCenterX(int cx) const { return origin_x + (cx + 0.5) * resolution; }
  double cellCenterY(int cy) const { return origin_y + (cy + 0.5) * resolution; }

  bool containsWorld(double x, double y) const
  {
    if (!std::isfinite(x) || !std::isfinite(y))
      return false;
    return contains(worldToCell(x, y));
  }

  /// A short human-readable description, for log lines.
  std::string describe() const;
};

/// An occupancy grid: geometry plus one int8 value per cell (kUnknown or 0..100), row-major.
struct OccupancyGrid
{
  GridGeometry geometry;
  std::vector<int8_t> data;

  OccupancyGrid() = default;
  OccupancyGrid(const GridGeometry& g, int8_t fill) : geometry(g), data(g.size(), fill) {}

  int8_t at(int cx, int cy) const { return data[geometry.index(cx, cy)]; }
  int8_t& at(int cx, int cy) { return data[geometry.index(cx, cy)]; }

  /// True when data holds exactly width x height cells and the geometry is sane.
  bool valid(std::string* why = nullptr) const;
};

/// How occupancy values are classified. Values in [0, free_max] are free, in [occupied_min, 100]
/// occupied, and anything between (or kUnknown) unknown. SLAM maps publish probabilities, so a
/// cell of 12 is free with the defaults; an exact-zero test would lose it.
struct OccupancyThresholds
{
  int free_max{25};
  int occupied_min{65};

  bool isFree(int8_t v) const { return v >= 0 && v <= free_max; }
  bool isOccupied(int8_t v) const { return v >= occupied_min; }
  bool isUnknown(int8_t v) const { return v < 0 || (v > free_max && v < occupied_min); }
  bool valid(std::string* why = nullptr) const;
};

}  // namespace explorer_core
