// tmrrt_explore: runs exploration episodes in the headless simulator and writes their results.
//
//   tmrrt_explore --map maps/map_b.yaml --robots 3 --strategy tmrrt --config config/sim.yaml
//                 --runs 25 --seed 1 --jobs 2 --time-limit 1800 --out DIR
//
// Writes DIR/summary.json, DIR/coverage.csv and DIR/run_<seed>.png, prints a summary table, and a
// progress bar on a terminal (plain lines otherwise). Every input is checked before the first
// episode starts; every file is written under a temporary name and renamed into place, and a
// failed write is an error naming the file (exit code 1).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ompl/util/Console.h>

#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/explore/command_line.h"
#include "tmrrt/explore/episode.h"
#include "tmrrt/explore/fault_schedule.h"
#include "tmrrt/explore/shards.h"
#include "tmrrt/explore/summary.h"
#include "tmrrt/sim/scenario.h"

namespace {

using tmrrt::explore::EpisodeResult;
using tmrrt::explore::EpisodeSpec;
using tmrrt::explore::ExploreOptions;

/// Progress on stderr: a bar on a terminal, one line per finished run otherwise.
class Progress {
 public:
  Progress(std::size_t total, bool tty)
      : total_(total), tty_(tty), start_(std::chrono::steady_clock::now()) {}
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
      const std::string t99 =
          r.metrics.t99 >= 0 ? std::to_string(static_cast<int>(r.metrics.t99)) + " s" : "-";
      std::fprintf(stderr, "run %zu/%zu (seed %llu): %s, T_99 %s, distance %.1f m, %.1f s wall\n",
                   done_, total_, static_cast<unsigned long long>(r.seed), outcome(r), t99.c_str(),
                   r.metrics.total_distance, r.wall_s);
    }
    std::fflush(stderr);
  }

 private:
  static const char* outcome(const EpisodeResult& r) {
    if (!r.error.empty()) return "FAILED";
    return r.completed ? "completed" : (r.stuck ? "STUCK" : "incomplete");
  }
  std::size_t total_, done_{0};
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

/// \brief A file of one run: where it goes, and the temporary name it is written under.
struct RunFile {
  std::string path, temporary;
};

/// Point the spec's pictures, aborts table and video at temporary names in the output folder.
std::vector<RunFile> runFiles(const ExploreOptions& o, EpisodeSpec& spec) {
  const std::string stem = o.out + "/run_" + std::to_string(spec.seed);
  std::vector<RunFile> files;
  auto add = [&](std::string& target, const std::string& path) {
    files.push_back({path, tmrrt::cli::temporaryPath(path)});
    target = files.back().temporary;
  };
  if (!o.no_png) {
    add(spec.png, stem + ".png");
    add(spec.pipeline_png, stem + "_pipeline.png");
    add(spec.aborts_csv, stem + "_aborts.csv");
  }
  if (o.video) add(spec.video, stem + ".avi");
  return files;
}

bool mentionsAny(const std::string& message, const std::vector<RunFile>& files) {
  for (const RunFile& f : files)
    if (message.find(f.temporary) != std::string::npos) return true;
  return false;
}

/// Rename the files the run wrote into place; returns the errors ("" = all there).
std::string commitRunFiles(const std::vector<RunFile>& files) {
  std::string errors;
  for (const RunFile& f : files) {
    if (access(f.temporary.c_str(), F_OK) != 0) continue;  // not written (no merged map yet)
    try {
      tmrrt::cli::commitFile(f.temporary, f.path);
    } catch (const std::exception& e) {
      errors += (errors.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  return errors;
}

/// One episode. Its pictures are written under temporary names and renamed into place. When a
/// picture cannot be written the run's results are kept: the episode (deterministic in its seed)
/// is run again without pictures. Returns the errors of the files ("" = none).
std::string runOne(const ExploreOptions& o, EpisodeSpec spec, EpisodeResult& result) {
  const std::vector<RunFile> files = runFiles(o, spec);
  try {
    result = tmrrt::explore::runEpisode(spec);
    return commitRunFiles(files);
  } catch (const std::exception& e) {
    std::string error = e.what();
    if (!mentionsAny(error, files)) {  // the episode failed
      for (const RunFile& f : files) tmrrt::cli::discardFile(f.temporary);
      result.error = error;
      result.seed = spec.seed;
      return "";
    }
    // A file failed: drop it, keep the ones written before it, and run again for the figures.
    std::vector<RunFile> written;
    for (const RunFile& f : files) {
      if (const auto at = error.find(f.temporary); at != std::string::npos) {
        error.replace(at, f.temporary.size(), f.path);
        tmrrt::cli::discardFile(f.temporary);
      } else {
        written.push_back(f);
      }
    }
    const std::string more = commitRunFiles(written);
    spec.png = spec.pipeline_png = spec.aborts_csv = spec.video = "";
    try {
      result = tmrrt::explore::runEpisode(spec);
    } catch (const std::exception& again) {
      result.error = again.what();
      result.seed = spec.seed;
    }
    return error + (more.empty() ? "" : "; " + more) + " (the run's results are kept)";
  }
}

/// Everything the episodes need, checked once before the first starts. Throws with the name of
/// the flag, file or field at fault.
EpisodeSpec prepareBatch(const ExploreOptions& o) {
  if (!o.shard.empty()) tmrrt::explore::parseShard(o.shard);
  EpisodeSpec base;
  base.map = o.map;
  base.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  base.robots = o.robots;
  base.starts = o.starts;
  base.faults = o.faults;
  tmrrt::explore::resolveConfig(tmrrt::assigner::readConfigFile(o.config_path), o.config_path,
                                tmrrt::explore::configOverrides(o), base.config, base.sim);
  base.sim.time_cap = o.time_limit;
  if (o.noise) base.sim.localisation_noise.enabled = true;
  if (base.sim.cache_dir.empty()) base.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  tmrrt::explore::parseFaultSchedule(o.faults, o.robots, o.time_limit);
  tmrrt::cli::checkWritableFolder(o.out, "--out");
  // The map, the start set and the simulator's setup (the explorable area is cached for the runs).
  const tmrrt::sim::Scenario scenario =
      tmrrt::sim::makeScenario(o.map, base.maps_dir, o.robots, o.starts, base.sim);
  tmrrt::sim::Simulation check(scenario.world, scenario.config, o.seed);
  return base;
}

/// "run_1.png ... run_3.png" for the runs' files that are on disk.
std::string writtenFiles(const ExploreOptions& o, const std::vector<EpisodeResult>& results) {
  if (o.no_png && !o.video) return "";
  std::size_t runs = 0;
  for (const EpisodeResult& r : results) runs += r.error.empty();
  if (runs == 0) return "";
  const std::string first = std::to_string(results.front().seed);
  const std::string last = std::to_string(results.back().seed);
  const std::string range = runs == 1 ? first : first + " ... " + last;
  std::string out = ", the pictures of run " + range + " (run_" + first + ".png";
  if (!o.no_png) out += ", run_" + first + "_pipeline.png, run_" + first + "_aborts.csv";
  if (o.video) out += ", run_" + first + ".avi";
  return out + ", ...)";
}

}  // namespace

int main(int argc, char** argv) {
  ExploreOptions o;
  o.config_path = std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml";
  tmrrt::cli::ArgParser args(
      "tmrrt_explore",
      "runs exploration episodes in the simulator; writes DIR/summary.json, DIR/coverage.csv and "
      "per run DIR/run_<seed>.png");
  tmrrt::explore::declareExploreOptions(args, o);
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  EpisodeSpec base;
  try {
    base = prepareBatch(o);
  } catch (const std::exception& e) {
    std::cerr << "tmrrt_explore: " << e.what() << "\n";
    return 2;
  }

  const tmrrt::explore::Shard shard =
      o.shard.empty() ? tmrrt::explore::Shard{} : tmrrt::explore::parseShard(o.shard);
  const std::vector<std::size_t> slice = tmrrt::explore::shardRuns(o.runs, shard);
  const std::size_t runs = slice.size();
  std::vector<EpisodeResult> results(runs);
  std::vector<std::string> file_errors(runs);
  std::atomic<std::size_t> next{0};
  Progress progress(std::max<std::size_t>(runs, 1), isatty(STDERR_FILENO) != 0);
  auto worker = [&] {
    for (std::size_t k = next++; k < runs; k = next++) {
      EpisodeSpec spec = base;
      spec.seed = o.seed + slice[k];
      const auto t0 = std::chrono::steady_clock::now();
      file_errors[k] = runOne(o, spec, results[k]);
      results[k].wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.finished(results[k]);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < std::min(o.jobs, runs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  int status = 0;
  for (std::size_t k = 0; k < runs; ++k) {
    const std::uint64_t seed = o.seed + slice[k];
    if (!results[k].error.empty()) {
      std::cerr << "tmrrt_explore: run with seed " << seed << " failed: " << results[k].error
                << "\n";
      status = 1;
    }
    if (!file_errors[k].empty()) {
      std::cerr << "tmrrt_explore: run with seed " << seed << ": " << file_errors[k] << "\n";
      status = 1;
    }
  }
  tmrrt::explore::BatchInfo info;
  info.map = o.map;
  info.strategy = base.config.exploration.strategy;
  info.robots = o.robots;
  info.config = o.config_path;
  info.starts = o.starts;
  info.faults = o.faults;
  info.noise = o.noise;
  info.time_limit = o.time_limit;
  try {
    tmrrt::cli::writeFileAtomically(o.out + "/summary.json",
                                    tmrrt::explore::summaryJson(info, results));
    tmrrt::cli::writeFileAtomically(o.out + "/coverage.csv", tmrrt::explore::coverageCsv(results));
  } catch (const std::exception& e) {
    tmrrt::explore::printTable(std::cout, info, results);
    std::cerr << "tmrrt_explore: " << e.what() << "\n";
    return 1;
  }
  tmrrt::explore::printTable(std::cout, info, results);
  std::cout << "wrote " << o.out << "/summary.json, " << o.out << "/coverage.csv"
            << writtenFiles(o, results) << "\n";
  return status;
}
