// sim_run: one episode with the nearest-frontier picker; prints the metrics as JSON and writes a PNG.
// Usage: sim_run [--map NAME|YAML] [--robots N] [--starts close|far] [--seed S] [--config YAML]
//                [--png FILE] [--video FILE.avi] [--time-cap S] [--curve]
#include <cstdlib>
#include <iostream>
#include <string>

#include "tmrrt/sim/scenario.h"

int main(int argc, char** argv) {
  using namespace tmrrt::sim;
  std::string map = "map_b", starts = "close", png = "episode.png", video, config_file;
  std::size_t robots = 3;
  std::uint64_t seed = 1;
  double cap = -1.;
  bool curve = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "sim_run: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--map") map = val();
    else if (a == "--robots") robots = std::stoul(val());
    else if (a == "--starts") starts = val();
    else if (a == "--seed") seed = std::stoull(val());
    else if (a == "--config") config_file = val();
    else if (a == "--png") png = val();
    else if (a == "--video") video = val();
    else if (a == "--time-cap") cap = std::stod(val());
    else if (a == "--curve") curve = true;
    else {
      std::cerr << "sim_run: unknown option " << a << "\n";
      return 2;
    }
  }
  try {
    SimConfig base = config_file.empty() ? SimConfig{} : loadConfig(config_file);
    if (base.cache_dir.empty()) base.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
    if (cap > 0.) base.time_cap = cap;
    Scenario sc = makeScenario(map, std::string(TMRRT_SOURCE_DIR) + "/maps", robots, starts, base);
    Simulation sim(sc.world, sc.config, seed);
    if (!video.empty()) sim.recordVideo(video, 2.0, 10.);
    runFrontierEpisode(sim);
    std::cout << sim.metrics().toJson(curve) << "\n";
    if (!png.empty()) sim.render(png);
  } catch (const std::exception& e) {
    std::cerr << "sim_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
