// The episode the end-to-end tests run: 3 robots on map_a, config/sim.yaml, 900 s cap.
#pragma once

#include <map>
#include <string>
#include <tuple>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {

inline EpisodeSpec mapASpec(std::uint64_t seed, const std::string& faults = "") {
  EpisodeSpec spec;
  spec.map = "map_a";
  spec.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  spec.robots = 3;
  spec.config = assigner::loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  spec.sim.time_cap = 900.;
  spec.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  spec.seed = seed;
  spec.faults = faults;
  return spec;
}

/// The episode of mapASpec(seed, faults), with pipeline.invalid_ttl = `invalid_ttl` [s] when it is
/// >= 0, run to the system's "done" once per test process and shared by the tests that need the
/// same episode (one costs ~1 s, about a minute under ASan).
inline const EpisodeResult& mapAEpisode(std::uint64_t seed, const std::string& faults = "",
                                        double invalid_ttl = -1.) {
  static std::map<std::tuple<std::uint64_t, std::string, double>, EpisodeResult> done;
  const auto key = std::make_tuple(seed, faults, invalid_ttl);
  auto it = done.find(key);
  if (it == done.end()) {
    EpisodeSpec spec = mapASpec(seed, faults);
    if (invalid_ttl >= 0.) spec.config.pipeline.invalid_ttl = invalid_ttl;
    it = done.emplace(key, runEpisode(spec)).first;
  }
  return it->second;
}

/// mapASpec with the fault-tolerant rules (what a real fleet runs, and the ROS test): tmrrt's memory
/// only holds frontiers off while open ones remain (tmrrt.memory_fallback) and an invalid frontier
/// is forgotten after 60 s (pipeline.invalid_ttl; twice as long after a second failure, for good
/// after a third: pipeline.invalid_retries 1).
inline EpisodeSpec faultTolerantSpec(std::uint64_t seed, const std::string& faults = "") {
  EpisodeSpec spec = mapASpec(seed, faults);
  spec.config.exploration.tmrrt.memory_fallback = true;
  spec.config.pipeline.invalid_ttl = 60.;
  return spec;
}

/// The episode of faultTolerantSpec(seed, faults), run once per test process and shared.
inline const EpisodeResult& faultTolerantEpisode(std::uint64_t seed, const std::string& faults = "") {
  static std::map<std::pair<std::uint64_t, std::string>, EpisodeResult> done;
  const auto key = std::make_pair(seed, faults);
  auto it = done.find(key);
  if (it == done.end()) it = done.emplace(key, runEpisode(faultTolerantSpec(seed, faults))).first;
  return it->second;
}

}  // namespace tmrrt::explore
