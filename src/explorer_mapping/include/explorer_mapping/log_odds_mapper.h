// Log-odds occupancy-grid mapping from 2D range scans with known sensor poses. No ROS here.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/types.h"

namespace explorer_mapping
{
/**
 * Parameters of LogOddsMapper. Log-odds are natural-log odds, l = ln(p / (1 - p)); a cell starts at
 * l = 0 (p = 0.5, unknown). Lengths are in metres, in the map frame.
 */
struct MapperParams
{
  double resolution{0.05};  ///< cell size [m]

  // Inverse sensor model (Thrun, Burgard & Fox, Probabilistic Robotics, 2005, sec. 9.2).
  /// Added to the cell holding a return (p = 0.60). As large as the miss, so that a free cell in
  /// front of a surface, reached by range noise in part of the scans, does not turn occupied
  /// (docs/mapping.md: with 0.85 walls grow a cell thicker in the office test).
  double log_odds_hit{0.4};
  double log_odds_miss{-0.4};      ///< added to each cell a beam passes through (p = 0.40)
  double log_odds_min{-2.0};       ///< lower clamp, so that a cell can become occupied again (p = 0.12)
  double log_odds_max{3.5};        ///< upper clamp, so that a cell can become free again (p = 0.97)
  double log_odds_occupied{0.62};  ///< exported as 100 above this (p = 0.65)
  double log_odds_free{-1.4};      ///< exported as 0 below this (p = 0.20); in between: -1

  // Bounds. The cell lattice is fixed by (origin_x, origin_y): growth adds whole cells.
  bool grow{true};          ///< true: the map grows to fit; false: fixed bounds, beams clipped to them
  double origin_x{-10.0};   ///< lower-left corner of the initial (grow) or fixed map [m]
  double origin_y{-10.0};   ///< [m]
  double width{20.0};       ///< initial (grow) or fixed size along x [m]
  double height{20.0};      ///< along y [m]
  double grow_margin{5.0};  ///< added beyond what is needed when the map grows, so it grows seldom [m]
  double max_size{400.0};   ///< the map never grows wider or taller than this; beyond it beams are clipped [m]

  // Range handling (REP-117). NaN, -inf and r < range_min are skipped.
  double max_range{0.0};  ///< returns beyond this are traced up to it without a hit [m]; 0: the scan's range_max
  bool clear_no_return{false};        ///< +inf and r >= range_max (no return) clear free space ...
  double no_return_clear_range{5.0};  ///< ... up to this distance (and never beyond max_range) [m]
  /// A return that meets its surface at a grazing angle a below 30 degrees (the surface's line
  /// through the return, its direction from the returns of the two neighbouring beams when the
  /// three lie on a line): over the last grazing_margin * resolution / tan(a) of the beam (at most
  /// half of it), where it runs within about this many cells of the surface, a cell that the line
  /// crosses by more than a tenth of a cell gets no miss. That cell holds part of the surface: a
  /// wall thinner than a cell shares it with free space, and the beams that skim the wall would
  /// erase it. The free cells in front of a wall still get their misses. 0: every cell a beam
  /// passes gets the miss. [cells]
  double grazing_margin{1.0};

  /// False with `why` naming the parameter and its value when a value is unusable.
  bool validate(std::string* why = nullptr) const;
};

/**
 * Reads every MapperParams field through `get(key, value&)`, which leaves `value` untouched when the
 * key is absent. One loader for the nodelet (ROS parameters) and the config test (YAML).
 */
template <class Get>
void readParams(Get&& get, MapperParams& p)
{
  get("resolution", p.resolution);
  get("log_odds_hit", p.log_odds_hit);
  get("log_odds_miss", p.log_odds_miss);
  get("log_odds_min", p.log_odds_min);
  get("log_odds_max", p.log_odds_max);
  get("log_odds_occupied", p.log_odds_occupied);
  get("log_odds_free", p.log_odds_free);
  get("grow", p.grow);
  get("origin_x", p.origin_x);
  get("origin_y", p.origin_y);
  get("width", p.width);
  get("height", p.height);
  get("grow_margin", p.grow_margin);
  get("max_size", p.max_size);
  get("max_range", p.max_range);
  get("clear_no_return", p.clear_no_return);
  get("no_return_clear_range", p.no_return_clear_range);
  get("grazing_margin", p.grazing_margin);
}

/// Log-odds of a probability, and back.
double logOdds(double p);
double probability(double log_odds);

/**
 * One planar range scan in the sensor frame, with the fields of sensor_msgs/LaserScan: beam i points
 * along angle_min + i * angle_increment [rad] (counter-clockwise from the sensor's x axis).
 */
struct RangeScan
{
  double angle_min{0.0};        ///< [rad]
  double angle_max{0.0};        ///< [rad], angle of the last beam
  double angle_increment{0.0};  ///< [rad], may be negative (a sensor mounted upside down)
  double range_min{0.0};        ///< [m]
  double range_max{0.0};        ///< [m]
  std::vector<float> ranges;    ///< [m]; NaN, +-inf as REP-117 defines them
};

/**
 * False with `why` naming the field and value when a scan cannot be used as a whole: non-finite or
 * zero angles/increment, range limits not 0 <= range_min < range_max, or a number of ranges that
 * does not match (angle_max - angle_min) / angle_increment + 1.
 */
bool checkScan(const RangeScan& scan, std::string* why = nullptr);

/// What integrate() did with the beams of one scan.
struct IntegrationStats
{
  int hits{0};               ///< returns within range: cleared up to, and marked at, the return
  int truncated{0};          ///< returns beyond max_range: cleared up to max_range
  int no_return_cleared{0};  ///< no return, cleared up to no_return_clear_range
  int no_return_skipped{0};  ///< no return, not used (clear_no_return false)
  int invalid{0};            ///< NaN, -inf or below range_min: skipped
  bool grew{false};          ///< the grid grew (its geometry changed)
  bool clipped{false};       ///< some beam left the (fixed or max_size) bounds and was cut there
};

/// Inclusive box of cells [min_x, max_x] x [min_y, max_y] in the current grid; empty when max < min.
struct CellBox
{
  int min_x{0};
  int min_y{0};
  int max_x{-1};
  int max_y{-1};

  bool empty() const { return max_x < min_x || max_y < min_y; }
  void add(int x, int y);
  void add(const CellBox& b);
};

/**
 * Occupancy grid mapping with the log-odds inverse sensor model (Moravec & Elfes 1985; Thrun et al.
 * 2005, ch. 9): every cell a beam passes through gets log_odds_miss, the cell holding its return
 * log_odds_hit, each clamped to [log_odds_min, log_odds_max]. Cells are traversed exactly
 * (explorer_core::traverseCells, Amanatides & Woo 1987). Within one scan a cell that holds a return
 * is updated once, as a hit, and not cleared by neighbouring beams that graze it; a return lying
 * exactly on a cell border belongs to the cell beyond it (the surface bounds the obstacle).
 *
 * Log-odds are stored as int16 (1/1000 units), row-major like explorer_core::OccupancyGrid, so a
 * 4000 x 4000 map takes 32 MB and one beam step costs one add and one clamp. Not thread-safe.
 */
class LogOddsMapper
{
public:
  /// @throws std::invalid_argument when params.validate() fails (the message names the value).
  explicit LogOddsMapper(const MapperParams& params);

  /**
   * Integrates one scan taken from `sensor_pose` (the sensor frame's pose in the map frame [m, rad]).
   * Grows the map first when params.grow and a beam would leave it. A non-finite pose or a scan that
   * fails checkScan() changes nothing (all beams counted invalid).
   */
  IntegrationStats integrate(const explorer_core::Pose2D& sensor_pose, const RangeScan& scan);

  const MapperParams& params() const { return params_; }
  const explorer_core::GridGeometry& geometry() const { return geometry_; }

  /// Log-odds of a cell (0 for cells never observed); the cell must be inside geometry().
  double logOddsAt(int cx, int cy) const;
  /// The exported value of a cell: -1 unknown, 0 free, 100 occupied.
  int8_t valueAt(int cx, int cy) const;
  /// Storage units per log-odds unit of readRegion()'s values.
  static constexpr double kUnitsPerLogOdds = 1000.0;
  /**
   * The stored log-odds (kUnitsPerLogOdds per unit) of the cells of `box`, row-major, box width x
   * height, row 0 at box.min_y; cells outside the grid read 0 (unknown). Empty when the box is.
   */
  void readRegion(const CellBox& box, std::vector<int16_t>& out) const;
  /// Number of scans integrate() has placed in the map (reset() zeroes it).
  long long scansIntegrated() const { return scans_integrated_; }

  /// Cells changed since the last export (in current cell coordinates; growth shifts it along).
  const CellBox& dirtyBox() const { return dirty_; }

  /// The whole map as -1/0/100; clears the dirty box.
  explorer_core::OccupancyGrid exportGrid();
  /**
   * Brings `out` up to date: when it has the mapper's geometry only the dirty box is rewritten,
   * otherwise all of it. Clears the dirty box. @return the box of cells rewritten.
   */
  CellBox exportInto(explorer_core::OccupancyGrid& out);

  /**
   * Starts from a saved map (a resumed exploration): each occupied cell of `prior` is set to the
   * log-odds halfway between log_odds_occupied and log_odds_max, each free cell halfway between
   * log_odds_free and log_odds_min, so that it exports as it was saved and new scans can still
   * overturn it (about 9 misses, or 6 hits, with the shipped values); unknown cells are left as
   * they are. A cell of the prior goes to the cell holding its centre. The map grows to hold the
   * prior; what lies beyond the fixed bounds or max_size is dropped and counted in `dropped`.
   * False, changing nothing, with `why` naming both values when the prior's resolution is not
   * params().resolution or the prior is not a valid grid.
   */
  bool loadPrior(const explorer_core::OccupancyGrid& prior, std::string* why = nullptr, long long* dropped = nullptr);

  /// Forgets everything: back to the initial bounds, all cells unknown.
  void reset();

private:
  struct Beam
  {
    double gx1, gy1;  // end point [cells]: relative to the sensor, then absolute once placed
    bool hit;         // the end cell holds a return
    double gx0, gy0;  // start point [cells] (the sensor, or where the beam enters the grid)
    std::size_t index;  // of the range in the scan
    double keep;        // over the last `keep` cells, cells the surface crosses get no miss (grazing_margin)
    double nx, ny;      // the surface's unit normal towards the sensor (when keep > 0)
  };

  /// Sets each hit beam's `keep` from its incidence on the surface its neighbours' returns trace.
  void markGrazing(double margin);
  void ensureContains(double gx_min, double gy_min, double gx_max, double gy_max);
  void resize(int add_left, int add_bottom, int add_right, int add_top);
  const std::vector<std::pair<double, double>>& directions(const RangeScan& scan);
  int8_t classify(int16_t v) const
  {
    return v > occupied_ ? explorer_core::kOccupied : (v < free_ ? explorer_core::kFree : explorer_core::kUnknown);
  }

  MapperParams params_;
  explorer_core::GridGeometry geometry_;
  int max_cells_;  // max width / height [cells]
  long long origin_cells_x_{0}, origin_cells_y_{0};  // grid origin - configured origin [cells]
  std::vector<int16_t> cells_;
  int16_t hit_, miss_, min_, max_, occupied_, free_;  // params in storage units
  CellBox dirty_;
  long long scans_integrated_{0};

  // Scratch reused from scan to scan (no allocation in the steady state).
  std::vector<Beam> beams_;
  std::vector<std::pair<std::size_t, int16_t>> hit_cells_;  // index, value before this scan
  std::vector<std::pair<double, double>> dirs_;             // cos, sin of each beam angle
  double dirs_angle_min_{0.0}, dirs_increment_{0.0};
};

}  // namespace explorer_mapping
