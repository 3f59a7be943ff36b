// observability_benchmark: wall time and peak memory of the explorable-area precomputation
// (computeObservability with the simulator's options) on a map file or a generated open room.
//
//   observability_benchmark --open 250 --resolution 0.05     (250 x 250 m room, start at its
//   centre) observability_benchmark --map office_100 --robots 3      (a map and its start set)
//
// Prints one JSON line: cells, wall and CPU seconds (on a shared machine the CPU time does not
// count waiting for a core), peak resident memory of the process, the observable / seen cell counts
// and a hash of the three result grids (equal hashes = equal results). No cache is read or written.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>

#include "tmrrt/cli/args.h"
#include "tmrrt/sim/observability.h"
#include "tmrrt/sim/scenario.h"

namespace {

using namespace tmrrt;

/// An open square room of `side` x `side` metres with a one-cell wall around it.
std::shared_ptr<const sim::World> openRoom(double side, double resolution) {
  const int n = static_cast<int>(std::lround(side / resolution)) + 2;
  map2d::Map2D map(map2d::GridInfo{n, n, resolution, 0., 0.}, map2d::Cell::Free);
  for (int i = 0; i < n; ++i) {
    map.set(i, 0, map2d::Cell::Occupied);
    map.set(i, n - 1, map2d::Cell::Occupied);
    map.set(0, i, map2d::Cell::Occupied);
    map.set(n - 1, i, map2d::Cell::Occupied);
  }
  return std::make_shared<const sim::World>(std::move(map), "open_" + std::to_string(n));
}

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::uint64_t resultHash(const sim::Observability& o) {
  std::uint64_t h = 1469598103934665603ull;
  h = fnv(h, o.observable.data(), o.observable.size());
  h = fnv(h, o.seen.data(), o.seen.size());
  return fnv(h, o.reach_distance.data(), o.reach_distance.size() * sizeof(float));
}

double peakRssMb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  std::string map, starts = "close";
  double open = 0., resolution = 0.05;
  std::size_t robots = 3;
  bool exhaustive = false;
  cli::ArgParser args("observability_benchmark",
                      "time and memory of the explorable-area precomputation");
  args.text("--map", map, "MAP", "map_server YAML, or a name in maps/");
  args.real("--open", open, 1., 5000., "or: an open square room of this side [m]");
  args.real("--resolution", resolution, 0.01, 1., "of the open room [m/cell] (default 0.05)");
  args.count("--robots", robots, 1, 100, "robots of the map's start set (default 3)");
  args.choice("--starts", starts, {"close", "far"}, "start set of the map (default close)");
  args.flag("--exhaustive", exhaustive, "cast every pose's beams (no open-area shortcut)");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  if (map.empty() == (open == 0.)) {
    std::cerr << "observability_benchmark: give one of --map and --open\n" << args.usage();
    return 2;
  }
  try {
    sim::SimConfig config;
    std::shared_ptr<const sim::World> world;
    std::vector<sim::Pose2D> start_poses;
    if (open > 0.) {
      world = openRoom(open, resolution);
      start_poses = {{0.5 * world->width() * resolution, 0.5 * world->height() * resolution, 0.}};
    } else {
      const sim::Scenario sc =
          sim::makeScenario(map, std::string(TMRRT_SOURCE_DIR) + "/maps", robots, starts, config);
      world = sc.world;
      start_poses = sc.config.starts;
    }
    sim::ObservabilityOptions options;  // what the simulator passes (simulation.cpp)
    options.robot_radius = config.robot.radius;
    options.reach_margin = config.navigator.inflation_margin;
    options.stride = config.observable_stride;
    options.robust_views = config.observable_robust_views;
    options.opening = config.observable_opening;
    options.exhaustive = exhaustive;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const sim::Observability o =
        sim::computeObservability(*world, start_poses, config.lidar, options);
    const double cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "{\"map\": \"%s\", \"width\": %d, \"height\": %d, \"area_m2\": %.0f, \"seconds\": %.2f, "
        "\"cpu_seconds\": %.2f, \"peak_rss_mb\": %.0f, \"observable\": %zu, \"seen\": %zu, "
        "\"max_reach_m\": %.3f, "
        "\"hash\": \"%016llx\"}\n",
        world->name().c_str(), world->width(), world->height(),
        world->width() * world->height() * world->resolution() * world->resolution(), seconds,
        cpu_seconds, peakRssMb(), o.count, o.seen_count, o.max_reach_distance,
        static_cast<unsigned long long>(resultHash(o)));
  } catch (const std::exception& e) {
    std::cerr << "observability_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
