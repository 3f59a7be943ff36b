// The episode the end-to-end tests run: 3 robots on map_a, config/sim.yaml, 900 s cap.
#pragma once

#include <map>
#include <string>
#include <tuple>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {

/// Which of TM-RRT's rules an episode runs.
enum class Rules {
  Default,  ///< config/sim.yaml: tmrrt.memory fallback, invalid entries expire (invalid_ttl 60 s)
  Paper,    ///< the paper's: tmrrt.memory paper (histories and invalid list only grow)
};

inline EpisodeSpec mapASpec(std::uint64_t seed, const std::string& faults = "",
                            Rules rules = Rules::Default) {
  EpisodeSpec spec;
  spec.map = "map_a";
  spec.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  spec.robots = 3;
  spec.config = assigner::loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  if (rules == Rules::Paper) spec.config.exploration.tmrrt.memory = assigner::TmrrtMemory::Paper;
  spec.sim.time_cap = 900.;
  spec.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  spec.seed = seed;
  spec.faults = faults;
  return spec;
}

/// The episode of mapASpec(seed, faults, rules), with pipeline.invalid_ttl = `invalid_ttl` [s]
/// when it is >= 0, run to the system's "done" once per test process and shared by the tests that
/// need the same episode (one costs ~1 s, about a minute under ASan).
inline const EpisodeResult& mapAEpisode(std::uint64_t seed, const std::string& faults = "",
                                        Rules rules = Rules::Default, double invalid_ttl = -1.) {
  static std::map<std::tuple<std::uint64_t, std::string, Rules, double>, EpisodeResult> done;
  const auto key = std::make_tuple(seed, faults, rules, invalid_ttl);
  auto it = done.find(key);
  if (it == done.end()) {
    EpisodeSpec spec = mapASpec(seed, faults, rules);
    if (invalid_ttl >= 0.) spec.config.pipeline.invalid_ttl = invalid_ttl;
    it = done.emplace(key, runEpisode(spec)).first;
  }
  return it->second;
}

}  // namespace tmrrt::explore
