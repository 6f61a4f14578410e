#include "explorer/exploration_report.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>
#include <type_traits>

namespace explorer
{
namespace
{
constexpr char kCoverageHeader[] = "sim_time_s,known_free_m2,known_m2,distance_m";

using explorer_core::writeFileAtomically;

/// Reads coverage.csv as writeCoverageCsv() writes it.
bool readCoverageCsv(const std::string& file, std::vector<CoverageSample>& out, std::string& error)
{
  std::vector<std::vector<double>> rows;
  if (!explorer_core::readNumericCsv(file, kCoverageHeader, 4, rows, error))
    return false;
  out.clear();
  for (const auto& r : rows)
    out.push_back(CoverageSample{r[0], r[1], r[2], r[3]});
  return true;
}

/// The counters of a summary.yaml that a resumed run carries on.
bool readSummaryYaml(const std::string& file, ExplorationReport::Summary& s, double& distance, std::string& error)
{
  try
  {
    const YAML::Node root = YAML::LoadFile(file);
    if (!root.IsMap())
    {
      error = file + ": not a YAML map";
      return false;
    }
    auto read = [&](const char* key, auto& value) {
      if (!root[key])
        throw std::runtime_error(std::string(key) + ": missing");
      try
      {
        value = root[key].as<std::decay_t<decltype(value)>>();
      }
      catch (const YAML::Exception&)
      {
        throw std::runtime_error(std::string(key) + ": cannot read '" + root[key].Scalar() + "'");
      }
    };
    read("outcome", s.outcome);
    read("sim_time_s", s.sim_time_s);
    read("collisions", s.collisions);
    read("replans", s.replans);
    read("planning_failures", s.planning_failures);
    read("goals", s.goals);
    read("distance_m", distance);
  }
  catch (const YAML::Exception& e)
  {
    error = file + ": " + e.what();
    return false;
  }
  catch (const std::runtime_error& e)
  {
    error = file + ": " + e.what();
    return false;
  }
  if (!std::isfinite(s.sim_time_s) || s.sim_time_s < 0.0 || !std::isfinite(distance) || distance < 0.0)
  {
    error = file + ": sim_time_s " + std::to_string(s.sim_time_s) + " and distance_m " + std::to_string(distance) +
            " must be finite and >= 0";
    return false;
  }
  return true;
}
}  // namespace

CoverageSample measureCoverage(const explorer_core::OccupancyGrid& grid, const explorer_core::OccupancyThresholds& t)
{
  std::size_t free = 0, occupied = 0;
  for (const int8_t v : grid.data)
  {
    free += t.isFree(v);
    occupied += t.isOccupied(v);
  }
  const double cell = grid.geometry.resolution * grid.geometry.resolution;
  CoverageSample s;
  s.known_free_m2 = free * cell;
  s.known_m2 = (free + occupied) * cell;
  return s;
}

void ExplorationReport::addPose(double time, const explorer_core::Pose2D& pose, double max_step)
{
  if (!explorer_core::isFinite(pose))
    return;
  if (!have_last_)
  {
    have_last_ = true;
    last_ = pose;
    path_.push_back(PathSample{offset_ + time, pose});
    return;
  }
  const double step = std::hypot(pose.x - last_.x, pose.y - last_.y);
  if (step < path_spacing_)
    return;
  if (step <= max_step)
    distance_ += step;
  last_ = pose;
  path_.push_back(PathSample{offset_ + time, pose});
}

void ExplorationReport::addCoverage(double time, double known_free_m2, double known_m2)
{
  coverage_.push_back(CoverageSample{offset_ + time, known_free_m2, known_m2, distance_});
}

double ExplorationReport::timeToFraction(double fraction) const
{
  if (coverage_.empty())
    return -1.0;
  const double target = fraction * coverage_.back().known_m2;
  for (const auto& c : coverage_)
    if (c.known_m2 >= target)
      return c.time;
  return -1.0;
}

bool ExplorationReport::resume(const std::string& dir, std::string& error)
{
  std::vector<CoverageSample> coverage;
  std::vector<PathSample> path;
  Summary summary;
  double distance = 0.0;
  if (!readCoverageCsv(dir + "/coverage.csv", coverage, error) ||
      !explorer_core::readPathCsv(dir + "/path.csv", path, error) ||
      !readSummaryYaml(dir + "/summary.yaml", summary, distance, error))
    return false;
  coverage_ = std::move(coverage);
  path_ = std::move(path);
  resumed_ = summary;
  // The summary's time has fewer decimals than the samples': the later of them, so that times
  // never go back.
  offset_ = summary.sim_time_s;
  if (!path_.empty())
    offset_ = std::max(offset_, path_.back().time);
  if (!coverage_.empty())
    offset_ = std::max(offset_, coverage_.back().time);
  distance_ = distance;
  have_last_ = !path_.empty();
  if (have_last_)
    last_ = path_.back().pose;
  return true;
}

bool ExplorationReport::writeCoverageCsv(const std::string& file, std::string& error) const
{
  return writeFileAtomically(
      file,
      [&](std::ostream& f) {
        f << kCoverageHeader << "\n" << std::setprecision(3);
        for (const auto& c : coverage_)
          f << c.time << "," << c.known_free_m2 << "," << c.known_m2 << "," << c.distance_m << "\n";
      },
      error);
}

bool ExplorationReport::writePathCsv(const std::string& file, std::string& error) const
{
  return explorer_core::writePathCsv(file, path_, error);
}

bool ExplorationReport::writeSummaryYaml(const std::string& file, const Summary& s, std::string& error) const
{
  const CoverageSample last = coverage_.empty() ? CoverageSample{} : coverage_.back();
  return writeFileAtomically(
      file,
      [&](std::ostream& f) {
        f << std::setprecision(2);
        f << "outcome: " << s.outcome << "\n"
          << "sim_time_s: " << offset_ + s.sim_time_s << "\n"
          << "distance_m: " << distance_ << "\n"
          << "collisions: " << resumed_.collisions + s.collisions << "\n"
          << "replans: " << resumed_.replans + s.replans << "\n"
          << "planning_failures: " << resumed_.planning_failures + s.planning_failures << "\n"
          << "goals: " << resumed_.goals + s.goals << "\n"
          << "known_free_m2: " << last.known_free_m2 << "\n"
          << "known_m2: " << last.known_m2 << "\n"
          << "t50_s: " << timeToFraction(0.50) << "\n"
          << "t90_s: " << timeToFraction(0.90) << "\n"
          << "t95_s: " << timeToFraction(0.95) << "\n"
          << "t99_s: " << timeToFraction(0.99) << "\n";
      },
      error);
}

}  // namespace explorer
