#include "tmrrt/sim/scenario.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "tmrrt/sim/frontier_explorer.h"

namespace tmrrt::sim {
namespace {

/// Each robot maps the whole world at mapping.resolution in a grid of at most kMaxGridSide cells a
/// side (any start yaw: the world's diagonal, plus SimRobot::mapGeometry's margins).
void checkRobotMapsFit(const World& world, const std::string& map_yaml, double resolution) {
  const auto& i = world.info();
  const double diagonal = std::hypot(i.width * i.resolution, i.height * i.resolution) + 2.5;
  const double cells = diagonal / resolution;  // [cells] a side, at most
  if (cells > map2d::kMaxGridSide) {
    std::ostringstream s;
    s << map_yaml << ": field 'resolution': " << i.resolution << " m/cell makes the world "
      << i.width * i.resolution << " x " << i.height * i.resolution
      << " m; the robots' maps of it at mapping.resolution " << resolution << " m would need up to "
      << cells << " cells a side, more than " << map2d::kMaxGridSide;
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

Scenario makeScenario(const std::string& map, const std::string& maps_dir, std::size_t robots,
                      const std::string& start_set, SimConfig base) {
  Scenario s;
  s.map_yaml = map;
  if (!std::filesystem::exists(map)) s.map_yaml = maps_dir + "/" + map + ".yaml";
  s.world = loadWorld(s.map_yaml);
  checkRobotMapsFit(*s.world, s.map_yaml, base.mapping.resolution);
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
