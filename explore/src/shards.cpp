#include "tmrrt/explore/shards.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <locale>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace tmrrt::explore {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// \brief Reads the fields of one JSON object (summary.json is JSON, which YAML reads), naming the
/// file and the field in its errors.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {
    if (!node_.IsMap()) fail("", "is not an object");
  }
  YAML::Node at(const std::string& key) const {
    const YAML::Node v = node_[key];
    if (!v) fail(key, "is missing");
    return v;
  }
  /// A number; null (non-finite, or an event that did not happen) reads as `null_value`.
  double real(const std::string& key, double null_value = NAN) const {
    return realOf(at(key), key, null_value);
  }
  std::size_t count(const std::string& key) const {
    const double v = real(key);
    if (!(v >= 0.) || v != std::floor(v)) fail(key, "is not a count");
    return static_cast<std::size_t>(v);
  }
  bool flag(const std::string& key) const {
    try {
      return at(key).as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "is not true or false");
    }
  }
  std::string text(const std::string& key) const {
    const YAML::Node v = at(key);
    if (v.IsNull()) return "";
    if (!v.IsScalar()) fail(key, "is not a string");
    return v.Scalar();
  }
  double realOf(const YAML::Node& v, const std::string& key, double null_value) const {
    if (v.IsNull()) return null_value;
    if (!v.IsScalar()) fail(key, "is not a number");
    std::istringstream s(v.Scalar());
    s.imbue(std::locale::classic());
    double out = 0.;
    s >> out;
    if (!s || !s.eof()) fail(key, "is not a number: '" + v.Scalar() + "'");
    return out;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::runtime_error(where_ + (key.empty() ? "" : ": \"" + key + "\"") + " " + why);
  }
  const std::string& where() const { return where_; }

 private:
  YAML::Node node_;
  std::string where_;
};

LeftoverReason leftoverReason(const std::string& name, const Fields& f) {
  for (int k = 0; k < 4; ++k)
    if (name == toString(static_cast<LeftoverReason>(k))) return static_cast<LeftoverReason>(k);
  f.fail("reason", "is not a leftover reason: '" + name + "'");
}

Leftover readLeftover(const Fields& run) {
  const Fields f(run.at("leftover"), run.where() + ", leftover");
  Leftover l;
  l.cells = f.count("cells");
  const Fields by(f.at("by_reason"), f.where() + ", by_reason");
  for (int k = 0; k < 4; ++k)
    l.cells_by_reason[k] = by.count(toString(static_cast<LeftoverReason>(k)));
  for (const YAML::Node& g : f.at("regions")) {
    const Fields r(g, f.where() + ", region");
    LeftoverRegion region;
    region.cells = r.count("cells");
    region.centroid = {r.real("x_m"), r.real("y_m")};
    region.reason = leftoverReason(r.text("reason"), r);
    l.regions.push_back(region);
  }
  return l;
}

EpisodeResult readRun(const YAML::Node& node, const std::string& file) {
  const Fields f(node, file + ", a run");
  EpisodeResult r;
  r.seed = static_cast<std::uint64_t>(f.count("seed"));
  const Fields run(node, file + ", run of seed " + std::to_string(r.seed));
  r.error = run.text("error");
  if (!r.error.empty()) return r;
  sim::EpisodeMetrics& m = r.metrics;
  r.completed = run.flag("completed");
  r.stuck = run.flag("stuck");
  m.stuck = r.stuck;
  m.t90 = run.real("t90_s", -1.);
  m.t99 = run.real("t99_s", -1.);
  r.done_s = run.real("done_s", -1.);
  m.done_time = r.done_s;
  m.time = run.real("end_s");
  for (const YAML::Node& d : run.at("distance_m"))
    m.distance.push_back(run.realOf(d, "distance_m", NAN));
  m.total_distance = run.real("total_distance_m");
  m.coverage = run.real("coverage");
  m.seen_coverage = run.real("seen_coverage");
  m.overlap = run.real("overlap");
  r.goals = run.count("goals");
  r.aborted = run.count("aborted");
  m.goals_aborted_no_plan = run.count("aborted_no_plan");
  m.goals_aborted_no_progress = run.count("aborted_no_progress");
  r.timeouts = run.count("timeouts");
  r.invalid_left = run.count("invalid_left");
  r.livelocks = run.count("livelocks");
  r.swept = run.count("swept_frontiers");
  m.lower_bound = run.real("lower_bound_s");
  m.t99_over_bound = run.real("t99_over_bound", -1.);
  r.wall_s = run.real("wall_s");
  r.all_merged_s = run.real("all_merged_s", -1.);
  for (const YAML::Node& p : run.at("placements")) {
    const Fields pf(p, run.where() + ", placement");
    RobotPlacement placement;
    placement.source = pf.text("source");
    placement.merged_at_s = pf.real("merged_at_s", -1.);
    placement.error_m = pf.real("error_m");
    placement.error_deg = pf.real("error_deg");
    r.placements.push_back(placement);
  }
  r.leftover = readLeftover(run);
  for (const YAML::Node& e : run.at("events")) r.log.push_back(e.Scalar());
  return r;
}

/// coverage.csv's rows (seed,t_s,coverage) into the runs' curves.
void readCoverage(const std::string& path, std::vector<EpisodeResult>& runs) {
  std::ifstream in(path);
  if (!in) return;  // a batch without curves
  std::string line;
  std::getline(in, line);
  if (line != "seed,t_s,coverage") throw std::runtime_error(path + ": not a coverage table");
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::istringstream s(line);
    s.imbue(std::locale::classic());
    std::uint64_t seed = 0;
    double t = 0., c = 0.;
    char comma1 = 0, comma2 = 0;
    if (!(s >> seed >> comma1 >> t >> comma2 >> c) || comma1 != ',' || comma2 != ',')
      throw std::runtime_error(path + ": line " + std::to_string(row) +
                               " is not seed,t_s,coverage");
    auto it = std::find_if(runs.begin(), runs.end(),
                           [&](const EpisodeResult& r) { return r.seed == seed; });
    if (it == runs.end())
      throw std::runtime_error(path + ": line " + std::to_string(row) + ": seed " +
                               std::to_string(seed) + " is not a run of summary.json");
    it->metrics.coverage_curve.emplace_back(t, c);
  }
}

}  // namespace

Shard parseShard(const std::string& text) {
  const auto fail = [&](const std::string& why) -> Shard {
    throw std::invalid_argument("--shard " + text + ": " + why);
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return fail("expected K/N, e.g. 2/8");
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      fail("K and N must be whole numbers, e.g. 2/8");
    return static_cast<std::size_t>(std::stoul(s));
  };
  Shard shard{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    return fail("needs 1 <= K <= N");
  return shard;
}

std::vector<std::size_t> shardRuns(std::size_t runs, const Shard& shard) {
  std::vector<std::size_t> out;
  for (std::size_t k = shard.index - 1; k < runs; k += shard.count) out.push_back(k);
  return out;
}

BatchFiles readBatch(const std::string& dir) {
  const std::string file = dir + "/summary.json";
  YAML::Node root;
  try {
    root = YAML::Load(readText(file));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file + ": not JSON: " + e.what());
  }
  const Fields f(root, file);
  BatchFiles b;
  b.info.map = f.text("map");
  b.info.strategy = f.text("strategy");
  b.info.robots = f.count("robots");
  b.info.config = f.text("config");
  b.info.starts = f.text("starts");
  b.info.faults = f.text("faults");
  b.info.noise = f.flag("noise");
  b.info.time_limit = f.real("time_limit_s");
  for (const YAML::Node& run : f.at("runs")) b.runs.push_back(readRun(run, file));
  readCoverage(dir + "/coverage.csv", b.runs);
  return b;
}

BatchFiles mergeBatches(const std::vector<BatchFiles>& slices,
                        const std::vector<std::string>& dirs) {
  if (slices.empty()) throw std::invalid_argument("merge: no slices");
  BatchFiles out;
  out.info = slices.front().info;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const BatchInfo& a = out.info;
    const BatchInfo& b = slices[i].info;
    const std::string which = " differs between " + dirs.front() + " and " + dirs[i];
    if (a.map != b.map) throw std::invalid_argument("merge: map" + which);
    if (a.strategy != b.strategy) throw std::invalid_argument("merge: strategy" + which);
    if (a.robots != b.robots) throw std::invalid_argument("merge: robots" + which);
    if (a.config != b.config) throw std::invalid_argument("merge: config" + which);
    if (a.starts != b.starts) throw std::invalid_argument("merge: starts" + which);
    if (a.faults != b.faults) throw std::invalid_argument("merge: faults" + which);
    if (a.noise != b.noise) throw std::invalid_argument("merge: noise" + which);
    if (a.time_limit != b.time_limit) throw std::invalid_argument("merge: time_limit_s" + which);
    out.runs.insert(out.runs.end(), slices[i].runs.begin(), slices[i].runs.end());
  }
  std::stable_sort(out.runs.begin(), out.runs.end(),
                   [](const EpisodeResult& x, const EpisodeResult& y) { return x.seed < y.seed; });
  for (std::size_t k = 1; k < out.runs.size(); ++k)
    if (out.runs[k].seed == out.runs[k - 1].seed)
      throw std::invalid_argument("merge: the run of seed " + std::to_string(out.runs[k].seed) +
                                  " is in two slices");
  return out;
}

}  // namespace tmrrt::explore
