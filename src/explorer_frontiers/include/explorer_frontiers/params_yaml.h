// Reading FrontierParams from YAML files (config/frontiers.yaml, robot profiles). No ROS here.
#pragma once

#include <string>

#include "explorer_frontiers/frontier_params.h"

namespace explorer_frontiers
{
/**
 * Overwrites the fields of `params` that the YAML file sets (through FrontierParams::load, the
 * same key list the nodelet reads); unknown keys are ignored (robot profiles hold other keys).
 * @return false with `error` ("<file>: <key>: <what>") when the file cannot be read or a value
 *         has the wrong type.
 */
bool loadParamsYaml(const std::string& path, FrontierParams& params, std::string& error);

}  // namespace explorer_frontiers
