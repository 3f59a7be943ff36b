// The parameter names of rrt_exploration's and the TM-RRT code's assigner, accepted by the
// Assigner nodelet as aliases of the project's keys, so a launch file written for them keeps
// working: each alias is renamed to its key before the parameters are read, with one log line.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace tmrrt::plugins {

/// \brief One alias: the anchors' name and the project key it becomes, by strategy (the anchors'
/// assigners share the names; the project keeps them in tmrrt.* and rrt.*).
struct AnchorAlias {
  const char* alias;
  const char* tmrrt_key;  ///< with strategy tmrrt (and any other but rrt); "" = no key
  const char* rrt_key;    ///< with strategy rrt
  const char* note;       ///< what the value means here
};

/// Every alias (doc/ros.md, "Coming from rrt_exploration / TM-RRT", lists the same table).
const std::vector<AnchorAlias>& anchorAliases();

/// Renames the aliases in `params` (a node's private namespace as YAML, ns its ROS name) into the
/// project's keys for the strategy `params` names (default tmrrt). `n_robots` (with `namespace`,
/// default "robot_") becomes robot_namelist; `map_topic` is dropped (the Assigner merges the
/// robots' maps itself). A key given both ways keeps the project's value. Returns one log line per
/// alias found, naming the project key.
std::vector<std::string> applyAnchorAliases(YAML::Node& params, const std::string& ns);

}  // namespace tmrrt::plugins
