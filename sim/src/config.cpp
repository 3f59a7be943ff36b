#include "tmrrt/sim/config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "tmrrt/cli/yaml_keys.h"

namespace tmrrt::sim {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& why) {
  throw std::invalid_argument("sim config: parameter '" + name + "' " + why);
}

/// Reads the keys of one YAML map; every key must be consumed, else the unknown key is refused.
class Section {
 public:
  Section(const YAML::Node& node, std::string prefix) : node_(node), prefix_(std::move(prefix)) {
    if (node_ && !node_.IsNull() && !node_.IsMap())
      fail(prefix_.empty() ? "<root>" : prefix_, "must be a map");
  }
  std::string name(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }

  template <typename T>
  void get(const std::string& key, T& out) {
    known_.push_back(key);
    if (!node_ || node_.IsNull()) return;
    const YAML::Node v = node_[key];
    if (!v) return;
    try {
      out = v.as<T>();
    } catch (const YAML::Exception&) {
      fail(name(key), "has a value of the wrong type");
    }
  }
  YAML::Node child(const std::string& key) {
    known_.push_back(key);
    if (!node_ || node_.IsNull()) return YAML::Node();
    return node_[key];
  }
  void refuseUnknown() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const auto key = kv.first.as<std::string>();
      bool ok = false;
      for (const auto& k : known_) ok = ok || (k == key);
      if (!ok) fail(name(key), "is unknown");
    }
  }

 private:
  YAML::Node node_;
  std::string prefix_;
  std::vector<std::string> known_;
};

void positive(const std::string& n, double v) {
  if (!std::isfinite(v) || v <= 0.)
    fail(n, "must be finite and > 0 (got " + std::to_string(v) + ")");
}
void nonNegative(const std::string& n, double v) {
  if (!std::isfinite(v) || v < 0.)
    fail(n, "must be finite and >= 0 (got " + std::to_string(v) + ")");
}

}  // namespace

void SimConfig::validate() const {
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto& s = starts[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw))
      fail("starts[" + std::to_string(i) + "]", "must be finite");
  }
  positive("robot.radius", robot.radius);
  positive("robot.max_linear", robot.max_linear);
  positive("robot.max_angular", robot.max_angular);
  positive("robot.accel_linear", robot.accel_linear);
  positive("robot.accel_angular", robot.accel_angular);
  if (lidar.beams < 1 || lidar.beams > 100000) fail("lidar.beams", "must be in [1, 100000]");
  positive("lidar.range_max", lidar.range_max);
  nonNegative("lidar.range_min", lidar.range_min);
  if (lidar.range_min >= lidar.range_max) fail("lidar.range_min", "must be < lidar.range_max");
  positive("lidar.rate", lidar.rate);
  nonNegative("lidar.range_noise_std", lidar.range_noise_std);
  positive("mapping.resolution", mapping.resolution);
  positive("mapping.logodds_hit", mapping.logodds_hit);
  if (!(mapping.logodds_miss < 0.)) fail("mapping.logodds_miss", "must be < 0");
  if (!(mapping.logodds_min < mapping.free_threshold))
    fail("mapping.logodds_min", "must be < mapping.free_threshold");
  if (!(mapping.free_threshold < 0.)) fail("mapping.free_threshold", "must be < 0");
  if (!(mapping.occupied_threshold > 0.)) fail("mapping.occupied_threshold", "must be > 0");
  if (!(mapping.logodds_max > mapping.occupied_threshold))
    fail("mapping.logodds_max", "must be > mapping.occupied_threshold");
  positive("mapping.publish_rate", mapping.publish_rate);
  nonNegative("navigator.inflation_margin", navigator.inflation_margin);
  nonNegative("navigator.caution_radius", navigator.caution_radius);
  nonNegative("navigator.caution_cost", navigator.caution_cost);
  nonNegative("navigator.unknown_cost", navigator.unknown_cost);
  if (navigator.plan_downsample < 1 || navigator.plan_downsample > 8)
    fail("navigator.plan_downsample", "must be in [1, 8]");
  if (navigator.plan_downsample > 1 &&
      navigator.inflation_margin <
          mapping.resolution * (navigator.plan_downsample - 1) * std::sqrt(2.))
    fail("navigator.inflation_margin",
         "must be >= mapping.resolution * (plan_downsample - 1) * sqrt(2) "
         "so that the coarse planning grid stays collision-free");
  positive("navigator.planner_frequency", navigator.planner_frequency);
  nonNegative("navigator.planner_patience", navigator.planner_patience);
  if (navigator.recovery_behaviors < 0 || navigator.recovery_behaviors > 2)
    fail("navigator.recovery_behaviors", "must be in [0, 2]");
  positive("navigator.goal_tolerance", navigator.goal_tolerance);
  positive("navigator.progress_timeout", navigator.progress_timeout);
  positive("navigator.progress_distance", navigator.progress_distance);
  positive("navigator.lookahead", navigator.lookahead);
  positive("navigator.heading_gain", navigator.heading_gain);
  positive("navigator.rotate_in_place", navigator.rotate_in_place);
  nonNegative("navigator.yield_distance", navigator.yield_distance);
  nonNegative("navigator.yield_speed", navigator.yield_speed);
  nonNegative("navigator.yield_time", navigator.yield_time);
  nonNegative("navigator.plan_tolerance", navigator.plan_tolerance);
  nonNegative("localisation_noise.xy_std_per_m", localisation_noise.xy_std_per_m);
  nonNegative("localisation_noise.yaw_std_per_m", localisation_noise.yaw_std_per_m);
  nonNegative("localisation_noise.yaw_std_per_rad", localisation_noise.yaw_std_per_rad);
  positive("step", step);
  if (step > 0.5) fail("step", "must be <= 0.5 s");
  if (lidar.rate * step > 1.) fail("lidar.rate", "must be <= 1 / step");
  positive("metrics_rate", metrics_rate);
  positive("time_cap", time_cap);
  positive("observable_stride", observable_stride);
  nonNegative("observable_opening", observable_opening);
}

SimConfig parseConfig(const YAML::Node& node) {
  SimConfig c;
  Section root(node, "");
  const YAML::Node starts = root.child("starts");
  if (starts) {
    if (!starts.IsSequence()) fail("starts", "must be a list of [x, y, yaw]");
    c.starts.clear();
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const std::string n = "starts[" + std::to_string(i) + "]";
      std::vector<double> v;
      try {
        v = starts[i].as<std::vector<double>>();
      } catch (const YAML::Exception&) {
        fail(n, "must be [x, y, yaw]");
      }
      if (v.size() != 3) fail(n, "must be [x, y, yaw]");
      c.starts.push_back({v[0], v[1], v[2]});
    }
  }
  {
    Section s(root.child("robot"), "robot");
    s.get("radius", c.robot.radius);
    s.get("max_linear", c.robot.max_linear);
    s.get("max_angular", c.robot.max_angular);
    s.get("accel_linear", c.robot.accel_linear);
    s.get("accel_angular", c.robot.accel_angular);
    s.refuseUnknown();
  }
  {
    Section s(root.child("lidar"), "lidar");
    s.get("beams", c.lidar.beams);
    s.get("range_max", c.lidar.range_max);
    s.get("range_min", c.lidar.range_min);
    s.get("rate", c.lidar.rate);
    s.get("range_noise_std", c.lidar.range_noise_std);
    s.refuseUnknown();
  }
  {
    Section s(root.child("mapping"), "mapping");
    s.get("resolution", c.mapping.resolution);
    s.get("logodds_hit", c.mapping.logodds_hit);
    s.get("logodds_miss", c.mapping.logodds_miss);
    s.get("logodds_min", c.mapping.logodds_min);
    s.get("logodds_max", c.mapping.logodds_max);
    s.get("occupied_threshold", c.mapping.occupied_threshold);
    s.get("free_threshold", c.mapping.free_threshold);
    s.get("filter_robots", c.mapping.filter_robots);
    s.get("publish_rate", c.mapping.publish_rate);
    s.refuseUnknown();
  }
  {
    Section s(root.child("navigator"), "navigator");
    auto& n = c.navigator;
    s.get("inflation_margin", n.inflation_margin);
    s.get("caution_radius", n.caution_radius);
    s.get("caution_cost", n.caution_cost);
    s.get("unknown_cost", n.unknown_cost);
    s.get("plan_downsample", n.plan_downsample);
    s.get("planner_frequency", n.planner_frequency);
    s.get("planner_patience", n.planner_patience);
    s.get("recovery_behaviors", n.recovery_behaviors);
    s.get("goal_tolerance", n.goal_tolerance);
    s.get("progress_timeout", n.progress_timeout);
    s.get("progress_distance", n.progress_distance);
    s.get("lookahead", n.lookahead);
    s.get("heading_gain", n.heading_gain);
    s.get("rotate_in_place", n.rotate_in_place);
    s.get("yield_distance", n.yield_distance);
    s.get("yield_speed", n.yield_speed);
    s.get("yield_time", n.yield_time);
    s.get("slide_on_contact", n.slide_on_contact);
    s.get("plan_tolerance", n.plan_tolerance);
    s.refuseUnknown();
  }
  {
    Section s(root.child("localisation_noise"), "localisation_noise");
    auto& n = c.localisation_noise;
    s.get("enabled", n.enabled);
    s.get("xy_std_per_m", n.xy_std_per_m);
    s.get("yaw_std_per_m", n.yaw_std_per_m);
    s.get("yaw_std_per_rad", n.yaw_std_per_rad);
    s.refuseUnknown();
  }
  root.get("step", c.step);
  root.get("metrics_rate", c.metrics_rate);
  root.get("time_cap", c.time_cap);
  root.get("seed", c.seed);
  root.get("observable_stride", c.observable_stride);
  root.get("observable_robust_views", c.observable_robust_views);
  root.get("observable_opening", c.observable_opening);
  root.get("cache_dir", c.cache_dir);
  root.refuseUnknown();
  c.validate();
  return c;
}

SimConfig loadConfig(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::invalid_argument(
        "sim config " + path + ": " +
        (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    if (const auto twice = cli::findDuplicateKey(text.str()))
      throw std::invalid_argument("sim config " + path + ": parameter '" + twice->key + "' " +
                                  cli::describe(*twice));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("sim config " + path + ": cannot read: " + e.what());
  }
  try {
    return parseConfig(node);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace tmrrt::sim
