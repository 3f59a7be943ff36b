// The exploration pipeline's configuration read from a node's private namespace: the same keys,
// defaults and validation as the YAML configs of tmrrt_explore (config/*.yaml), because the
// namespace is converted to YAML and handed to assigner::pipelineConfigFromYamlString.
//
// Differences to a config file, asked for by the ROS interface:
//  - a key the loader does not know is warned about (by its ROS name) and dropped, not refused;
//  - `strategy` may name any pluginlib strategy ("tmrrt", "rrt", ... or "other_pkg/name"), so it
//    is taken out before validation and returned separately;
//  - merge.estimation.background defaults to true (wall-clock nodes: an estimation attempt of
//    seconds must not stall the merge and the decision cycle; the simulator keeps false).
// Every other problem (wrong type, out of range) is refused with the parameter's ROS name.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tmrrt/assigner/pipeline_config.h"

namespace tmrrt::plugins {

/// \brief A pipeline configuration read from rosparam, with what was dropped on the way.
struct RosPipelineConfig {
  assigner::PipelineConfig config;
  std::string strategy{"tmrrt"};     ///< as given (registry name or pluginlib lookup name)
  std::vector<std::string> unknown;  ///< ROS names of the dropped unknown parameters
};

/// The ROS parameter name of a dotted config key below namespace `ns`:
/// ("/explore", "tmrrt.rp_dist") -> "/explore/tmrrt/rp_dist".
std::string rosParamName(const std::string& ns, const std::string& dotted_key);

/// Reads `params` (the namespace as YAML, minus the ROS-only keys) as a PipelineConfig. Unknown
/// keys are dropped and listed (not logged here); any other error throws plugins::ParamError
/// naming the ROS parameter, e.g. "parameter '/explore/tmrrt/rp_dist' value -1 out of range ...".
RosPipelineConfig readPipelineConfig(YAML::Node params, const std::string& ns);

}  // namespace tmrrt::plugins
