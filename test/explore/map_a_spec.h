// The episode the end-to-end tests run: 3 robots on map_a, config/sim.yaml, 900 s cap.
#pragma once

#include <string>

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

}  // namespace tmrrt::explore
