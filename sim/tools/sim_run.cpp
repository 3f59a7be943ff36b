// sim_run: one episode with the nearest-frontier picker; prints the metrics as JSON and writes a
// PNG. Usage: sim_run [--map NAME|YAML] [--robots N] [--starts close|far] [--seed S] [--config
// YAML]
//                [--png FILE] [--video FILE.avi] [--time-cap S] [--curve]
#include <iostream>
#include <string>

#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/sim/scenario.h"

int main(int argc, char** argv) {
  using namespace tmrrt::sim;
  std::string map = "map_b", starts = "close", png = "episode.png", video, config_file;
  std::size_t robots = 3;
  std::uint64_t seed = 1;
  double cap = -1.;
  bool curve = false;
  tmrrt::cli::ArgParser args("sim_run",
                             "one episode with the nearest-frontier picker; prints the metrics as "
                             "JSON and writes a picture");
  args.text("--map", map, "MAP", "map_server YAML, or a name in maps/ (default map_b)");
  args.count("--robots", robots, 1, 100, "robots (default 3)");
  args.choice("--starts", starts, {"close", "far"}, "start set of the map (default close)");
  args.whole("--seed", seed, 0, 4000000000u, "seed (default 1)");
  args.text("--config", config_file, "FILE", "simulator configuration (sim: keys)");
  args.text("--png", png, "FILE", "picture of the end of the episode (default episode.png)");
  args.text("--video", video, "FILE.avi", "video of the episode");
  args.real("--time-cap", cap, 1., 1e7, "simulated time cap [s] (default: the config's)");
  args.flag("--curve", curve, "include the coverage curve in the JSON");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  try {
    SimConfig base = config_file.empty() ? SimConfig{} : loadConfig(config_file);
    if (base.cache_dir.empty()) base.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
    if (cap > 0.) base.time_cap = cap;
    Scenario sc = makeScenario(map, std::string(TMRRT_SOURCE_DIR) + "/maps", robots, starts, base);
    Simulation sim(sc.world, sc.config, seed);
    if (!video.empty()) sim.recordVideo(video, 2.0, 10.);
    runFrontierEpisode(sim);
    std::cout << sim.metrics().toJson(curve) << "\n";
    if (!png.empty()) {
      const std::string tmp = tmrrt::cli::temporaryPath(png);
      try {
        sim.render(tmp);
      } catch (const std::exception&) {
        tmrrt::cli::discardFile(tmp);
        throw std::runtime_error("cannot write " + png);
      }
      tmrrt::cli::commitFile(tmp, png);
    }
  } catch (const std::exception& e) {
    std::cerr << "sim_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
