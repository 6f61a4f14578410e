#include "explorer_core/results_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace explorer_core
{
namespace
{
constexpr char kPathHeader[] = "sim_time_s,x,y,yaw";
}  // namespace

bool writeFileAtomically(const std::string& file, const std::function<void(std::ostream&)>& body,
                         std::string& error)
{
  const std::string tmp = file + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f)
    {
      error = file + ": cannot open " + tmp + " for writing";
      return false;
    }
    f << std::fixed;
    body(f);
    f.flush();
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

bool writePathCsv(const std::string& file, const std::vector<TimedPose>& path, std::string& error)
{
  return writeFileAtomically(
      file,
      [&](std::ostream& f) {
        f << kPathHeader << "\n" << std::setprecision(3);
        for (const auto& p : path)
          f << p.time << "," << p.pose.x << "," << p.pose.y << "," << p.pose.yaw << "\n";
      },
      error);
}

bool readNumericCsv(const std::string& file, const std::string& header, std::size_t columns,
                    std::vector<std::vector<double>>& rows, std::string& error)
{
  std::ifstream f(file);
  if (!f)
  {
    error = file + ": cannot open";
    return false;
  }
  std::string line;
  if (!std::getline(f, line) || line != header)
  {
    error = file + ": line 1: expected the header '" + header + "', got '" + line + "'";
    return false;
  }
  rows.clear();
  for (int number = 2; std::getline(f, line); ++number)
  {
    if (line.empty())
      continue;
    std::vector<double> values;
    std::istringstream row(line);
    std::string cell;
    bool ok = true;
    while (ok && std::getline(row, cell, ','))
    {
      std::istringstream in(cell);
      double v;
      ok = static_cast<bool>(in >> v) && (in >> std::ws).eof() && std::isfinite(v);
      values.push_back(v);
    }
    if (!ok || values.size() != columns || line.back() == ',')
    {
      error = file + ": line " + std::to_string(number) + ": expected " + std::to_string(columns) +
              " finite numbers (" + header + "), got '" + line + "'";
      return false;
    }
    rows.push_back(std::move(values));
  }
  return true;
}

bool readPathCsv(const std::string& file, std::vector<TimedPose>& path, std::string& error)
{
  std::vector<std::vector<double>> rows;
  if (!readNumericCsv(file, kPathHeader, 4, rows, error))
    return false;
  path.clear();
  for (const auto& r : rows)
  {
    if (!path.empty() && r[0] < path.back().time)
    {
      error = file + ": row " + std::to_string(path.size() + 1) + ": time " + std::to_string(r[0]) +
              " s goes back from " + std::to_string(path.back().time) + " s";
      return false;
    }
    path.push_back(TimedPose{r[0], Pose2D{r[1], r[2], r[3]}});
  }
  return true;
}

bool readResumePose(const std::string& results_dir, TimedPose& last, std::string& error)
{
  const std::string file = results_dir + "/path.csv";
  std::vector<TimedPose> path;
  if (!readPathCsv(file, path, error))
    return false;
  if (path.empty())
  {
    error = file + ": no pose recorded: nothing to resume from";
    return false;
  }
  last = path.back();
  return true;
}

}  // namespace explorer_core
