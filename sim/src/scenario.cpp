#include "tmrrt/sim/scenario.h"

#include <filesystem>

#include "tmrrt/sim/frontier_explorer.h"

namespace tmrrt::sim {

Scenario makeScenario(const std::string& map, const std::string& maps_dir, std::size_t robots,
                      const std::string& start_set, SimConfig base) {
  Scenario s;
  s.map_yaml = map;
  if (!std::filesystem::exists(map)) s.map_yaml = maps_dir + "/" + map + ".yaml";
  s.world = loadWorld(s.map_yaml);
  s.config = std::move(base);
  if (s.config.starts.empty())
    s.config.starts = defaultStarts(*s.world, s.map_yaml, robots, start_set, s.config.robot.radius);
  return s;
}

void runFrontierEpisode(Simulation& sim) {
  NearestFrontierExplorer explorer(sim.interface());
  while (!sim.capReached() && sim.t99() < 0.) {
    explorer.update();
    if (explorer.done()) {
      sim.markDone();
      break;
    }
    sim.step();
  }
}

}  // namespace tmrrt::sim
