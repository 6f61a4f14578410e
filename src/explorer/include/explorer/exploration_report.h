// What an exploration run leaves behind: coverage over time, the path travelled and a summary.
// ROS-free; the loop nodelet feeds it and writes the files into the results folder.
#pragma once

#include <string>
#include <vector>

#include "explorer_core/grid.h"
#include "explorer_core/results_io.h"
#include "explorer_core/types.h"

namespace explorer
{
struct CoverageSample
{
  double time{0.0};           ///< [s] since exploration started
  double known_free_m2{0.0};  ///< area of cells known to be free [m2]
  double known_m2{0.0};       ///< area of cells known (free or occupied) [m2]
  double distance_m{0.0};     ///< distance travelled so far [m]
};

using PathSample = explorer_core::TimedPose;

/// Known and known-free area [m2] of a grid.
CoverageSample measureCoverage(const explorer_core::OccupancyGrid& grid, const explorer_core::OccupancyThresholds& t);

class ExplorationReport
{
public:
  /// @param path_spacing [m] between stored path poses
  explicit ExplorationReport(double path_spacing = 0.05) : path_spacing_(path_spacing) {}

  /**
   * Continues the report of an earlier run from its results folder (coverage.csv, path.csv and
   * summary.yaml, as written by this class): its samples are kept, the times given from now on
   * are counted from the end of that run, its distance and counters are carried on, and the next
   * pose joins its last one. Call it on a new report only. False, with `error` naming the file and
   * line, when a file is missing or malformed; the report is left empty then.
   */
  bool resume(const std::string& dir, std::string& error);
  /// [s] of the resumed run that the times of this one follow (0 without resume()).
  double timeOffset() const { return offset_; }

  /// Adds a robot pose; distance accumulates, except over jumps above max_step [m] (a teleport or
  /// a localisation correction), which are not driven.
  void addPose(double time, const explorer_core::Pose2D& pose, double max_step = 1.0);
  /// Adds a coverage sample at `time` (the distance is filled in from the poses). Times are [s]
  /// since this run started; a resumed report stores them after the earlier run's.
  void addCoverage(double time, double known_free_m2, double known_m2);

  double distance() const { return distance_; }
  const std::vector<CoverageSample>& coverage() const { return coverage_; }
  const std::vector<PathSample>& path() const { return path_; }

  /// First time [s] at which the known area reached `fraction` of the final known area; -1 if never.
  double timeToFraction(double fraction) const;

  /// coverage.csv: sim_time_s,known_free_m2,known_m2,distance_m
  bool writeCoverageCsv(const std::string& file, std::string& error) const;
  /// path.csv: sim_time_s,x,y,yaw
  bool writePathCsv(const std::string& file, std::string& error) const;

  struct Summary
  {
    std::string outcome;
    double sim_time_s{0.0};
    unsigned collisions{0};
    unsigned replans{0};
    unsigned planning_failures{0};
    unsigned goals{0};
  };
  /// summary.yaml with the figures of the interface (outcome, sim_time_s, distance_m,
  /// collisions, replans, planning_failures, known_free_m2, t50_s, t90_s, t95_s, t99_s, ...).
  /// `s` holds this run's figures; a resumed report adds the earlier run's time and counters.
  bool writeSummaryYaml(const std::string& file, const Summary& s, std::string& error) const;

private:
  double path_spacing_;
  double offset_{0.0};  // [s] the resumed run's time
  Summary resumed_;     // the resumed run's counters (zero without resume())
  double distance_{0.0};
  bool have_last_{false};
  explorer_core::Pose2D last_;
  std::vector<CoverageSample> coverage_;
  std::vector<PathSample> path_;
};

}  // namespace explorer
