// sim_benchmark: simulated seconds per wall second of whole exploration episodes driven by the
// nearest-frontier picker. Prints one JSON object keyed by scenario ("3_map_b", "10_willow_full").
// Usage: sim_benchmark [--seed S] [scenario ...]   (default: all); env TMRRT_SIM_SEED also sets
// the seed.
// "speedup" is simulated s per wall s of the episode (setup excluded); "cpu_speedup" divides by the
// episode's CPU time instead, which on a shared machine does not count waiting for a core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "tmrrt/cli/args.h"

#include "tmrrt/sim/scenario.h"

namespace {
struct Case {
  std::string key, map;
  std::size_t robots;
};
}  // namespace

int main(int argc, char** argv) {
  using namespace tmrrt::sim;
  std::vector<Case> cases = {{"3_map_a", "map_a", 3},
                             {"3_map_b", "map_b", 3},
                             {"3_map_c", "map_c", 3},
                             {"1_turtlebot3_world", "turtlebot3_world", 1},
                             {"10_willow_full", "willow-full", 10}};
  std::vector<std::string> wanted;
  std::uint64_t seed = 1;
  std::string names;
  for (const auto& c : cases) names += (names.empty() ? "" : ", ") + c.key;
  tmrrt::cli::ArgParser args("sim_benchmark",
                             "simulated seconds per wall second of whole episodes; prints JSON");
  args.whole("--seed", seed, 0, 4000000000u, "seed (default 1, or env TMRRT_SIM_SEED)");
  args.positionals(wanted, "SCENARIO", "any of " + names + " (default: all)");
  try {
    if (const char* seed_env = std::getenv("TMRRT_SIM_SEED"))
      seed = tmrrt::cli::parseWhole("TMRRT_SIM_SEED", seed_env, 0, 4000000000u);
  } catch (const tmrrt::cli::UsageError& e) {
    std::cerr << "sim_benchmark: " << e.what() << "\n";
    return 2;
  }
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  for (const std::string& w : wanted)
    if (std::none_of(cases.begin(), cases.end(), [&](const Case& c) { return c.key == w; })) {
      std::cerr << "sim_benchmark: unknown scenario '" << w << "' (scenarios: " << names << ")\n";
      return 2;
    }
  std::cout << "{";
  bool first = true;
  try {
    for (const auto& c : cases) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.key) == wanted.end())
        continue;
      SimConfig base;
      base.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
      base.time_cap = 3600.;
      const auto t0 = std::chrono::steady_clock::now();
      Scenario sc =
          makeScenario(c.map, std::string(TMRRT_SOURCE_DIR) + "/maps", c.robots, "close", base);
      Simulation sim(sc.world, sc.config, seed);
      const auto t1 = std::chrono::steady_clock::now();
      const std::clock_t c1 = std::clock();
      runFrontierEpisode(sim);
      const std::clock_t c2 = std::clock();
      const auto t2 = std::chrono::steady_clock::now();
      // CPU time of the episode: on a shared machine the wall time also counts waiting for a core.
      const double cpu = static_cast<double>(c2 - c1) / CLOCKS_PER_SEC;
      const double setup = std::chrono::duration<double>(t1 - t0).count();
      const double wall = std::chrono::duration<double>(t2 - t1).count();
      const auto m = sim.metrics();
      std::size_t plans = 0, expanded = 0;
      for (std::size_t r = 0; r < sim.robotCount(); ++r) {
        plans += sim.robot(r).navigator.plans();
        expanded += sim.robot(r).navigator.expanded();
      }
      char buf[704];
      std::snprintf(buf, sizeof buf,
                    "%s\n  \"%s\": {\"speedup\": %.1f, \"sim_time\": %.2f, \"wall_time\": %.3f, "
                    "\"cpu_time\": %.3f, \"cpu_speedup\": %.1f, \"setup_time\": %.3f, "
                    "\"coverage\": %.4f, \"t90\": %.2f, \"t99\": %.2f, \"lower_bound\": %.2f, "
                    "\"total_distance\": %.2f, "
                    "\"goals_sent\": %zu, \"goals_aborted\": %zu, \"plans\": %zu, "
                    "\"expanded_per_plan\": %zu, \"done\": %s}",
                    first ? "" : ",", c.key.c_str(), sim.time() / wall, sim.time(), wall, cpu,
                    cpu > 0. ? sim.time() / cpu : 0., setup, m.coverage, m.t90, m.t99,
                    m.lower_bound, m.total_distance, m.goals_sent, m.goals_aborted, plans,
                    plans ? expanded / plans : 0, sim.done() ? "true" : "false");
      std::cout << buf << std::flush;
      first = false;
    }
  } catch (const std::exception& e) {
    std::cerr << "sim_benchmark: " << e.what() << "\n";
    return 1;
  }
  std::cout << "\n}\n";
  return 0;
}
