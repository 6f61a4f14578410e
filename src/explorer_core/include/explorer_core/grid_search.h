// Shortest 8-connected path between two cells of a grid (A*, Hart, Nilsson & Raphael 1968). No ROS.
#pragma once

#include <cstdint>
#include <vector>

#include "explorer_core/grid.h"

namespace explorer_core
{
/**
 * Shortest path from `start` to `goal` over the cells with passable[index] != 0, moving to the
 * 8 neighbours (unit cost straight, sqrt(2) diagonal; a diagonal step never cuts the corner of an
 * impassable cell). Used as a guide for sampling planners, so it is exact on the grid, not smooth.
 *
 * @param passable one byte per cell, row-major as GridGeometry::index
 * @return the cells from start to goal inclusive; empty when either end is impassable or outside
 *         the grid, or the goal cannot be reached
 */
std::vector<Cell> shortestGridPath(const GridGeometry& g, const std::vector<uint8_t>& passable, const Cell& start,
                                   const Cell& goal);

}  // namespace explorer_core
