// tmrrt_explore's command line and the configuration it resolves: the options with their bounds
// (tmrrt/cli/args.h), and the configuration file with the command line's overrides applied after
// it, so that they win.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/sim/config.h"

namespace tmrrt::explore {

/// \brief What tmrrt_explore was asked to run.
struct ExploreOptions {
  std::string map, out, strategy, faults, poses;
  std::string starts{"close"};
  std::string shard;                   ///< --shard K/N ("" = every run)
  std::string config_path;             ///< --config (the caller sets the default)
  std::vector<std::string> overrides;  ///< --set KEY=VALUE, in order
  std::size_t robots{3}, runs{1}, jobs{1};
  std::uint64_t seed{1};
  double time_limit{1800.};  ///< [s] of simulated time per episode
  bool noise{false}, no_png{false}, video{false};
};

/// Declare tmrrt_explore's options on `args`, filling `options`.
void declareExploreOptions(cli::ArgParser& args, ExploreOptions& options);

/// \brief One change to the configuration file from the command line, with the flag it came from.
struct ConfigOverride {
  std::string flag;        ///< "--set", "--strategy", "--poses"
  std::string value;       ///< as given on the command line ("tmrrt.rp_dist=13", "greedy")
  std::string assignment;  ///< the key=value it sets ("tmrrt.rp_dist=13", "strategy=greedy")
};

/// The overrides of a command line in the order they apply: --strategy, every --set, --poses.
std::vector<ConfigOverride> configOverrides(const ExploreOptions& options);

/// Parse `yaml` (the text of the configuration file `file`) with `overrides` applied after it.
/// Throws std::invalid_argument: a key given twice in the file (naming both lines), an error in a
/// value an override set (naming the flag and its value), or an error of the file (naming it).
void resolveConfig(const std::string& yaml, const std::string& file,
                   const std::vector<ConfigOverride>& overrides, assigner::PipelineConfig& config,
                   sim::SimConfig& sim);

}  // namespace tmrrt::explore
