// Building a simulation from a map name, a robot count and a start set (tools and tests).
#pragma once

#include <memory>
#include <string>

#include "tmrrt/sim/simulation.h"

namespace tmrrt::sim {

/// \brief A world with its map file and start poses chosen for `robots` robots.
struct Scenario {
  std::shared_ptr<const World> world;
  std::string map_yaml;
  SimConfig config;
};

/// `map` is a path to a map_server YAML or a name in `maps_dir` ("map_b", "willow-full").
/// config.starts is filled from the map's start set ("close"/"far") unless `base.starts` is given.
Scenario makeScenario(const std::string& map, const std::string& maps_dir, std::size_t robots,
                      const std::string& start_set, SimConfig base = {});

/// Run the nearest-frontier picker until 99 % coverage, the picker is done, or the time cap.
void runFrontierEpisode(Simulation& sim);

}  // namespace tmrrt::sim
