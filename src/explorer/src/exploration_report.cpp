#include "explorer/exploration_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>

namespace explorer
{
namespace
{
/// Writes through a temporary file and a rename, so an earlier report is never left half written.
template <class Body>
bool writeAtomically(const std::string& file, std::string& error, Body&& body)
{
  const std::string tmp = file + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f)
    {
      error = file + ": cannot open for writing";
      return false;
    }
    f << std::fixed;
    body(f);
    if (!f.good())
    {
      f.close();
      std::remove(tmp.c_str());
      error = file + ": write failed";
      return false;
    }
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    error = file + ": cannot rename " + tmp + " into place";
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
    path_.push_back(PathSample{time, pose});
    return;
  }
  const double step = std::hypot(pose.x - last_.x, pose.y - last_.y);
  if (step < path_spacing_)
    return;
  if (step <= max_step)
    distance_ += step;
  last_ = pose;
  path_.push_back(PathSample{time, pose});
}

void ExplorationReport::addCoverage(double time, double known_free_m2, double known_m2)
{
  coverage_.push_back(CoverageSample{time, known_free_m2, known_m2, distance_});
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

bool ExplorationReport::writeCoverageCsv(const std::string& file, std::string& error) const
{
  return writeAtomically(file, error, [&](std::ostream& f) {
    f << "sim_time_s,known_free_m2,known_m2,distance_m\n" << std::setprecision(3);
    for (const auto& c : coverage_)
      f << c.time << "," << c.known_free_m2 << "," << c.known_m2 << "," << c.distance_m << "\n";
  });
}

bool ExplorationReport::writePathCsv(const std::string& file, std::string& error) const
{
  return writeAtomically(file, error, [&](std::ostream& f) {
    f << "sim_time_s,x,y,yaw\n" << std::setprecision(3);
    for (const auto& p : path_)
      f << p.time << "," << p.pose.x << "," << p.pose.y << "," << p.pose.yaw << "\n";
  });
}

bool ExplorationReport::writeSummaryYaml(const std::string& file, const Summary& s, std::string& error) const
{
  const CoverageSample last = coverage_.empty() ? CoverageSample{} : coverage_.back();
  return writeAtomically(file, error, [&](std::ostream& f) {
    f << std::setprecision(2);
    f << "outcome: " << s.outcome << "\n"
      << "sim_time_s: " << s.sim_time_s << "\n"
      << "distance_m: " << distance_ << "\n"
      << "collisions: " << s.collisions << "\n"
      << "replans: " << s.replans << "\n"
      << "planning_failures: " << s.planning_failures << "\n"
      << "goals: " << s.goals << "\n"
      << "known_free_m2: " << last.known_free_m2 << "\n"
      << "known_m2: " << last.known_m2 << "\n"
      << "t50_s: " << timeToFraction(0.50) << "\n"
      << "t90_s: " << timeToFraction(0.90) << "\n"
      << "t95_s: " << timeToFraction(0.95) << "\n"
      << "t99_s: " << timeToFraction(0.99) << "\n";
  });
}

}  // namespace explorer
