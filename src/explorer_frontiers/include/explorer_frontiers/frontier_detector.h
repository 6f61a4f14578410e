// Frontier detection, clustering, viewpoints, reachability and information gain. No ROS here.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/inflation.h"
#include "explorer_core/types.h"
#include "explorer_frontiers/frontier_params.h"

namespace explorer_frontiers
{
namespace detail
{
/// Allocator for the large per-cell arrays: 2 MB aligned and, on Linux, advised to use
/// transparent huge pages, since the wavefront touches rows a grid-width apart and would otherwise
/// miss the TLB on most steps.
template <class T>
struct HugePageAllocator
{
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n);
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const { return false; }
};
void* allocateHuge(std::size_t bytes);
template <class T>
T* HugePageAllocator<T>::allocate(std::size_t n)
{
  return static_cast<T*>(allocateHuge(n * sizeof(T)));
}
}  // namespace detail

/**
 * One frontier cluster and the goal from which to explore it. Cells are grid cells of the map;
 * positions and poses are in the map's frame [m].
 */
struct Frontier
{
  uint32_t id{0};                          ///< index in detection order, stable for one map
  std::vector<explorer_core::Cell> cells;  ///< the cluster's frontier cells
  explorer_core::Cell bbox_min;            ///< inclusive bounding box of the cells
  explorer_core::Cell bbox_max;
  double centroid_x{0.0};  ///< mean of the cell centres [m]
  double centroid_y{0.0};
  explorer_core::Cell median_cell;     ///< the middle cell along the cluster's principal axis
  explorer_core::Cell viewpoint_cell;  ///< where the robot should go to see the frontier
  explorer_core::Pose2D viewpoint;     ///< centre of viewpoint_cell; yaw faces the unknown side
  bool reachable{false};               ///< a collision-free grid path from the robot exists
  double path_distance{-1.0};          ///< length of that path [m]; -1 when unreachable
  double information_gain{0.0};        ///< unknown cells visible from the viewpoint within sensor range
  double heading_change{0.0};          ///< |turn| [rad] to face the viewpoint from the robot's heading
  double cost{0.0};                    ///< selection cost, lower is better (see frontier_selection.h)
  bool blacklisted{false};             ///< near a failed goal: never selected

  std::size_t size() const { return cells.size(); }
};

/// Why a robot pose gives no reachability (expected failures, not exceptions).
enum class ReachStatus
{
  kOk,
  kNoMap,              ///< detect() has not succeeded yet
  kPoseNotFinite,      ///< NaN or inf in the pose
  kPoseOutsideMap,     ///< the robot's cell is not in the grid
  kPoseInObstacle      ///< no free cell within the robot's footprint
};
const char* toString(ReachStatus s);

/**
 * Frontier-based exploration targets (Yamauchi 1997), computed as in the paper:
 *
 *  1. Detection. A frontier cell is a free cell with at least one unknown neighbour (4- or
 *     8-neighbourhood), i.e. the cells a convolution with a 3x3 kernel over the unknown mask marks,
 *     restricted to free cells. A cell within robot_radius + inflation_margin of an obstacle (the
 *     dilated obstacles) is never a frontier cell: the robot could not stand there. Free, unknown
 *     and occupied come from the thresholds, so probabilistic SLAM maps work (12 is free).
 *  2. Clustering. 8-connected components of frontier cells, with size, bounding box and centroid.
 *     Clusters shorter than min_frontier_length [m] are noise and dropped; clusters whose bounding
 *     box diagonal exceeds max_frontier_extent are cut into equal lengths along their principal
 *     axis (again where a piece still does not fit), so a long corridor frontier gives several goals.
 *  3. Viewpoint. The median cell along the cluster's principal axis. It is free and outside the
 *     dilated obstacles by construction; once reachability is known, an unreachable one is
 *     replaced by the nearest reachable cell within viewpoint_search_radius. The heading faces the
 *     unknown side of the frontier.
 *  4. Reachability. One wavefront (Dijkstra with 8-neighbour steps of 1 and sqrt(2) cells,
 *     bucket queue) from the robot over the free cells outside the dilated obstacles gives every
 *     viewpoint's reachability and path distance at once. A robot that stands inside the dilated
 *     zone may leave it: the wavefront enters dilated cells only from dilated cells.
 *  5. Information gain. From each reachable viewpoint only, gain_rays rays to sensor_range count
 *     the distinct unknown cells that are not hidden behind an obstacle.
 *
 * Cost: detection is one branch-free pass over the grid (vectorised by the compiler), followed by
 * work proportional to the number of frontier cells: rows are packed 64 cells to a word
 * (explorer_core/bit_rows.h), so the 3x3 unknown test and the disc dilation of obstacles are a few
 * word operations per 64 cells. For the wavefront, obstacles are dilated lazily per 64x64 tile,
 * for the tiles it visits, so it costs O(reachable free cells).
 * Cells on the grid's border are never traversed (so neighbours need no bounds checks).
 */
class FrontierDetector
{
public:
  /// @throws std::invalid_argument when params.validate() fails
  explicit FrontierDetector(const FrontierParams& params);

  /**
   * Steps 1-3 on `grid`: frontier clusters with their median-cell viewpoints (not yet checked for
   * reachability). The grid is kept by reference until the next detect(): it must outlive the
   * calls to computeReachability() and computeGain() that follow.
   * @return false (with `error`) for an invalid grid; an all-unknown grid gives no frontier.
   */
  bool detect(const explorer_core::OccupancyGrid& grid, std::vector<Frontier>& frontiers, std::string& error);

  /// Frontier cells found by the last detect(), before clustering and size filtering.
  std::size_t frontierCellCount() const { return frontier_cells_.size(); }

  /**
   * Steps 3-4: wavefront from `robot` (map frame) over the last detect()'s grid; fills reachable,
   * path_distance and the final viewpoint of each frontier. Unreachable frontiers keep
   * reachable = false and path_distance = -1. On failure every frontier is marked unreachable.
   */
  ReachStatus computeReachability(const explorer_core::Pose2D& robot, std::vector<Frontier>& frontiers,
                                  std::string& error);

  /// Step 5, for the reachable frontiers only.
  void computeGain(std::vector<Frontier>& frontiers);

  /// Path distance [m] from the robot to a cell after computeReachability(); -1 when unreachable.
  double pathDistance(const explorer_core::Cell& c) const;

  /// Cells the last wavefront reached (its cost is proportional to this).
  std::size_t reachedCells() const { return reached_.size(); }

  /// True when the cell is free and outside the dilated obstacles (computed on demand).
  bool isClear(const explorer_core::Cell& c);

  const FrontierParams& params() const { return params_; }

private:
  void findFrontierCells();
  void cluster(std::vector<Frontier>& frontiers) const;
  void splitAndEmit(std::vector<explorer_core::Cell>& cells, std::vector<Frontier>& out) const;
  void ensureTile(int tx, int ty);
  void resetWavefront();
  void wavefront(std::size_t start);
  void placeViewpoint(Frontier& f);
  double frontierNormalYaw(const Frontier& f) const;

  FrontierParams params_;
  explorer_core::OccupancyThresholds thresholds_;
  explorer_core::CellDisc disc_;
  double disc_resolution_{0.0};  ///< resolution disc_ was made for
  const explorer_core::OccupancyGrid* grid_{nullptr};

  std::vector<explorer_core::Cell> frontier_cells_;  ///< frontier cells in row-major order

  // Lazily dilated obstacles: tile_state_[t] != 0 once the tile's cells of clear_ and dist_ are set.
  static constexpr int kTileShift = 6;
  int tiles_x_{0};
  int tiles_y_{0};
  std::vector<uint8_t> tile_state_;
  cv::Mat clear_;  ///< CV_8U per cell of a dilated tile: 0 blocked (not free), 1 clear, 2 free but dilated

  // Wavefront state per cell, in one array so that relaxing a neighbour is one load: a distance
  // in steps of kStraight (one cell) and kDiagonal, or one of the special values below.
  static constexpr uint32_t kStraight = 10;
  static constexpr uint32_t kDiagonal = 14;
  static constexpr uint32_t kFirstSpecial = 0xfffffff0u;      ///< distances are below this
  static constexpr uint32_t kClearUnreached = 0xfffffff0u;    ///< clear, not reached yet
  static constexpr uint32_t kDilatedUnreached = 0xfffffff1u;  ///< free but dilated, not reached
  static constexpr uint32_t kBlocked = 0xfffffff2u;           ///< not free (or on the border)
  static constexpr uint32_t kNotDilated = 0xfffffff3u;        ///< the cell's tile is not dilated yet
  std::vector<uint32_t, detail::HugePageAllocator<uint32_t>> dist_;
  int cache_width_{0};  ///< grid size dist_ and clear_ were made for
  int cache_height_{0};
  std::array<std::vector<uint32_t>, kDiagonal + 1> buckets_;  ///< Dial's queue, one bucket per distance mod 15
  std::vector<uint32_t> reached_;  ///< cells whose dist_ was set, to reset them cheaply
  bool reach_valid_{false};

  std::vector<uint32_t> gain_stamp_;  ///< per cell of the sensor window: last viewpoint that counted it
  uint32_t gain_generation_{0};
};

}  // namespace explorer_frontiers
