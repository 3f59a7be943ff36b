// pipeline_scale_benchmark: how the exploration pipeline's cycle time and memory grow with the
// number of robots and the map area.
//
// For each scenario (robots x generated office map) a child process runs the simulator with the
// TM-RRT pipeline (config/sim.yaml, "far" starts spread over the map; a corridor packed with
// robots that see each other is cut into strips the map cleanup removes) for a warm-up, then
// times every stage of the next cycles
// separately on the wall clock: merge (+ cleanup), detection (global + local RRTs), filter,
// assignment. A "full cycle" is one in which a merge ran. Peak memory is the child's maximum
// resident set size. Prints a table and a JSON object; target: a full cycle for 20 robots on
// 10,000 m^2 under 100 ms on one core.
//
// Usage: pipeline_scale_benchmark [--warmup S] [--measure S] [scenario ...]
//   scenarios: <robots>_<map>, e.g. 3_office_40 (default: the robot sweep 1/3/10/20 on office_40
//   and the area sweep office_10/20/40/100 with 3 robots, plus 20_office_100)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/sim/scenario.h"
#include "tmrrt/sim/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Figures {
  double area_m2{0.};
  int cycles{0}, merges{0};
  double merge_ms{0.}, detect_ms{0.}, filter_ms{0.}, assign_ms{0.};  // means
  double full_cycle_ms{0.};                                          // mean of cycles with a merge
  double full_cycle_max_ms{0.};                                      // worst cycle
  double frontiers{0.};                                              // mean filtered frontiers
  long peak_rss_kb{0};
};

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

Figures measure(const std::string& map, std::size_t robots, double warmup, double window) {
  tmrrt::sim::SimConfig base;
  base.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  base.time_cap = warmup + window + 10.;
  const std::string maps = std::string(TMRRT_SOURCE_DIR) + "/maps";
  tmrrt::sim::Scenario sc = tmrrt::sim::makeScenario(map, maps, robots, "far", base);
  const auto config =
      tmrrt::assigner::loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  tmrrt::sim::Simulation sim(sc.world, sc.config, 1);
  tmrrt::assigner::ExplorationSystem system(sim.interface(), config, 1);
  const double period = 1. / config.exploration.cycle_rate;

  Figures f;
  const auto& gt = sim.world().truth();
  f.area_m2 = gt.width() * gt.height() * gt.resolution() * gt.resolution();
  double next = 0., merge_sum = 0., detect_sum = 0., filter_sum = 0., assign_sum = 0.,
         full_sum = 0.;
  double frontier_sum = 0.;
  while (sim.time() < warmup + window) {
    if (sim.time() + 1e-9 >= next) {
      next += period;
      const double now = sim.interface().now();
      const auto t0 = Clock::now();
      const bool merged = system.updateMaps(now);
      const auto t1 = Clock::now();
      const auto points = system.detect(now);
      const auto t2 = Clock::now();
      const auto& frontiers = system.filter(points, now);
      const auto t3 = Clock::now();
      system.assign(now);
      const auto t4 = Clock::now();
      if (sim.time() >= warmup) {
        ++f.cycles;
        detect_sum += ms(t1, t2);
        filter_sum += ms(t2, t3);
        assign_sum += ms(t3, t4);
        frontier_sum += static_cast<double>(frontiers.size());
        f.full_cycle_max_ms = std::max(f.full_cycle_max_ms, ms(t0, t4));
        if (merged) {
          ++f.merges;
          merge_sum += ms(t0, t1);
          full_sum += ms(t0, t4);
        }
      }
    }
    sim.step();
  }
  f.merge_ms = f.merges ? merge_sum / f.merges : 0.;
  f.full_cycle_ms = f.merges ? full_sum / f.merges : 0.;
  f.detect_ms = f.cycles ? detect_sum / f.cycles : 0.;
  f.filter_ms = f.cycles ? filter_sum / f.cycles : 0.;
  f.assign_ms = f.cycles ? assign_sum / f.cycles : 0.;
  f.frontiers = f.cycles ? frontier_sum / f.cycles : 0.;
  return f;
}

/// Run one scenario in a child process so that its peak memory is its own.
bool runChild(const std::string& map, std::size_t robots, double warmup, double window,
              Figures& out) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Figures f;
    int code = 0;
    try {
      f = measure(map, robots, warmup, window);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pipeline_scale_benchmark: %zu_%s: %s\n", robots, map.c_str(), e.what());
      code = 1;
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    f.peak_rss_kb = ru.ru_maxrss;
    if (write(fds[1], &f, sizeof f) != static_cast<ssize_t>(sizeof f)) code = 1;
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  const bool got = read(fds[0], &out, sizeof out) == static_cast<ssize_t>(sizeof out);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  double warmup = 60., window = 30.;
  std::vector<std::string> scenarios;
  tmrrt::cli::ArgParser args("pipeline_scale_benchmark",
                             "pipeline cycle times per stage on growing maps and fleets");
  args.real("--warmup", warmup, 0., 1e5, "simulated seconds before measuring (default 60)");
  args.real("--measure", window, 1., 1e5, "simulated seconds measured (default 30)");
  args.positionals(scenarios, "N_MAP", "robots and map, e.g. 3_office_40 (default: a set)");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  for (const std::string& s : scenarios) {
    const auto us = s.find('_');
    try {
      if (us == std::string::npos) throw tmrrt::cli::UsageError("is not <robots>_<map>");
      tmrrt::cli::parseWhole("robots", s.substr(0, us), 1, 100);
    } catch (const tmrrt::cli::UsageError& e) {
      std::cerr << "pipeline_scale_benchmark: scenario '" << s << "': " << e.what() << "\n";
      return 2;
    }
  }
  if (scenarios.empty())
    scenarios = {"1_office_40", "3_office_40", "10_office_40", "20_office_40",
                 "3_office_10", "3_office_20", "3_office_100", "20_office_100"};
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  std::printf("%-16s %9s %6s %9s %9s %9s %9s %11s %11s %9s %9s\n", "scenario", "area_m2", "robots",
              "merge_ms", "detect_ms", "filter_ms", "assign_ms", "full_cyc_ms", "max_cyc_ms",
              "frontiers", "peak_MB");
  std::string json = "{";
  int status = 0;
  for (const std::string& s : scenarios) {
    const auto us = s.find('_');
    const auto robots =
        static_cast<std::size_t>(tmrrt::cli::parseWhole("robots", s.substr(0, us), 1, 100));
    const std::string map = s.substr(us + 1);
    Figures f;
    if (!runChild(map, robots, warmup, window, f)) {
      status = 1;
      continue;
    }
    std::printf("%-16s %9.0f %6zu %9.2f %9.2f %9.2f %9.2f %11.2f %11.2f %9.1f %9.1f\n", s.c_str(),
                f.area_m2, robots, f.merge_ms, f.detect_ms, f.filter_ms, f.assign_ms,
                f.full_cycle_ms, f.full_cycle_max_ms, f.frontiers, f.peak_rss_kb / 1024.);
    std::fflush(stdout);
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "%s\"%s\": {\"area_m2\": %.0f, \"robots\": %zu, \"cycles\": %d, \"merges\": %d, "
        "\"merge_ms\": %.3f, \"detect_ms\": %.3f, \"filter_ms\": %.3f, \"assign_ms\": %.3f, "
        "\"full_cycle_ms\": %.3f, \"max_cycle_ms\": %.3f, \"frontiers\": %.1f, "
        "\"peak_rss_mb\": %.1f}",
        json.size() > 1 ? ", " : "", s.c_str(), f.area_m2, robots, f.cycles, f.merges, f.merge_ms,
        f.detect_ms, f.filter_ms, f.assign_ms, f.full_cycle_ms, f.full_cycle_max_ms, f.frontiers,
        f.peak_rss_kb / 1024.);
    json += buf;
  }
  std::cout << json << "}\n";
  return status;
}
