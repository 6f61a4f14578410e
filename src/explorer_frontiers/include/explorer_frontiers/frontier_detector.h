// Frontier detection, clustering, viewpoints, reachability and information gain. No ROS here.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>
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
  /// Default-initialisation: resize() leaves new elements of a trivial type unwritten, so a large
  /// array costs nothing until it is used.
  template <class U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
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

/// A growable array of cell indices whose push stays inline (the wavefront's queues).
struct CellQueue
{
  std::vector<uint32_t> data;
  std::size_t size{0};
  void grow();
};
/// One run of unknown cells between two obstacle cells: along row (or column) `line`, cells lo..hi.
struct WallGapRun
{
  int line;
  int lo;
  int hi;
  bool open;  ///< an opening, not a wall: free cells beside it, or stacked on an open run
};

/// Scratch buffers of closeWallGaps(), kept between calls.
struct WallGapScratch
{
  std::vector<int> last;
  std::vector<uint64_t> clean;
  std::vector<WallGapRun> rows, columns, sorted;
  std::vector<std::size_t> start;
};

/**
 * Gaps in known walls, on packed rows (`words` 64-bit words a row, bit x of a row = column x):
 * `out` gets the unknown cells of every run of 1..max_run unknown cells between two obstacle
 * cells of one row or one column that is not an opening. A run is an opening when a free cell lies
 * beside it (in the rows above and below a row's run, the columns left and right of a column's
 * run: the opening seen from the side it opens onto), or when it is stacked on an opening: a run
 * of the next row (column) that overlaps it and is an opening, so that the second and third rows
 * of an opening between two wall ends 15 cm thick are not walls either. An obstacle cell is neither
 * free nor unknown (bits past `width` are neither). Cost: a few word operations a row plus work
 * per obstacle cell and per run.
 */
void closeWallGaps(const uint64_t* free, const uint64_t* unknown, int width, int height, int words, int max_run,
                   uint64_t* out, WallGapScratch& scratch);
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
  bool narrow{false};                  ///< a narrow frontier (FrontierParams::narrow_frontiers)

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
 *     Clusters shorter than min_frontier_length [m] are noise and dropped, unless they are narrow:
 *     a short cluster whose frontier goes on through free cells inside the dilated obstacles
 *     (within min_frontier_length of the cluster) to that length in all, as across a door of
 *     0.5-0.7 m, whose jambs' dilation leaves a clear middle of a few cells. A narrow frontier
 *     keeps its clear cells only (its viewpoint is where the robot can stand), is never split,
 *     and FrontierPipeline keeps it only when it is reachable and shows min_narrow_gain of
 *     unknown area: a wall that the lidar only grazed, or the face of a solid block, hides
 *     little. Clusters whose bounding box diagonal exceeds max_frontier_extent are cut into equal
 *     lengths along their principal axis (again where a piece still does not fit), so a long
 *     corridor frontier gives several goals.
 *  3. Viewpoint. The median cell along the cluster's principal axis. It is free and outside the
 *     dilated obstacles by construction; once reachability is known, an unreachable one is
 *     replaced by the nearest reachable cell within viewpoint_search_radius. The heading faces the
 *     unknown side of the frontier. A narrow frontier's viewpoint is the reachable clear cell
 *     nearest to narrow_standoff in front of it (against its normal), facing it: a door is looked
 *     through from there, and a recess too narrow to enter is seen as well as it can be.
 *     A viewpoint without robot_radius + viewpoint_margin of known free cells around it (a slot
 *     beside a desk) moves to the nearest reachable clear cell within viewpoint_search_radius of
 *     the median cell that has them and sees the median cell over free cells, when there is one.
 *  4. Reachability. One wavefront (Dijkstra with 8-neighbour steps of 1 and sqrt(2) cells,
 *     bucket queue) from the clear cells under the robot's footprint over the free cells outside
 *     the dilated obstacles gives every viewpoint's reachability and path distance at once. A
 *     robot with no clear cell under it (inside the dilated zone) may leave it: the wavefront
 *     enters dilated cells only from dilated cells.
 *  5. Information gain. From each reachable viewpoint only, gain_rays rays to sensor_range count
 *     the distinct unknown cells that are not hidden behind an obstacle; for a narrow frontier,
 *     only those within the bounding box of the known cells. With gain_closes_gaps, unknown runs
 *     of at most gain_wall_gap between two obstacle cells of a row or column that are not an
 *     opening (detail::closeWallGaps) stop the rays of the other frontiers as obstacles do.
 *
 * Cost: detection is one pass over the grid that packs each row 64 cells to a word
 * (explorer_core/bit_rows.h) and derives, a few word operations per 64 cells, the packed
 * frontier, clear and dilated-free masks of the whole grid (the 3x3 unknown test is separable, the
 * disc dilation is the OR of horizontally dilated rows); labelling and the rest are proportional
 * to the frontier cells. The wavefront reads the packed masks and writes distances only for the
 * cells it reaches, so it costs O(reachable free cells) and no per-cell initialisation.
 * update() redoes the masks for the rows a change can affect and re-labels only the clusters
 * that touch it, with a result identical to detect() on the new grid.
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

  /**
   * Incremental detect(): `grid` differs from the previous detect()/update() grid only inside
   * `changed` (grid cells, clipped to the grid; empty: no change) and has the same geometry;
   * `frontiers` is the vector that call filled, unmodified. Redoes the packed masks of the rows
   * within the dilation radius + 1 of the change, and re-labels, re-splits and re-places only the
   * clusters that touch that region; the others are kept. The result equals detect(grid) exactly
   * (same clusters, order, ids and viewpoints). Falls back to detect() when the geometry differs
   * or there is no previous result. The grid is kept by reference, as for detect().
   */
  bool update(const explorer_core::OccupancyGrid& grid, const cv::Rect& changed, std::vector<Frontier>& frontiers,
              std::string& error);

  /// Frontier cells found by the last detect() or update(), before clustering and size filtering.
  std::size_t frontierCellCount() const { return frontier_count_; }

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

  /**
   * Path distances [m] between the viewpoints of frontiers[nodes[a]] and frontiers[nodes[b]], after
   * computeReachability(): an nodes.size()^2 matrix, row-major, +inf where the wavefront from a's
   * viewpoint does not reach b's (only through dilated cells a robot may start in). The legs are
   * symmetric: one wavefront per node but the last, each stopped once it has settled the nodes
   * after it; then the robot's wavefront is restored, so pathDistance() still answers for the
   * robot. Nodes must be reachable frontiers.
   */
  std::vector<double> viewpointDistances(const std::vector<Frontier>& frontiers, const std::vector<int>& nodes);

  /// Cells the last wavefront reached (its cost is proportional to this).
  std::size_t reachedCells() const { return reached_.size; }

  /// True when the cell is free, outside the dilated obstacles and not on the grid's border.
  bool isClear(const explorer_core::Cell& c) const;

  const FrontierParams& params() const { return params_; }

private:
  /// Bit index of a cell in the packed masks (rows padded to whole words).
  std::size_t bit(int x, int y) const { return static_cast<std::size_t>(y) * row_bits_ + static_cast<std::size_t>(x); }
  static bool test(const std::vector<uint64_t>& m, std::size_t b) { return (m[b >> 6] >> (b & 63)) & 1u; }
  bool prepare(const explorer_core::OccupancyGrid& grid, std::string& error);
  const uint64_t* dilatedUnknown(int y);
  void maskRow(int y, const uint64_t* inflated, bool collect);
  void findFrontierCells();
  void cluster(std::vector<Frontier>& frontiers);
  void emitComponent(std::vector<explorer_core::Cell>& cells, uint32_t key, std::vector<Frontier>& out,
                     std::vector<uint32_t>& keys) const;
  /// Cells within `reach` (Chebyshev, cells) of the bounding box of `cells` that are `cells` or
  /// dilated frontier cells connected to them (8-connected) through dilated frontier cells.
  std::size_t narrowExtent(const std::vector<explorer_core::Cell>& cells, int reach) const;
  /// How far [cells] from a cluster narrowExtent looks: a function of min_frontier_length only.
  int narrowReach() const;
  void splitAndEmit(std::vector<explorer_core::Cell>& cells, std::vector<Frontier>& out) const;
  void resetWavefront();
  /// Dijkstra from `starts`; with `targets` > 0 it stops once that many cells marked in flood_
  /// have been settled.
  void wavefront(const std::vector<std::size_t>& starts, std::size_t targets = 0);
  void placeViewpoint(Frontier& f);
  /// The reachable clear cell nearest to `m` within `r` cells (after the wavefront); false if none.
  bool nearestReachableClear(const explorer_core::Cell& m, int r, explorer_core::Cell& best) const;
  /// The reachable clear cell nearest to `m` within `r` cells that is roomy() and sees `m` over
  /// known free cells; false if none (FrontierParams::viewpoint_margin).
  bool nearestRoomyView(const explorer_core::Cell& m, int r, explorer_core::Cell& best);
  /// Whether every cell within robot_radius + viewpoint_margin of `c` is known free.
  bool roomy(const explorer_core::Cell& c) const;
  /// Whether the segment between the two cell centres crosses only free cells.
  bool seesOverFree(const explorer_core::Cell& a, const explorer_core::Cell& b) const;
  /// Inclusive bounding box of the known (free or occupied) cells; lo > hi when there is none.
  void knownBox(explorer_core::Cell& lo, explorer_core::Cell& hi) const;
  double frontierNormalYaw(const Frontier& f) const;

  FrontierParams params_;
  explorer_core::OccupancyThresholds thresholds_;
  explorer_core::CellDisc disc_;
  double disc_resolution_{0.0};  ///< resolution disc_ was made for
  explorer_core::CellDisc roomy_disc_;  ///< robot_radius + viewpoint_margin (empty when off)
  std::vector<explorer_core::Cell> roomy_offsets_;  ///< of nearestRoomyView(): offsets, nearest first
  int roomy_offsets_radius_{-1};                    ///< the radius [cells] they were made for
  const explorer_core::OccupancyGrid* grid_{nullptr};
  explorer_core::GridGeometry geometry_;  ///< of the grid the masks and keys_ were made for
  bool masks_valid_{false};

  std::vector<explorer_core::Cell> frontier_cells_;  ///< scratch of detect(): frontier cells, row-major
  std::size_t frontier_count_{0};
  std::vector<uint32_t> keys_;  ///< per emitted frontier: bit index of its component's first cell
  std::vector<uint32_t> scratch_parent_, scratch_comp_, scratch_count_, scratch_first_;  ///< of cluster()

  // Packed masks of the whole grid, row_bits_ bits a row (bit(x, y)).
  int words_{0};               ///< 64-bit words a row
  std::size_t row_bits_{0};    ///< words_ * 64
  std::vector<uint64_t> free_;      ///< free cells
  std::vector<uint64_t> unknown_;   ///< unknown cells
  std::vector<uint64_t> frontier_;  ///< frontier cells
  std::vector<uint64_t> clear_;     ///< free, outside the dilated obstacles, not on the border
  std::vector<uint64_t> dilated_;   ///< free but inside the dilated obstacles, not on the border
  std::vector<uint64_t> edge_;      ///< frontier cells (as frontier_) but inside the dilated obstacles
  std::vector<uint64_t> walled_;    ///< scratch of computeGain(): unknown cells in short wall gaps
  detail::WallGapScratch wall_gap_scratch_;  ///< scratch of detail::closeWallGaps()
  std::vector<uint64_t> visited_;   ///< cells the last wavefront reached (their dist_ is valid)
  std::vector<uint64_t> flood_;     ///< scratch of update(): cells already gathered (all 0 between calls)
  std::vector<uint64_t> unknown_h_;  ///< ring of 3 rows of unknown_ dilated by one cell horizontally
  std::array<int, 3> unknown_h_row_{{-1, -1, -1}};  ///< the row in each ring slot
  std::vector<uint64_t> zero_row_;

  // Wavefront: a distance in steps of kStraight (one cell) and kDiagonal per reached cell, indexed
  // like the masks; only entries whose visited_ bit is set are meaningful (no initialisation).
  static constexpr uint32_t kStraight = 10;
  static constexpr uint32_t kDiagonal = 14;
  std::vector<uint32_t, detail::HugePageAllocator<uint32_t>> dist_;
  std::array<detail::CellQueue, kDiagonal + 1> buckets_;  ///< Dial's queue, one bucket per distance mod 15
  detail::CellQueue reached_;  ///< bit indices of the reached cells, to reset visited_ cheaply
  std::vector<std::size_t> starts_;  ///< the wavefront's start cells (reused between updates)
  bool reach_valid_{false};

  std::vector<uint32_t> gain_stamp_;  ///< per cell of the sensor window: last viewpoint that counted it
  uint32_t gain_generation_{0};
  std::vector<explorer_core::Cell> gain_offsets_;  ///< cells of every gain ray, relative to the start cell
  std::vector<std::size_t> gain_ray_end_;          ///< end of each ray in gain_offsets_
  double gain_resolution_{0.0};                    ///< resolution the offsets were made for
};

}  // namespace explorer_frontiers
