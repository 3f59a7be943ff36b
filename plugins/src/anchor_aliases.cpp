#include "tmrrt/plugins/anchor_aliases.h"

#include <sstream>

#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"

namespace tmrrt::plugins {

namespace {

/// The node at dotted `key` below `root` (created on the way).
YAML::Node at(YAML::Node root, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return root[key];
  YAML::Node section = root[key.substr(0, dot)];
  if (!section.IsDefined() || section.IsNull()) {
    root[key.substr(0, dot)] = YAML::Node(YAML::NodeType::Map);
    section = root[key.substr(0, dot)];
  }
  if (!section.IsMap())
    throw ParamError(key.substr(0, dot), "must be a namespace (it holds " + key + ")");
  return section[key.substr(dot + 1)];
}

bool given(const YAML::Node& n) {
  return n.IsDefined() && !n.IsNull();
}

}  // namespace

const std::vector<AnchorAlias>& anchorAliases() {
  static const std::vector<AnchorAlias> table = {
      {"time_per_meter", "tmrrt.t_pm", "tmrrt.t_pm", "adaptive goal duration [s/m]"},
      {"rp_metric_distance", "tmrrt.rp_dist", "tmrrt.rp_dist", "repulsion distance [m]"},
      {"info_multiplier", "tmrrt.lambda", "rrt.info_multiplier", "weight of the information gain"},
      {"hysteresis_gain", "tmrrt.h_gain", "rrt.hysteresis_gain", "hysteresis gain"},
      {"hysteresis_radius", "tmrrt.h_rad", "rrt.hysteresis_radius", "hysteresis radius [m]"},
      {"delay_after_assignement", "rrt.delay_after_assignment", "rrt.delay_after_assignment",
       "pause after an assignment [s]"},
      {"delay_after_assignment", "rrt.delay_after_assignment", "rrt.delay_after_assignment",
       "pause after an assignment [s]"},
      {"rate", "cycle_rate", "cycle_rate", "decision cycles per second [Hz]"},
      {"global_frame", "world_frame", "world_frame", "frame of the merged map and the goals"},
      {"n_robots", "robot_namelist", "robot_namelist", "robots <namespace>1 .. <namespace>N"},
      {"namespace", "robot_namelist", "robot_namelist", "prefix of the robot names (n_robots)"},
      {"map_topic", "", "", "not needed: the Assigner merges the robots' maps itself"},
  };
  return table;
}

std::vector<std::string> applyAnchorAliases(YAML::Node& params, const std::string& ns) {
  std::vector<std::string> log;
  if (!params.IsMap()) return log;
  std::string strategy = "tmrrt";
  if (given(params["strategy"]) && params["strategy"].IsScalar())
    strategy = params["strategy"].Scalar();
  const auto name = [&](const std::string& key) { return rosParamName(ns, key); };

  // n_robots and namespace together make the robot list.
  const YAML::Node n = params["n_robots"], prefix_node = params["namespace"];
  if (given(n) || given(prefix_node)) {
    std::string prefix = given(prefix_node) ? prefix_node.as<std::string>() : "robot_";
    while (!prefix.empty() && prefix[0] == '/') prefix.erase(0, 1);
    if (given(params["robot_namelist"])) {
      log.push_back("'" + name(given(n) ? "n_robots" : "namespace") + "' ignored: '" +
                    name("robot_namelist") + "' is given");
    } else if (given(n)) {
      int count = 0;
      try {
        count = n.as<int>();
      } catch (const YAML::Exception&) {
        throw ParamError(name("n_robots"), "must be an integer in [1, 100]");
      }
      if (count < 1 || count > 100)
        throw ParamError(name("n_robots"), "must be an integer in [1, 100]");
      YAML::Node list(YAML::NodeType::Sequence);
      std::ostringstream names;
      for (int i = 1; i <= count; ++i) {
        list.push_back(prefix + std::to_string(i));
        names << (i > 1 ? "," : "") << prefix << i;
      }
      params["robot_namelist"] = list;
      log.push_back("'" + name("n_robots") + "' = " + std::to_string(count) + " read as '" +
                    name("robot_namelist") + "' = " + names.str());
    } else {
      log.push_back("'" + name("namespace") + "' ignored without n_robots");
    }
    params.remove("n_robots");
    params.remove("namespace");
  }

  for (const AnchorAlias& a : anchorAliases()) {
    const std::string alias = a.alias;
    if (alias == "n_robots" || alias == "namespace" || !given(params[alias])) continue;
    const std::string key = strategy == "rrt" ? a.rrt_key : a.tmrrt_key;
    if (key.empty()) {
      log.push_back("'" + name(alias) + "' accepted and not used (" + a.note + ")");
    } else {
      YAML::Node target = at(params, key);
      if (given(target)) {
        log.push_back("'" + name(alias) + "' ignored: '" + name(key) + "' is given");
      } else {
        target = YAML::Clone(params[alias]);
        log.push_back("'" + name(alias) + "' read as '" + name(key) + "' (" + a.note + ")");
      }
    }
    params.remove(alias);
  }
  return log;
}

}  // namespace tmrrt::plugins
