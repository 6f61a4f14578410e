// The files an exploration leaves behind that other nodes read back: writing them whole, and the
// travelled path (path.csv) that a resumed run starts from. No ROS here.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "explorer_core/types.h"

namespace explorer_core
{
/**
 * Writes `file` through `<file>.tmp` and a rename, so a reader (or a crash) never sees it half
 * written: `body` writes the content (std::fixed is set). False with `error` naming the file when
 * it cannot be opened, written or renamed; the temporary file is removed then.
 */
bool writeFileAtomically(const std::string& file, const std::function<void(std::ostream&)>& body,
                         std::string& error);

/**
 * Reads a CSV file of numbers: the first line must be `header`, each further non-empty line
 * `columns` finite numbers separated by commas. False with `error` naming the file, the line and
 * what is wrong otherwise (or when the file cannot be opened).
 */
bool readNumericCsv(const std::string& file, const std::string& header, std::size_t columns,
                    std::vector<std::vector<double>>& rows, std::string& error);

/// One pose of a travelled path, at `time` [s] since the exploration started.
struct TimedPose
{
  double time{0.0};
  Pose2D pose;
};

/// path.csv: a header `sim_time_s,x,y,yaw`, then one pose per row (3 decimals), written atomically.
bool writePathCsv(const std::string& file, const std::vector<TimedPose>& path, std::string& error);

/**
 * Reads a path.csv as writePathCsv() writes it. False, with `error` naming the file, the line and
 * what is wrong, on a missing file, a wrong header, a row that is not four finite numbers, or a
 * time that goes back.
 */
bool readPathCsv(const std::string& file, std::vector<TimedPose>& path, std::string& error);

/**
 * The pose to resume an exploration from: the last row of `<results_dir>/path.csv` (the robot's
 * last recorded pose in the map frame, and its time). False with `error` as readPathCsv(), or when
 * the path has no row.
 */
bool readResumePose(const std::string& results_dir, TimedPose& last, std::string& error);

}  // namespace explorer_core
