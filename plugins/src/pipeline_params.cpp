#include "tmrrt/plugins/pipeline_params.h"

#include <algorithm>
#include <sstream>

#include "tmrrt/assigner/strategy_registry.h"
#include "tmrrt/plugins/param_reader.h"

namespace tmrrt::plugins {

namespace {

bool isUnknownKeyError(const assigner::ParamError& e) {
  const std::string what = e.what();
  return what.find("unknown parameter") != std::string::npos ||
         what.find("unknown key") != std::string::npos;
}

/// The message of an assigner::ParamError without its "parameter 'key': " prefix.
std::string bareMessage(const assigner::ParamError& e) {
  std::string what = e.what();
  const std::string prefix = "parameter '" + e.key() + "': ";
  if (what.compare(0, prefix.size(), prefix) == 0) what = what.substr(prefix.size());
  return what;
}

/// Remove the dotted key from the YAML map; false when it is not there.
bool removeKey(YAML::Node root, const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  if (parts.empty()) return false;
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node.IsMap() || !node[parts[i]]) return false;
    node.reset(node[parts[i]]);  // re-point; `node = ...` would overwrite the parent's content
  }
  if (!node.IsMap() || !node[parts.back()]) return false;
  return node.remove(parts.back());
}

}  // namespace

std::string rosParamName(const std::string& ns, const std::string& dotted_key) {
  std::string key = dotted_key;
  std::replace(key.begin(), key.end(), '.', '/');
  if (key.empty()) return ns;
  if (ns.empty() || ns.back() == '/') return ns + key;
  return ns + "/" + key;
}

RosPipelineConfig readPipelineConfig(YAML::Node params, const std::string& ns) {
  RosPipelineConfig out;
  YAML::Node root = params.IsMap() ? YAML::Clone(params) : YAML::Node(YAML::NodeType::Map);
  if (!params.IsMap() && !params.IsNull() && params.IsDefined())
    throw ParamError(ns, "must be a namespace of parameters");

  // The strategy may be a plugin of another package: validated by the plugin loader instead.
  if (root["strategy"]) {
    const YAML::Node s = root["strategy"];
    if (!s.IsScalar() || s.Scalar().empty())
      throw ParamError(rosParamName(ns, "strategy"), "must be a non-empty string");
    out.strategy = s.Scalar();
    root.remove("strategy");
  }

  // The nodes run on the wall clock: pose estimation on a worker thread unless told otherwise (an
  // attempt of seconds would stall the merge and the decision cycle). Not where `merge` or
  // `merge/estimation` is no namespace: the loader refuses that by name.
  const YAML::Node merge = root["merge"];
  if (!merge || merge.IsMap()) {
    const YAML::Node estimation = merge ? merge["estimation"] : YAML::Node();
    if (!estimation || (estimation.IsMap() && !estimation["background"]))
      root["merge"]["estimation"]["background"] = true;
  }

  // Unknown keys: warn-and-drop, one at a time (the loader names the first it finds).
  for (int attempt = 0; attempt < 10000; ++attempt) {
    std::ostringstream text;
    text << root;
    try {
      out.config = assigner::pipelineConfigFromYamlString(root.size() == 0 ? "" : text.str());
      break;
    } catch (const assigner::ParamError& e) {
      if (isUnknownKeyError(e) && !e.key().empty() && removeKey(root, e.key())) {
        out.unknown.push_back(rosParamName(ns, e.key()));
        continue;
      }
      throw ParamError(rosParamName(ns, e.key()), bareMessage(e));
    }
  }
  // Registry names are kept in the config (ExplorationParams::validate() knows only those); a
  // third-party plugin leaves the default there, and the nodelet hands the object over.
  const auto& names = assigner::strategyNames();
  if (std::find(names.begin(), names.end(), out.strategy) != names.end())
    out.config.exploration.strategy = out.strategy;
  return out;
}

}  // namespace tmrrt::plugins
