#include "explorer_frontiers/params_yaml.h"

#include <yaml-cpp/yaml.h>

namespace explorer_frontiers
{
bool loadParamsYaml(const std::string& path, FrontierParams& params, std::string& error)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    error = path + ": " + e.what();
    return false;
  }
  if (!root.IsMap())
  {
    error = path + ": not a YAML mapping";
    return false;
  }
  bool ok = true;
  params.load([&](const char* key, auto& field) {
    const YAML::Node n = root[key];
    if (!n || !ok)
      return;
    try
    {
      field = n.as<std::decay_t<decltype(field)>>();
    }
    catch (const YAML::Exception& e)
    {
      error = path + ": " + key + ": " + e.what();
      ok = false;
    }
  });
  return ok;
}

}  // namespace explorer_frontiers
