// The parameter tests' one way to read the shipped YAML the way the launch files compose it, and to
// compare a parameter struct's defaults with it (issue #12: a struct default equals its YAML).
// Header-only, for tests and tools; the nodelets read parameters from the parameter server.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace explorer_core
{
/// key -> value of the YAML files loaded in order (a later file overrides, as rosparam load does).
inline std::map<std::string, YAML::Node> composeYaml(const std::vector<std::string>& files)
{
  std::map<std::string, YAML::Node> out;
  for (const auto& f : files)
    for (const auto& kv : YAML::LoadFile(f))
      out[kv.first.as<std::string>()] = kv.second;
  return out;
}

/// A parameter value as a message shows it: strings quoted, numbers with 17 significant digits.
template <class T>
std::string paramText(const T& v)
{
  if constexpr (std::is_same_v<T, std::string>)
    return "'" + v + "'";
  else
  {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
}

/**
 * A getter for a struct's key visitor (forEachParam, readParams, load): each key it is handed is
 * added to `known` (when given), and "key: default D, YAML Y" to `out` when the composed YAML holds
 * the key with another value than the field's. Run it over a default-constructed struct.
 */
struct DefaultsDiffer
{
  const std::map<std::string, YAML::Node>& yaml;
  std::vector<std::string>& out;
  std::set<std::string>* known{nullptr};

  template <class T>
  bool operator()(const char* key, T& field) const
  {
    if (known)
      known->insert(key);
    const auto it = yaml.find(key);
    if (it == yaml.end())
      return true;
    const T shipped = it->second.as<T>();
    if (!(shipped == field))
      out.push_back(std::string(key) + ": default " + paramText(field) + ", YAML " + paramText(shipped));
    return true;
  }
};

}  // namespace explorer_core
