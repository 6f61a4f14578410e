// Scan-to-map matching: a correlative search over (x, y, yaw) around a predicted pose, coarse to
// fine with branch and bound on multi-resolution lookup tables. No ROS here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "explorer_core/types.h"
#include "explorer_mapping/log_odds_mapper.h"

namespace explorer_mapping
{
/// Parameters of CorrelativeScanMatcher. Lengths in metres, angles in radians.
struct ScanMatcherParams
{
  double linear_window{0.2};   ///< search +- this around the predicted position, along x and y [m]
  double angular_window{0.2};  ///< search +- this around the predicted heading [rad]
  /// Heading step [rad]; 0: the step that moves the farthest return by one cell (Olson 2009).
  double angular_step{0.0};
  int levels{4};  ///< lookup tables of 1, 2, .., 2^(levels-1) cells; 1 = exhaustive search
  /// A match is accepted when the mean hit probability of the returns reaches this (0..1); among
  /// such poses the search takes the best with the motion prior below.
  double min_score{0.45};
  int min_points{20};        ///< fewer usable returns: no matching, the prediction is kept
  double max_range{0.0};     ///< returns beyond this are not matched [m]; 0: all below range_max
  /// Hit probability of a cell never observed (and of cells off the map); the floor of every cell.
  double unknown_probability{0.1};
  /// Motion prior of the search: a candidate's score is multiplied by
  /// exp(-(translation_prior_weight d)^2 - (rotation_prior_weight a)^2), d [m] and a [rad] its
  /// offset from the prediction, so that where the scan does not fix the pose (along a corridor)
  /// the odometry is kept. 0, 0: every pose of the window is equally likely.
  double translation_prior_weight{3.0};  ///< [1/m]
  double rotation_prior_weight{1.0};     ///< [1/rad]

  // Refinement of the search's best pose on the bicubic-interpolated map (Ceres).
  bool refine{true};                   ///< false: the lattice pose of the search is the result
  double refine_translation_weight{1.0};   ///< pull towards the predicted position [1/m]
  double refine_rotation_weight{10.0};     ///< pull towards the predicted heading [1/rad]
  int refine_max_iterations{20};

  bool validate(std::string* why = nullptr) const;
};

/// Reads every ScanMatcherParams field through `get(key, value&)` (untouched when absent).
template <class Get>
void readParams(Get&& get, ScanMatcherParams& p)
{
  get("match_linear_window", p.linear_window);
  get("match_angular_window", p.angular_window);
  get("match_angular_step", p.angular_step);
  get("match_levels", p.levels);
  get("match_min_score", p.min_score);
  get("match_min_points", p.min_points);
  get("match_max_range", p.max_range);
  get("match_unknown_probability", p.unknown_probability);
  get("match_translation_prior_weight", p.translation_prior_weight);
  get("match_rotation_prior_weight", p.rotation_prior_weight);
  get("match_refine", p.refine);
  get("match_refine_translation_weight", p.refine_translation_weight);
  get("match_refine_rotation_weight", p.refine_rotation_weight);
  get("match_refine_max_iterations", p.refine_max_iterations);
}

/// Outcome of one match. Expected failures are statuses, never exceptions.
enum class MatchStatus
{
  kMatched,       ///< pose is the best pose of the search (with the prior), its score >= min_score
  kLowScore,      ///< nothing in the window reached min_score; pose is the prediction
  kTooFewPoints,  ///< fewer than min_points usable returns (all NaN/inf, 0 beams, ...); pose is the prediction
  kInvalidInput,  ///< the scan fails checkScan() or the prediction is not finite; `why` says which
};

const char* toString(MatchStatus s);

struct MatchResult
{
  MatchStatus status{MatchStatus::kInvalidInput};
  explorer_core::Pose2D pose;  ///< sensor pose in the map frame [m, rad]
  double score{0.0};           ///< mean hit probability of the returns at the lattice pose (0..1), no prior
  int points{0};               ///< returns used
  long long candidates{0};     ///< poses scored (all levels), for the benchmark and tests
  explorer_core::Pose2D lattice_pose;  ///< the search's best pose, before refinement
  bool refined{false};         ///< pose comes from the refinement (else from the search lattice)
  std::string why;             ///< for kInvalidInput / kTooFewPoints: what was wrong, with the value
};

/**
 * Correlative scan-to-map matching (Olson, "Real-Time Correlative Scan Matching", ICRA 2009) with
 * the branch-and-bound search of Hess et al. ("Real-Time Loop Closure in 2D LIDAR SLAM", ICRA 2016,
 * as in Cartographer's FastCorrelativeScanMatcher2D). The map is scored as a hit probability per
 * cell, p = 1 / (1 + exp(-l)) floored at unknown_probability. For each heading of the window the
 * returns are rotated and rasterised once; translations are whole cells. Level d's lookup table
 * holds, at each cell, the maximum of the 2^d x 2^d block of cells above and to the right of it,
 * so a candidate's level-d score bounds the scores of the 4^d finer candidates it stands for, and a
 * branch is cut when its bound is no better than the best full-resolution score so far. The
 * search's result is the exact maximum of the exhaustive search on the (cell, angular step) lattice.
 * Scores are weighted by a motion prior around the prediction (Olson's p(x | u); the Gaussian
 * factor of Cartographer's RealTimeCorrelativeScanMatcher2D); a coarse candidate's bound takes the
 * factor of the offset nearest the prediction in its block, so the search stays exact.
 * Then (refine) that pose is refined by nonlinear least squares on the bicubic interpolation of the
 * same probabilities (Ceres, as Cartographer's CeresScanMatcher2D), with the pose pulled towards
 * the prediction, which removes the lattice's quantisation: without it a drift slower than a cell
 * per scan is never corrected, and the map is painted along with it. A refinement that leaves the
 * search's cell neighbourhood is discarded.
 *
 * Tables are built only over the box the window can reach, from the mapper's current cells, on
 * each call. Not thread-safe (scratch buffers are reused).
 */
class CorrelativeScanMatcher
{
public:
  /// @throws std::invalid_argument when params.validate() fails (the message names the value).
  explicit CorrelativeScanMatcher(const ScanMatcherParams& params);

  /**
   * Best sensor pose (map frame) of `scan` against `map`, searched around `predicted` (the sensor
   * pose in the map frame). Never throws on bad data: see MatchStatus.
   */
  MatchResult match(const LogOddsMapper& map, const explorer_core::Pose2D& predicted, const RangeScan& scan);

  const ScanMatcherParams& params() const { return params_; }

private:
  struct Candidate
  {
    int angle;   // index into rotated_
    int ox, oy;  // translation [cells] relative to the prediction
    float score;  // with the motion prior (a bound above level 0); the search's order
    float raw;    // without it (a bound above level 0): a branch below min_score is cut
  };

  float score(int level, const Candidate& c) const;
  /// The motion prior's factor for the offsets [ox, ox + span) x [oy, oy + span) at heading `angle`:
  /// that of the offset nearest the prediction (an upper bound over the block).
  float prior(int angle, int ox, int oy, int span) const;
  void search(int level, std::vector<Candidate>& candidates, Candidate& best, long long& scored);

  ScanMatcherParams params_;
  std::vector<float> probability_lut_;  // index: stored log-odds + 32768
  // Scratch, reused from call to call.
  std::vector<std::pair<float, float>> points_;     // returns in the sensor frame [m]
  std::vector<std::vector<int>> rotated_;           // per heading: cell index (x + y * stride) of each return
  std::vector<double> angles_;                      // heading offset of each rotated_ entry [rad]
  std::vector<std::vector<float>> tables_;          // per level, over the box, row stride stride_
  std::vector<int16_t> region_;
  int stride_{0};
  int window_cells_{0};
  double resolution_{0.05};
};

}  // namespace explorer_mapping
