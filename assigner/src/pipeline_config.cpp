#include "tmrrt/assigner/pipeline_config.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace tmrrt::assigner {
namespace {

using Reader = std::function<void(const YAML::Node&)>;

/// Strict reader of one YAML section: every key must be known; values are converted with the key
/// named in every error.
class Section {
 public:
  Section(std::string prefix, std::string file)
      : prefix_(std::move(prefix)), file_(std::move(file)) {}

  void number(const std::string& key, double& target) {
    readers_[key] = [this, key, &target](const YAML::Node& n) {
      try {
        target = n.as<double>();
      } catch (const YAML::Exception&) {
        throw ParamError(full(key), "must be a number", file_);
      }
      if (!std::isfinite(target)) throw ParamError(full(key), "must be finite", file_);
    };
  }
  void integer(const std::string& key, int& target) {
    readers_[key] = [this, key, &target](const YAML::Node& n) {
      try {
        target = n.as<int>();
      } catch (const YAML::Exception&) {
        throw ParamError(full(key), "must be an integer", file_);
      }
    };
  }
  void flag(const std::string& key, bool& target) {
    readers_[key] = [this, key, &target](const YAML::Node& n) {
      try {
        target = n.as<bool>();
      } catch (const YAML::Exception&) {
        throw ParamError(full(key), "must be true or false", file_);
      }
    };
  }
  template <typename E>
  void choice(const std::string& key, E& target, std::map<std::string, E> options) {
    readers_[key] = [this, key, &target, options](const YAML::Node& n) {
      std::string s;
      try {
        s = n.as<std::string>();
      } catch (const YAML::Exception&) {
        throw ParamError(full(key), "must be a string", file_);
      }
      const auto it = options.find(s);
      if (it == options.end()) {
        std::string names;
        for (const auto& [name, value] : options) names += (names.empty() ? "" : " | ") + name;
        throw ParamError(full(key), "'" + s + "' is not one of " + names, file_);
      }
      target = it->second;
    };
  }
  void section(const std::string& key, Section& sub) {
    readers_[key] = [&sub](const YAML::Node& n) { sub.read(n); };
  }

  void read(const YAML::Node& node) const {
    if (!node.IsMap()) throw ParamError(prefix_, "must be a mapping of keys", file_);
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      const auto it = readers_.find(key);
      if (it == readers_.end()) throw ParamError(full(key), "unknown parameter", file_);
      it->second(kv.second);
    }
  }

  std::string full(const std::string& key) const { return prefix_ + "." + key; }

 private:
  std::string prefix_;
  std::string file_;
  std::map<std::string, Reader> readers_;
};

/// Run a struct's validate() and turn its std::invalid_argument into a ParamError.
template <typename T>
void validateAs(const T& params, const std::string& prefix, const std::string& file) {
  try {
    params.validate();
  } catch (const ParamError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw ParamError(prefix, e.what(), file);
  }
}

void readMerge(const YAML::Node& node, octomap_merge::MergeParams& m, const std::string& file) {
  using octomap_merge::FeatureType;
  using octomap_merge::FusionMode;
  Section merge("merge", file);
  Section cleanup("merge.cleanup", file);
  Section estimation("merge.estimation", file);
  merge.number("resolution", m.resolution);
  merge.number("grow_step_m", m.grow_step_m);
  merge.choice<FusionMode>("fusion", m.fusion,
                           {{"max", FusionMode::Max}, {"logodds", FusionMode::LogOdds}});
  merge.section("cleanup", cleanup);
  merge.section("estimation", estimation);
  cleanup.flag("enabled", m.cleanup.enabled);
  cleanup.integer("iterations", m.cleanup.iterations);
  cleanup.integer("kernel_size", m.cleanup.kernel_size);
  estimation.choice<FeatureType>("feature", m.estimation.feature,
                                 {{"orb", FeatureType::Orb}, {"akaze", FeatureType::Akaze}});
  estimation.number("min_confidence", m.estimation.min_confidence);
  estimation.integer("min_inliers", m.estimation.min_inliers);
  estimation.number("min_inlier_ratio", m.estimation.min_inlier_ratio);
  estimation.number("period_s", m.estimation.period_s);
  estimation.number("regrow_fraction", m.estimation.regrow_fraction);
  estimation.flag("background", m.estimation.background);
  merge.read(node);
  validateAs(m, "merge", file);
}

void readPipeline(const YAML::Node& node, PipelineParams& p, const std::string& file) {
  Section s("pipeline", file);
  s.number("merge_rate", p.merge_rate);
  s.number("global_iterations_per_s", p.global_iterations_per_s);
  s.number("local_iterations_per_s", p.local_iterations_per_s);
  s.choice<PoseMode>("poses", p.poses,
                     {{"known", PoseMode::Known}, {"estimate", PoseMode::Estimate}});
  s.number("robot_timeout", p.robot_timeout);
  s.number("invalid_ttl", p.invalid_ttl);
  s.integer("invalid_retries", p.invalid_retries);
  s.integer("livelock_strikes", p.livelock_strikes);
  s.number("livelock_min_progress", p.livelock_min_progress);
  s.number("livelock_approach_timeout", p.livelock_approach_timeout);
  s.number("frontier_sweep_period", p.frontier_sweep_period);
  s.flag("relocalisation_check", p.relocalisation_check);
  s.number("relocalisation_window", p.relocalisation_window);
  s.integer("relocalisation_contradictions", p.relocalisation_contradictions);
  s.number("relocalisation_wall_margin", p.relocalisation_wall_margin);
  s.number("relocalisation_max_yaw", p.relocalisation_max_yaw);
  s.number("relocalisation_max_shift", p.relocalisation_max_shift);
  s.number("relocalisation_min_explained", p.relocalisation_min_explained);
  s.number("relocalisation_min_near", p.relocalisation_min_near);
  s.number("relocalisation_min_explained_far", p.relocalisation_min_explained_far);
  s.number("relocalisation_rollback", p.relocalisation_rollback);
  s.number("relocalisation_recover_time", p.relocalisation_recover_time);
  s.flag("solo_exploration", p.solo.enabled);
  s.integer("solo_min_frontier_cells", p.solo.min_frontier_cells);
  s.number("solo_goal_timeout", p.solo.goal_timeout);
  s.number("solo_blacklist_radius", p.solo.blacklist_radius);
  s.number("solo_min_goal_distance", p.solo.min_goal_distance);
  s.read(node);
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(e.key(), e.what(), file);
  }
}

}  // namespace

void PipelineParams::validate() const {
  auto positive = [](const char* key, double v) {
    if (!(v > 0.) || !std::isfinite(v)) throw ParamError(key, "must be finite and > 0");
  };
  positive("pipeline.merge_rate", merge_rate);
  positive("pipeline.robot_timeout", robot_timeout);
  if (!(invalid_ttl >= 0.) || !std::isfinite(invalid_ttl))
    throw ParamError("pipeline.invalid_ttl", "must be finite and >= 0 (0 = never forget)");
  if (invalid_retries < 0 || invalid_retries > 30)
    throw ParamError("pipeline.invalid_retries", "must be in [0, 30]");
  if (livelock_strikes < 0 || livelock_strikes > 1000)
    throw ParamError("pipeline.livelock_strikes", "must be in [0, 1000] (0 = off)");
  if (!(livelock_min_progress >= 0. && livelock_min_progress <= 1.))
    throw ParamError("pipeline.livelock_min_progress", "must be in [0, 1]");
  if (!(livelock_approach_timeout >= 0.) || !std::isfinite(livelock_approach_timeout))
    throw ParamError("pipeline.livelock_approach_timeout", "must be finite and >= 0 (0 = off)");
  if (!(frontier_sweep_period >= 0.) || !std::isfinite(frontier_sweep_period))
    throw ParamError("pipeline.frontier_sweep_period", "must be finite and >= 0 (0 = off)");
  auto within = [](const char* key, double v, double lo, double hi, const char* range) {
    if (!(v >= lo && v <= hi) || !std::isfinite(v))
      throw ParamError(key, std::string("must be finite and in ") + range);
  };
  auto atLeast0 = [](const char* key, double v) {
    if (!(v >= 0.) || !std::isfinite(v)) throw ParamError(key, "must be finite and >= 0 [s]");
  };
  atLeast0("pipeline.relocalisation_window", relocalisation_window);
  if (relocalisation_contradictions < 1)
    throw ParamError("pipeline.relocalisation_contradictions", "must be >= 1 [cells]");
  within("pipeline.relocalisation_wall_margin", relocalisation_wall_margin, 0., 1., "[0, 1] m");
  within("pipeline.relocalisation_max_yaw", relocalisation_max_yaw, 0., 1., "[0, 1] rad");
  within("pipeline.relocalisation_max_shift", relocalisation_max_shift, 0., 2., "[0, 2] m");
  within("pipeline.relocalisation_min_explained", relocalisation_min_explained, 0., 1., "[0, 1]");
  within("pipeline.relocalisation_min_near", relocalisation_min_near, 0., 1., "[0, 1]");
  within("pipeline.relocalisation_min_explained_far", relocalisation_min_explained_far, 0., 1.,
         "[0, 1]");
  atLeast0("pipeline.relocalisation_rollback", relocalisation_rollback);
  atLeast0("pipeline.relocalisation_recover_time", relocalisation_recover_time);
  if (solo.min_frontier_cells < 1)
    throw ParamError("pipeline.solo_min_frontier_cells", "must be >= 1 [cells]");
  if (!(solo.goal_timeout > 0.) || !std::isfinite(solo.goal_timeout))
    throw ParamError("pipeline.solo_goal_timeout", "must be finite and > 0 [s]");
  within("pipeline.solo_blacklist_radius", solo.blacklist_radius, 0., 5., "[0, 5] m");
  within("pipeline.solo_min_goal_distance", solo.min_goal_distance, 0., 5., "[0, 5] m");
  if (!(global_iterations_per_s >= 0.) || !std::isfinite(global_iterations_per_s))
    throw ParamError("pipeline.global_iterations_per_s", "must be finite and >= 0");
  if (!(local_iterations_per_s >= 0.) || !std::isfinite(local_iterations_per_s))
    throw ParamError("pipeline.local_iterations_per_s", "must be finite and >= 0");
}

PipelineConfig pipelineConfigFromYamlString(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParamError("", std::string("not valid YAML: ") + e.what(), file);
  }
  checkUniqueKeys(yaml, file);
  PipelineConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw ParamError("", "the configuration must be a YAML mapping", file);

  YAML::Node rest(YAML::NodeType::Map);
  for (const auto& kv : root) {
    if (!kv.first.IsScalar())  // e.g. "[a]: 1" or "? {a: 1}": a key that is no name
      throw ParamError("",
                       "line " + std::to_string(kv.first.Mark().line + 1) +
                           ": a key must be a name, not a sequence or a mapping",
                       file);
    const std::string key = kv.first.Scalar();
    if (key == "merge")
      readMerge(kv.second, config.merge, file);
    else if (key == "pipeline")
      readPipeline(kv.second, config.pipeline, file);
    else
      rest[key] = kv.second;
  }
  std::ostringstream text;
  text << rest;
  config.exploration = paramsFromYamlString(rest.size() == 0 ? std::string() : text.str(), file);
  return config;
}

PipelineConfig loadPipelineConfig(const std::string& path) {
  return pipelineConfigFromYamlString(readConfigFile(path), path);
}

std::string applyOverride(const std::string& yaml, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw ParamError(assignment, "an override must look like key=value (e.g. tmrrt.rp_dist=13)");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  YAML::Node root;
  try {
    root = yaml.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParamError("", std::string("not valid YAML: ") + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // Walk (and create) the nested mappings of the dotted key.
  std::vector<std::string> parts;
  std::stringstream ks(key);
  for (std::string part; std::getline(ks, part, '.');) {
    if (part.empty()) throw ParamError(key, "empty component in the dotted key");
    parts.push_back(part);
  }
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = chain.back()[parts[i]];
    }
    if (!child.IsMap()) throw ParamError(key, "'" + parts[i] + "' is not a section");
    chain.push_back(child);
  }
  try {
    chain.back()[parts.back()] = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ParamError(key, "the value '" + value + "' is not valid YAML: " + e.what());
  }
  std::ostringstream out;
  out << root;
  return out.str();
}

}  // namespace tmrrt::assigner
