#include "tmrrt/explore/command_line.h"

#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {
namespace {

std::string keyOf(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

/// Does an error about `error_key` concern the value the override of `key` set (the same key, a
/// key inside it, or the section it is in)?
bool concerns(const std::string& key, const std::string& error_key) {
  if (error_key.empty()) return false;
  auto within = [](const std::string& inner, const std::string& outer) {
    return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
           inner[outer.size()] == '.';
  };
  return key == error_key || within(key, error_key) || within(error_key, key);
}

[[noreturn]] void failOverride(const ConfigOverride& o, const assigner::ParamError& e) {
  const std::string what =
      e.key().empty() || e.key() == o.assignment ? "" : "parameter '" + e.key() + "': ";
  throw std::invalid_argument(o.flag + " " + o.value + ": " + what + e.message());
}

}  // namespace

void declareExploreOptions(cli::ArgParser& args, ExploreOptions& o) {
  args.text("--map", o.map, "MAP",
            "map_server YAML, or a name in maps/ (map_a, map_b, map_c, willow-full)");
  args.text("--out", o.out, "DIR", "where summary.json, coverage.csv and the pictures go");
  args.count("--robots", o.robots, 1, 100, "robots (default 3)");
  args.text("--strategy", o.strategy, "NAME",
            "tmrrt | rrt | greedy | utility | coordinated (default: the config's)");
  args.text("--config", o.config_path, "FILE", "YAML configuration (default config/sim.yaml)");
  args.list("--set", o.overrides, "KEY=VALUE",
            "override one parameter after the file (dotted key, e.g. tmrrt.rp_dist=13); "
            "repeatable");
  args.count("--runs", o.runs, 1, 100000, "episodes (default 1); run k uses seed SEED + k");
  args.whole("--seed", o.seed, 0, 4000000000u, "first seed (default 1)");
  args.count("--jobs", o.jobs, 1, 256, "episodes in parallel (default 1)");
  args.text("--shard", o.shard, "K/N",
            "run only the K-th of N slices of the runs (run k when k % N = K - 1); tmrrt_merge "
            "joins the slices' folders into the batch's summary");
  args.real("--time-limit", o.time_limit, 1., 1e7,
            "simulated time cap per episode [s] (default 1800)");
  args.choice("--starts", o.starts, {"close", "far"}, "start set of the map (default close)");
  args.flag("--noise", o.noise, "localisation noise on (drifting robot maps)");
  args.choice("--poses", o.poses, {"known", "estimate"},
              "robots' initial poses given, or estimated by map matching");
  args.text("--faults", o.faults, "SPEC",
            "fault schedule, e.g. drop:2@120,mute:1@60-90 (see doc/sim.md)");
  args.flag("--video", o.video, "also write DIR/run_<seed>.avi");
  args.flag("--no-png", o.no_png,
            "no pictures per run (run_<seed>.png: the episode; run_<seed>_pipeline.png: the "
            "pipeline's map at the end) and no run_<seed>_aborts.csv (every aborted goal)");
  args.require("--map");
  args.require("--out");
}

std::vector<ConfigOverride> configOverrides(const ExploreOptions& o) {
  std::vector<ConfigOverride> out;
  if (!o.strategy.empty()) out.push_back({"--strategy", o.strategy, "strategy=" + o.strategy});
  for (const std::string& s : o.overrides) out.push_back({"--set", s, s});
  if (!o.poses.empty()) out.push_back({"--poses", o.poses, "pipeline.poses=" + o.poses});
  return out;
}

void resolveConfig(const std::string& yaml, const std::string& file,
                   const std::vector<ConfigOverride>& overrides, assigner::PipelineConfig& config,
                   sim::SimConfig& sim) {
  assigner::checkUniqueKeys(yaml, file);
  std::string text = yaml;
  for (const ConfigOverride& o : overrides) {
    try {
      text = assigner::applyOverride(text, o.assignment);
    } catch (const assigner::ParamError& e) {
      failOverride(o, e);
    }
  }
  try {
    splitConfig(text, file, config, sim);
  } catch (const assigner::ParamError& e) {
    // The last override of the key the error is about set the value that is wrong.
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
      if (concerns(keyOf(o->assignment), e.key())) failOverride(*o, e);
    throw;
  }
}

}  // namespace tmrrt::explore
