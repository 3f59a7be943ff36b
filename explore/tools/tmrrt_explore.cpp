// tmrrt_explore: runs exploration episodes in the headless simulator and writes their results.
//
//   tmrrt_explore --map maps/map_b.yaml --robots 3 --strategy tmrrt --config config/sim.yaml
//                 --runs 25 --seed 1 --jobs 2 --time-limit 1800 --out DIR
//
// Writes DIR/summary.json, DIR/coverage.csv and DIR/run_<seed>.png, prints a summary table, and a
// progress bar on a terminal (plain lines otherwise).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ompl/util/Console.h>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/episode.h"
#include "tmrrt/explore/fault_schedule.h"
#include "tmrrt/explore/summary.h"

namespace {

namespace fs = std::filesystem;
using tmrrt::explore::EpisodeResult;
using tmrrt::explore::EpisodeSpec;

const char* kUsage =
    "usage: tmrrt_explore --map MAP --out DIR [options]\n"
    "  --map MAP            map_server YAML, or a name in maps/ (map_a, map_b, map_c, willow-full)\n"
    "  --out DIR            where summary.json, coverage.csv and the pictures go\n"
    "  --robots N           robots (default 3)\n"
    "  --strategy NAME      tmrrt | rrt | greedy | utility (default: the config's)\n"
    "  --config FILE        YAML configuration (default config/sim.yaml)\n"
    "  --set KEY=VALUE      override one parameter (dotted key, e.g. tmrrt.rp_dist=13); repeatable\n"
    "  --runs N             episodes (default 1); run k uses seed SEED + k\n"
    "  --seed SEED          first seed (default 1)\n"
    "  --jobs N             episodes in parallel (default 1)\n"
    "  --time-limit S       simulated time cap per episode [s] (default 1800)\n"
    "  --starts close|far   start set of the map (default close)\n"
    "  --noise              localisation noise on (drifting robot maps)\n"
    "  --poses known|estimate  robots' initial poses given, or estimated by map matching\n"
    "  --faults SPEC        fault schedule, e.g. drop:2@120,mute:1@60-90 (see README)\n"
    "  --video              also write DIR/run_<seed>.avi\n"
    "  --no-png             no pictures per run (run_<seed>.png: the episode; run_<seed>_pipeline.png:\n"
    "                       the cleaned merged map with the frontiers, invalid list and goals at the end)\n"
    "                       and no run_<seed>_aborts.csv (every aborted goal, world frame, and why)\n";

[[noreturn]] void usageError(const std::string& message) {
  std::cerr << "tmrrt_explore: " << message << "\n" << kUsage;
  std::exit(2);
}

double parseNumber(const std::string& flag, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0.;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    usageError(flag + ": '" + text + "' is not a number");
  }
  if (used != text.size()) usageError(flag + ": '" + text + "' is not a number");
  if (!(v >= lo && v <= hi)) usageError(flag + ": " + text + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::size_t parseCount(const std::string& flag, const std::string& text, std::size_t lo, std::size_t hi) {
  const double v = parseNumber(flag, text, static_cast<double>(lo), static_cast<double>(hi));
  if (v != static_cast<double>(static_cast<std::size_t>(v))) usageError(flag + ": '" + text + "' is not a whole number");
  return static_cast<std::size_t>(v);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) usageError("--config: cannot open '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Progress on stderr: a bar on a terminal, one line per finished run otherwise.
class Progress {
 public:
  Progress(std::size_t total, bool tty) : total_(total), tty_(tty), start_(std::chrono::steady_clock::now()) {}
  void finished(const EpisodeResult& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(width * done_ / total_);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s", std::string(filled, '#').c_str(),
                   std::string(width - filled, '-').c_str(), done_, total_, elapsed);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "run %zu/%zu (seed %llu): %s, T_99 %s, distance %.1f m, %.1f s wall\n",
                   done_, total_, static_cast<unsigned long long>(r.seed),
                   r.completed ? "completed" : (r.stuck ? "STUCK" : "incomplete"),
                   r.metrics.t99 >= 0 ? (std::to_string(static_cast<int>(r.metrics.t99)) + " s").c_str() : "-",
                   r.metrics.total_distance, r.wall_s);
    }
    std::fflush(stderr);
  }

 private:
  std::size_t total_, done_{0};
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string map, out, strategy, starts = "close", faults, poses;
  std::string config_path = std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml";
  std::vector<std::string> overrides;
  std::size_t robots = 3, runs = 1, jobs = 1;
  std::uint64_t seed = 1;
  double limit = 1800.;
  bool noise = false, png = true, video = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--map") map = value();
    else if (a == "--out") out = value();
    else if (a == "--robots") robots = parseCount(a, value(), 1, 100);
    else if (a == "--strategy") strategy = value();
    else if (a == "--config") config_path = value();
    else if (a == "--set") overrides.push_back(value());
    else if (a == "--runs") runs = parseCount(a, value(), 1, 100000);
    else if (a == "--seed") seed = parseCount(a, value(), 0, 4000000000u);
    else if (a == "--jobs") jobs = parseCount(a, value(), 1, 256);
    else if (a == "--time-limit") limit = parseNumber(a, value(), 1., 1e7);
    else if (a == "--starts") starts = value();
    else if (a == "--noise") noise = true;
    else if (a == "--poses") poses = value();
    else if (a == "--faults") faults = value();
    else if (a == "--video") video = true;
    else if (a == "--no-png") png = false;
    else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else usageError("unknown option '" + a + "'");
  }
  if (map.empty()) usageError("--map is required");
  if (out.empty()) usageError("--out is required");
  if (starts != "close" && starts != "far") usageError("--starts must be close or far");
  if (!poses.empty() && poses != "known" && poses != "estimate") usageError("--poses must be known or estimate");

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  EpisodeSpec base;
  base.map = map;
  base.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  base.robots = robots;
  base.starts = starts;
  base.faults = faults;
  try {
    std::string yaml = readFile(config_path);
    if (!strategy.empty()) overrides.insert(overrides.begin(), "strategy=" + strategy);
    if (!poses.empty()) overrides.push_back("pipeline.poses=" + poses);
    for (const std::string& o : overrides) yaml = tmrrt::assigner::applyOverride(yaml, o);
    tmrrt::explore::splitConfig(yaml, config_path, base.config, base.sim);
    base.sim.time_cap = limit;
    if (noise) base.sim.localisation_noise.enabled = true;
    if (base.sim.cache_dir.empty()) base.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
    tmrrt::explore::parseFaultSchedule(faults, robots);  // refuse a bad schedule before running
    fs::create_directories(out);
  } catch (const std::exception& e) {
    std::cerr << "tmrrt_explore: " << e.what() << "\n";
    return 2;
  }

  std::vector<EpisodeResult> results(runs);
  std::vector<std::string> errors(runs);
  std::atomic<std::size_t> next{0};
  Progress progress(runs, isatty(STDERR_FILENO) != 0);
  auto worker = [&] {
    for (std::size_t k = next++; k < runs; k = next++) {
      EpisodeSpec spec = base;
      spec.seed = seed + k;
      const std::string stem = out + "/run_" + std::to_string(spec.seed);
      if (png) {
        spec.png = stem + ".png";
        spec.pipeline_png = stem + "_pipeline.png";
        spec.aborts_csv = stem + "_aborts.csv";
      }
      if (video) spec.video = stem + ".avi";
      const auto t0 = std::chrono::steady_clock::now();
      try {
        results[k] = tmrrt::explore::runEpisode(spec);
      } catch (const std::exception& e) {
        errors[k] = e.what();
        results[k].seed = spec.seed;
      }
      results[k].wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.finished(results[k]);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < std::min(jobs, runs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  int status = 0;
  for (std::size_t k = 0; k < runs; ++k) {
    if (errors[k].empty()) continue;
    std::cerr << "tmrrt_explore: run with seed " << seed + k << " failed: " << errors[k] << "\n";
    status = 1;
  }
  tmrrt::explore::BatchInfo info;
  info.map = map;
  info.strategy = base.config.exploration.strategy;
  info.robots = robots;
  info.config = config_path;
  info.starts = starts;
  info.faults = faults;
  info.noise = noise;
  info.time_limit = limit;
  std::ofstream(out + "/summary.json") << tmrrt::explore::summaryJson(info, results);
  std::ofstream(out + "/coverage.csv") << tmrrt::explore::coverageCsv(results);
  tmrrt::explore::printTable(std::cout, info, results);
  std::cout << "wrote " << out << "/summary.json, coverage.csv" << (png ? ", run_<seed>.png, run_<seed>_pipeline.png, run_<seed>_aborts.csv" : "") << "\n";
  return status;
}
