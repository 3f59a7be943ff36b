#include "tmrrt/assigner/params.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tmrrt/assigner/strategy_registry.h"
#include "tmrrt/cli/yaml_keys.h"

namespace tmrrt::assigner {

namespace {

std::string describe(const std::string& key, const std::string& message, const std::string& file) {
  std::string s = file.empty() ? "" : file + ": ";
  s += key.empty() ? message : "parameter '" + key + "': " + message;
  return s;
}

/// One parameter: its dotted key, how to read it from a YAML scalar and how to print it.
struct Field {
  std::string key;
  std::function<void(const YAML::Node&)> read;
  std::function<std::string()> print;
};

std::string printDouble(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(17);
  os << v;
  return os.str();
}

class FieldTable {
 public:
  explicit FieldTable(const std::string& file) : file_(file) {}

  void number(const std::string& key, double& target) {
    fields_.push_back({key,
                       [this, key, &target](const YAML::Node& n) { target = asDouble(key, n); },
                       [&target] { return printDouble(target); }});
  }
  void flag(const std::string& key, bool& target) {
    fields_.push_back({key,
                       [this, key, &target](const YAML::Node& n) {
                         bool v = false;
                         if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
                           throw ParamError(key, "expected true or false", file_);
                         target = v;
                       },
                       [&target] { return std::string(target ? "true" : "false"); }});
  }
  void optionalNumber(const std::string& key, std::optional<double>& target) {
    fields_.push_back({key,
                       [this, key, &target](const YAML::Node& n) {
                         if (n.IsNull()) {
                           target.reset();
                         } else {
                           target = asDouble(key, n);
                         }
                       },
                       [&target] { return target ? printDouble(*target) : std::string("~"); }});
  }
  void text(const std::string& key, std::string& target) {
    fields_.push_back({key,
                       [this, key, &target](const YAML::Node& n) { target = asString(key, n); },
                       [&target] { return target; }});
  }
  template <typename E>
  void choice(const std::string& key, E& target,
              const std::vector<std::pair<std::string, E>>& opts) {
    fields_.push_back({key,
                       [this, key, &target, opts](const YAML::Node& n) {
                         const std::string s = asString(key, n);
                         std::string names;
                         for (const auto& [name, value] : opts) {
                           if (name == s) {
                             target = value;
                             return;
                           }
                           names += (names.empty() ? "" : " | ") + name;
                         }
                         throw ParamError(key, "'" + s + "' is not one of " + names, file_);
                       },
                       [&target, opts] {
                         for (const auto& [name, value] : opts) {
                           if (value == target) return name;
                         }
                         return std::string("?");
                       }});
  }

  const Field* find(const std::string& key) const {
    for (const auto& f : fields_) {
      if (f.key == key) return &f;
    }
    return nullptr;
  }
  const std::vector<Field>& fields() const { return fields_; }

 private:
  double asDouble(const std::string& key, const YAML::Node& n) const {
    if (!n.IsScalar()) throw ParamError(key, "expected a number", file_);
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw ParamError(key, "expected a number, got '" + n.Scalar() + "'", file_);
    }
  }
  std::string asString(const std::string& key, const YAML::Node& n) const {
    if (!n.IsScalar()) throw ParamError(key, "expected a string", file_);
    return n.Scalar();
  }

  std::string file_;
  std::vector<Field> fields_;
};

/// The table of every parameter, bound to `p`. Sections are the part of the key before the dot.
FieldTable makeTable(ExplorationParams& p, const std::string& file) {
  FieldTable t(file);
  t.text("strategy", p.strategy);
  t.number("cycle_rate", p.cycle_rate);
  t.number("info_radius", p.info_radius);
  t.choice<CostMode>("cost_mode", p.cost_mode,
                     {{"euclidean", CostMode::Euclidean}, {"path", CostMode::Path}});
  t.number("invalid_distance", p.invalid_distance);
  t.number("settle_time", p.settle_time);

  t.number("tmrrt.lambda", p.tmrrt.lambda);
  t.number("tmrrt.rp_dist", p.tmrrt.rp_dist);
  t.number("tmrrt.h_rad", p.tmrrt.h_rad);
  t.number("tmrrt.h_gain", p.tmrrt.h_gain);
  t.number("tmrrt.t_pm", p.tmrrt.t_pm);
  t.number("tmrrt.z", p.tmrrt.z);
  t.optionalNumber("tmrrt.duration_min_distance", p.tmrrt.duration_min_distance);
  t.number("tmrrt.own_history_radius", p.tmrrt.own_history_radius);
  t.number("tmrrt.other_history_radius", p.tmrrt.other_history_radius);
  t.number("tmrrt.interrupt_near_factor", p.tmrrt.interrupt_near_factor);
  t.number("tmrrt.interrupt_far_factor", p.tmrrt.interrupt_far_factor);
  t.number("tmrrt.non_interrupt_time", p.tmrrt.non_interrupt_time);
  t.choice<Interruption>("tmrrt.interruption", p.tmrrt.interruption,
                         {{"paper", Interruption::Paper}, {"code", Interruption::Code}});
  t.choice<TmrrtMemory>("tmrrt.memory", p.tmrrt.memory,
                        {{"paper", TmrrtMemory::Paper}, {"fallback", TmrrtMemory::Fallback}});

  t.number("rrt.info_multiplier", p.rrt.info_multiplier);
  t.number("rrt.hysteresis_radius", p.rrt.hysteresis_radius);
  t.number("rrt.hysteresis_gain", p.rrt.hysteresis_gain);
  t.number("rrt.delay_after_assignment", p.rrt.delay_after_assignment);

  t.number("greedy.potential_scale", p.greedy.potential_scale);
  t.number("greedy.gain_scale", p.greedy.gain_scale);
  t.number("greedy.min_frontier_size", p.greedy.min_frontier_size);
  t.number("greedy.progress_timeout", p.greedy.progress_timeout);
  t.number("greedy.planner_frequency", p.greedy.planner_frequency);

  t.number("utility.beta", p.utility.beta);
  t.number("utility.max_range", p.utility.max_range);
  t.choice<UtilityInit>("utility.initial_utility", p.utility.initial_utility,
                        {{"one", UtilityInit::One}, {"info_gain", UtilityInit::InfoGain}});
  t.choice<UtilityDiscount>(
      "utility.discount", p.utility.discount,
      {{"subtract", UtilityDiscount::Subtract}, {"multiply", UtilityDiscount::Multiply}});

  t.number("coordinated.replan_period", p.coordinated.replan_period);
  t.number("coordinated.gain_weight", p.coordinated.gain_weight);
  t.number("coordinated.switch_margin", p.coordinated.switch_margin);
  t.number("coordinated.sensor_range", p.coordinated.sensor_range);
  t.number("coordinated.segment_length", p.coordinated.segment_length);
  t.number("coordinated.progress_timeout", p.coordinated.progress_timeout);
  t.number("coordinated.min_frontier_size", p.coordinated.min_frontier_size);
  t.number("coordinated.min_gain", p.coordinated.min_gain);
  t.choice<CostMode>("coordinated.cost", p.coordinated.cost,
                     {{"path", CostMode::Path}, {"euclidean", CostMode::Euclidean}});
  t.choice<CoordinatedGain>(
      "coordinated.gain", p.coordinated.gain,
      {{"visible", CoordinatedGain::Visible}, {"disc", CoordinatedGain::Disc}});
  t.choice<CoordinatedAssignment>("coordinated.assignment", p.coordinated.assignment,
                                  {{"joint", CoordinatedAssignment::Joint},
                                   {"independent", CoordinatedAssignment::Independent},
                                   {"minpos", CoordinatedAssignment::MinPos}});
  t.choice<CoordinatedFrontiers>("coordinated.frontiers", p.coordinated.frontiers,
                                 {{"exhaustive", CoordinatedFrontiers::Exhaustive},
                                  {"detected", CoordinatedFrontiers::Detected}});

  t.number("filter.bandwidth", p.filter.bandwidth);
  t.choice<MeanShiftKernel>(
      "filter.kernel", p.filter.kernel,
      {{"flat", MeanShiftKernel::Flat}, {"gaussian", MeanShiftKernel::Gaussian}});
  t.number("filter.gain_radius", p.filter.gain_radius);
  t.number("filter.min_info_gain", p.filter.min_info_gain);
  t.number("filter.inflation_radius", p.filter.inflation_radius);
  t.number("filter.window_radius", p.filter.window_radius);

  t.number("detector.global_eta", p.detector.global_eta);
  t.number("detector.local_eta", p.detector.local_eta);
  return t;
}

bool isSection(const FieldTable& t, const std::string& name) {
  for (const auto& f : t.fields()) {
    if (f.key.rfind(name + ".", 0) == 0) return true;
  }
  return false;
}

/// Range check; every number must be finite.
void check(const std::string& file, const std::string& key, double v, double lo, double hi,
           bool lo_open, bool hi_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (ok) return;
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "value " << v << " out of range " << (lo_open ? "(" : "[") << lo << ", ";
  if (std::isinf(hi)) {
    os << "inf)";
  } else {
    os << hi << (hi_open ? ")" : "]");
  }
  throw ParamError(key, os.str(), file);
}
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ParamError::ParamError(const std::string& key, const std::string& message, const std::string& file)
    : std::invalid_argument(describe(key, message, file)),
      key_(key),
      file_(file),
      message_(message) {}

void checkUniqueKeys(const std::string& yaml, const std::string& file) {
  std::optional<cli::DuplicateKey> twice;
  try {
    twice = cli::findDuplicateKey(yaml);
  } catch (const std::invalid_argument& e) {
    throw ParamError("", e.what(), file);
  }
  if (twice) throw ParamError(twice->key, cli::describe(*twice), file);
}

std::string readConfigFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ParamError(
        "", std::filesystem::exists(path, ec) ? "not a regular file" : "no such configuration file",
        path);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw ParamError("", "cannot read the configuration file", path);
  return ss.str();
}

static void validateParams(const ExplorationParams& p, const std::string& file) {
  auto positive = [&](const std::string& key, double v) {
    check(file, key, v, 0., kInf, true, true);
  };
  auto nonNegative = [&](const std::string& key, double v) {
    check(file, key, v, 0., kInf, false, true);
  };
  bool known = false;
  for (const auto& n : strategyNames()) known = known || n == p.strategy;
  if (!known) {
    std::string names;
    for (const auto& n : strategyNames()) names += (names.empty() ? "" : " | ") + n;
    throw ParamError("strategy", "'" + p.strategy + "' is not one of " + names, file);
  }
  check(file, "cycle_rate", p.cycle_rate, 0., 1000., true, false);
  positive("info_radius", p.info_radius);
  nonNegative("invalid_distance", p.invalid_distance);
  nonNegative("settle_time", p.settle_time);

  positive("tmrrt.lambda", p.tmrrt.lambda);
  positive("tmrrt.rp_dist", p.tmrrt.rp_dist);
  nonNegative("tmrrt.h_rad", p.tmrrt.h_rad);
  // Eq. 2 asks h_gain > 1; 1 is accepted as "no hysteresis" (ablation).
  check(file, "tmrrt.h_gain", p.tmrrt.h_gain, 1., kInf, false, true);
  positive("tmrrt.t_pm", p.tmrrt.t_pm);
  positive("tmrrt.z", p.tmrrt.z);
  if (p.tmrrt.duration_min_distance) {
    check(file, "tmrrt.duration_min_distance", *p.tmrrt.duration_min_distance, 0., p.tmrrt.z, false,
          false);
  } else if (p.tmrrt.h_rad > p.tmrrt.z) {
    throw ParamError("tmrrt.z", "must be >= tmrrt.h_rad (the lower bound of Eq. 4's middle branch)",
                     file);
  }
  nonNegative("tmrrt.own_history_radius", p.tmrrt.own_history_radius);
  nonNegative("tmrrt.other_history_radius", p.tmrrt.other_history_radius);
  positive("tmrrt.interrupt_near_factor", p.tmrrt.interrupt_near_factor);
  positive("tmrrt.interrupt_far_factor", p.tmrrt.interrupt_far_factor);
  nonNegative("tmrrt.non_interrupt_time", p.tmrrt.non_interrupt_time);

  positive("rrt.info_multiplier", p.rrt.info_multiplier);
  nonNegative("rrt.hysteresis_radius", p.rrt.hysteresis_radius);
  check(file, "rrt.hysteresis_gain", p.rrt.hysteresis_gain, 1., kInf, false, true);
  nonNegative("rrt.delay_after_assignment", p.rrt.delay_after_assignment);

  nonNegative("greedy.potential_scale", p.greedy.potential_scale);
  nonNegative("greedy.gain_scale", p.greedy.gain_scale);
  nonNegative("greedy.min_frontier_size", p.greedy.min_frontier_size);
  positive("greedy.progress_timeout", p.greedy.progress_timeout);
  positive("greedy.planner_frequency", p.greedy.planner_frequency);

  nonNegative("utility.beta", p.utility.beta);
  positive("utility.max_range", p.utility.max_range);

  positive("coordinated.replan_period", p.coordinated.replan_period);
  nonNegative("coordinated.gain_weight", p.coordinated.gain_weight);
  nonNegative("coordinated.switch_margin", p.coordinated.switch_margin);
  positive("coordinated.sensor_range", p.coordinated.sensor_range);
  positive("coordinated.segment_length", p.coordinated.segment_length);
  positive("coordinated.progress_timeout", p.coordinated.progress_timeout);
  nonNegative("coordinated.min_frontier_size", p.coordinated.min_frontier_size);
  nonNegative("coordinated.min_gain", p.coordinated.min_gain);

  positive("filter.bandwidth", p.filter.bandwidth);
  positive("filter.gain_radius", p.filter.gain_radius);
  nonNegative("filter.min_info_gain", p.filter.min_info_gain);
  nonNegative("filter.inflation_radius", p.filter.inflation_radius);
  nonNegative("filter.window_radius", p.filter.window_radius);

  positive("detector.global_eta", p.detector.global_eta);
  positive("detector.local_eta", p.detector.local_eta);
}

void ExplorationParams::validate() const {
  validateParams(*this, "");
}

ExplorationParams paramsFromYamlString(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParamError("", std::string("YAML syntax error: ") + e.what(), file);
  }
  checkUniqueKeys(yaml, file);
  ExplorationParams p;
  if (root.IsNull()) return p;
  if (!root.IsMap()) throw ParamError("", "the top level must be a mapping of keys", file);
  FieldTable table = makeTable(p, file);
  auto readOne = [&](const std::string& key, const YAML::Node& value) {
    const Field* f = table.find(key);
    if (!f) throw ParamError(key, "unknown key", file);
    f->read(value);
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (isSection(table, key)) {
      if (!kv.second.IsMap()) throw ParamError(key, "expected a mapping of keys", file);
      for (const auto& inner : kv.second)
        readOne(key + "." + inner.first.as<std::string>(), inner.second);
    } else {
      readOne(key, kv.second);
    }
  }
  validateParams(p, file);
  return p;
}

ExplorationParams loadParams(const std::string& path) {
  return paramsFromYamlString(readConfigFile(path), path);
}

std::string toYamlString(const ExplorationParams& params) {
  ExplorationParams copy = params;
  FieldTable table = makeTable(copy, "");
  std::ostringstream os;
  std::string section;
  for (const auto& f : table.fields()) {
    const auto dot = f.key.find('.');
    if (dot == std::string::npos) {
      os << f.key << ": " << f.print() << "\n";
      continue;
    }
    const std::string s = f.key.substr(0, dot);
    if (s != section) {
      os << s << ":\n";
      section = s;
    }
    os << "  " << f.key.substr(dot + 1) << ": " << f.print() << "\n";
  }
  return os.str();
}

const char* toString(CostMode m) {
  return m == CostMode::Path ? "path" : "euclidean";
}
const char* toString(Interruption i) {
  return i == Interruption::Code ? "code" : "paper";
}
const char* toString(TmrrtMemory m) {
  return m == TmrrtMemory::Paper ? "paper" : "fallback";
}
const char* toString(CoordinatedFrontiers f) {
  return f == CoordinatedFrontiers::Detected ? "detected" : "exhaustive";
}
const char* toString(CoordinatedAssignment a) {
  switch (a) {
    case CoordinatedAssignment::Independent:
      return "independent";
    case CoordinatedAssignment::MinPos:
      return "minpos";
    case CoordinatedAssignment::Joint:
      break;
  }
  return "joint";
}
const char* toString(CoordinatedGain g) {
  return g == CoordinatedGain::Disc ? "disc" : "visible";
}
const char* toString(MeanShiftKernel k) {
  return k == MeanShiftKernel::Gaussian ? "gaussian" : "flat";
}
const char* toString(UtilityDiscount d) {
  return d == UtilityDiscount::Multiply ? "multiply" : "subtract";
}
const char* toString(UtilityInit u) {
  return u == UtilityInit::InfoGain ? "info_gain" : "one";
}

}  // namespace tmrrt::assigner
