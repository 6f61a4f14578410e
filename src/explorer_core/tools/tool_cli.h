// Command-line helpers shared by the bench's ROS-free tools (seeable_area, oracle_tour). No ROS.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace explorer_core
{
namespace tool_cli
{
/// The whole file as bytes; false when it cannot be opened.
inline bool readFile(const std::string& path, std::string& out)
{
  std::ifstream f(path, std::ios::binary);
  if (!f)
    return false;
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

/// A finite number and nothing after it.
inline bool parseDouble(const char* s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(v);
}

/// The value of option `option` into `dst`, or a message naming the tool, option, value and bounds
/// and exit code 2.
inline void numberOption(const char* tool, const std::string& option, const char* value, double lo, double hi,
                         double& dst)
{
  double d = 0.0;
  if (!parseDouble(value, d) || d < lo || d > hi)
  {
    std::fprintf(stderr, "%s: %s %s: not a number in [%g, %g]\n", tool, option.c_str(), value, lo, hi);
    std::exit(2);
  }
  dst = d;
}
}  // namespace tool_cli
}  // namespace explorer_core
