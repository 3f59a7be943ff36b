// ompl_frontier_benchmark: RRTFrontier (global and local) beside OMPL's RRT and RRTConnect on a
// FrontierGoal, on a partially explored version of a map, through ompl::tools::Benchmark.
//   ompl_frontier_benchmark --map FILE.yaml --time SECONDS --runs N --out FILE.log
//                           [--seed N] [--start x,y] [--known-radius M] [--range M]
//                           [--goal-radius M]
// Writes the OMPL benchmark log (for ompl_benchmark_statistics FILE.log -d FILE.db) and prints a
// table per nearest-neighbour structure of the detector (parameter nearest_neighbors: grid, gnat):
// extensions per second, time to the first frontier, recall of the frontier clusters after 5, 10,
// 25, 50, 100 and 200 ms, and the raster-vs-OcTree validity checker speed ratio.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <string>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "start_cell.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/frontier_goal.h"
#include "tmrrt/ompl_frontier/partial_map.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"
#include "tmrrt/ompl_frontier/state_space.h"
#include "tmrrt/ompl_frontier/validity_checker.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace of = tmrrt::ompl_frontier;
namespace m2 = tmrrt::map2d;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kCheckpoints[] = {0.005, 0.010, 0.025, 0.050, 0.100, 0.200};  // [s]
constexpr int kCheckpointCount = sizeof(kCheckpoints) / sizeof(kCheckpoints[0]);
/// Nearest-neighbour structures the table compares (RRTFrontier parameter nearest_neighbors).
const char* const kStructures[] = {"grid", "gnat"};

/// Mean time [ns] of one isValid() over every cell centre of the map, repeated `passes` times.
double checkerNanoseconds(const ob::SpaceInformationPtr& si, const of::MapValidityChecker& checker,
                          const m2::Map2D& map, int passes) {
  std::vector<ob::State*> states;
  states.reserve(static_cast<std::size_t>(map.width()) * map.height());
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      states.push_back(si->allocState());
      of::fromVector(map.cellToWorld(x, y), states.back());
    }
  std::size_t valid = 0;
  const auto t0 = Clock::now();
  for (int p = 0; p < passes; ++p)
    for (const ob::State* s : states) valid += checker.isValid(s);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  for (ob::State* st : states) si->freeState(st);
  if (valid == 0) std::cerr << "(no valid state)\n";
  return 1e9 * s / (static_cast<double>(states.size()) * passes);
}

/// \brief Figures of one detector configuration from the plain C++ API.
struct DetectorFigures {
  double iterations_per_s{0.}, insertions_per_s{0.}, first_frontier_s{0.};  // [1/s], [1/s], [s]
  int first_found{0};
  double recall[kCheckpointCount]{};  ///< at each of kCheckpoints
};

DetectorFigures measureDetector(const std::shared_ptr<const m2::Map2D>& map,
                                const Eigen::Vector2d& start, bool local,
                                const std::string& structure, double range, std::uint_fast32_t seed,
                                unsigned runs, const of::ClusterRecall& scorer) {
  DetectorFigures f;
  for (unsigned r = 0; r < runs; ++r) {
    of::RRTFrontier det(map);
    det.setLocal(local);
    det.setNearestNeighbors(structure);
    det.setRange(range);
    det.setMaxFrontiers(0);
    det.setSeed(seed + 1000u * (r + 1));
    det.setRobotPose(start);
    std::vector<Eigen::Vector2d> found;
    double elapsed = 0.;
    for (int k = 0; k < kCheckpointCount; ++k) {
      const double budget = kCheckpoints[k] - elapsed;
      const auto t0 = Clock::now();
      auto pts = det.detect(ob::timedPlannerTerminationCondition(budget));
      elapsed += std::chrono::duration<double>(Clock::now() - t0).count();
      found.insert(found.end(), pts.begin(), pts.end());
      f.recall[k] += scorer.recall(found) / runs;
    }
    f.iterations_per_s += det.iterationCount() / elapsed / runs;
    // Tree insertions: in local mode the tree is reset, so count from the iterations instead.
    f.insertions_per_s += (local ? 0. : static_cast<double>(det.treeSize()) / elapsed) / runs;
    if (det.firstFrontierTime() >= 0.) {
      f.first_frontier_s += det.firstFrontierTime();
      ++f.first_found;
    }
  }
  if (f.first_found > 0) f.first_frontier_s /= f.first_found;
  return f;
}

/// Planner name of the detector: RRTFrontierGlobal / RRTFrontierLocal, the structure appended
/// for any but the default grid (RRTFrontierGlobalGNAT).
std::string detectorName(bool local, const std::string& structure) {
  std::string name = local ? "RRTFrontierLocal" : "RRTFrontierGlobal";
  if (structure != "grid") {
    std::string upper = structure;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    name += upper;
  }
  return name;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int run(int argc, char** argv) {
  std::string map_file, out, start_text;
  double time = 1., known_radius = 0., range = 1.0, goal_radius_arg = 0.;
  std::size_t runs_arg = 1;
  std::uint64_t seed_arg = 1;
  tmrrt::cli::ArgParser args("ompl_frontier_benchmark",
                             "the RRT frontier detector and OMPL's planners on a partial map");
  args.text("--map", map_file, "FILE.yaml", "map_server map");
  args.real("--time", time, 1e-3, 1e5, "planning time per run [s]");
  args.count("--runs", runs_arg, 1, 100000, "runs per planner");
  args.text("--out", out, "FILE.log", "ompl::tools::Benchmark log");
  args.whole("--seed", seed_arg, 1, 4294967295u, "seed (default 1)");
  args.text("--start", start_text, "X,Y", "start [m] (default: the map's)");
  args.real("--known-radius", known_radius, 0., 1e6, "explored radius around the start [m]");
  args.real("--range", range, 1e-6, 1e6, "RRT steering step [m] (default 1)");
  args.real("--goal-radius", goal_radius_arg, 1e-6, 1e6, "frontier goal radius [m]");
  for (const char* required : {"--map", "--time", "--runs", "--out"}) args.require(required);
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  const auto seed = static_cast<std::uint_fast32_t>(seed_arg);
  ompl::RNG::setSeed(seed);  // before any planner, goal or sampler exists
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto runs = static_cast<unsigned>(runs_arg);
  const m2::Map2D truth = m2::loadMap(map_file);
  const m2::CellIndex start_cell =
      args.given("--start") ? of::startCell(truth, start_text) : of::defaultStart(truth);
  if (!args.given("--known-radius")) known_radius = of::defaultKnownRadius(truth);
  auto map =
      std::make_shared<const m2::Map2D>(of::partiallyExplored(truth, start_cell, known_radius));
  const double res = map->resolution();
  const double goal_radius = args.given("--goal-radius") ? goal_radius_arg : 2. * res;
  const Eigen::Vector2d start = map->cellToWorld(start_cell);
  const auto clusters = of::extractFrontiers(*map, 1);
  const double recall_radius = 2. * res;
  const of::ClusterRecall scorer(*map, clusters, recall_radius);
  const auto box = of::knownBox(*map);
  if (!box) throw std::runtime_error("the explored map has no known cell");

  // --- validity checker backends ---------------------------------------------------------------
  auto si = of::makeSpaceInformation(map, *box, 0., of::kDefaultBackend);
  const auto raster = of::makeValidityChecker(si, map, 0., of::CheckerBackend::Raster);
  const auto octree = of::makeValidityChecker(si, map, 0., of::CheckerBackend::OcTree);
  const int passes = std::max(1, static_cast<int>(2e6 / (map->width() * map->height())));
  checkerNanoseconds(si, *raster, *map, 1);  // warm-up
  const double ns_raster = checkerNanoseconds(si, *raster, *map, passes);
  const double ns_octree = checkerNanoseconds(si, *octree, *map, passes);

  // --- plain-API figures of the detector
  // ----------------------------------------------------------
  std::map<std::string, DetectorFigures> figures;  // by planner name
  for (const char* structure : kStructures)
    for (bool is_local : {false, true})
      figures[detectorName(is_local, structure)] =
          measureDetector(map, start, is_local, structure, range, seed, runs, scorer);

  // --- ompl::tools::Benchmark
  // ---------------------------------------------------------------------
  og::SimpleSetup ss(si);
  ss.setStartState([&] {
    ob::ScopedState<> s(si);
    of::fromVector(start, s.get());
    return s;
  }());
  auto goal = std::make_shared<of::FrontierGoal>(si, map, goal_radius);
  ss.setGoal(goal);
  const std::string exp_name = "frontiers_" + std::filesystem::path(map_file).stem().string();
  ompl::tools::Benchmark bench(ss, exp_name);
  bench.addExperimentParameter("map_file", "VARCHAR(512)", map_file);
  bench.addExperimentParameter("map_resolution", "REAL", fixed(res, 4));
  bench.addExperimentParameter("map_width", "INTEGER", std::to_string(map->width()));
  bench.addExperimentParameter("map_height", "INTEGER", std::to_string(map->height()));
  bench.addExperimentParameter("known_radius", "REAL", fixed(known_radius, 3));
  bench.addExperimentParameter("known_free_cells", "INTEGER",
                               std::to_string(map->count(m2::Cell::Free)));
  bench.addExperimentParameter(
      "known_area", "REAL",
      fixed((map->count(m2::Cell::Free) + map->count(m2::Cell::Occupied)) * res * res, 2));
  bench.addExperimentParameter("frontier_clusters", "INTEGER", std::to_string(clusters.size()));
  bench.addExperimentParameter("frontier_cells", "INTEGER",
                               std::to_string(goal->frontierCells().size()));
  bench.addExperimentParameter("recall_radius", "REAL", fixed(recall_radius, 4));
  bench.addExperimentParameter("goal_radius", "REAL", fixed(goal_radius, 4));

  for (const char* structure : kStructures)
    for (bool is_local : {false, true}) {
      auto p = std::make_shared<of::RRTFrontier>(si, map);
      p->setName(detectorName(is_local, structure));
      p->setLocal(is_local);
      p->setNearestNeighbors(structure);  // also a planner parameter of the log
      p->setRange(range);
      p->setMaxFrontiers(0);  // run the whole time; the first frontier is the exact solution
      p->setSeed(seed + (is_local ? 2u : 1u));
      bench.addPlanner(p);
    }
  auto rrt = std::make_shared<og::RRT>(si);
  rrt->setRange(range);
  bench.addPlanner(rrt);
  auto rrtc = std::make_shared<og::RRTConnect>(si);
  rrtc->setRange(range);
  bench.addPlanner(rrtc);

  Clock::time_point run_start;
  bench.setPreRunEvent([&](const ob::PlannerPtr&) { run_start = Clock::now(); });
  std::map<std::string, std::vector<double>> first_times;  // per planner, solved runs [s]
  bench.setPostRunEvent([&](const ob::PlannerPtr& planner,
                            ompl::tools::Benchmark::RunProperties& run) {
    std::vector<Eigen::Vector2d> points;
    double first = -1.;
    if (auto* f = dynamic_cast<of::RRTFrontier*>(planner.get())) {
      points = f->takeFrontiers();
      first = f->firstFrontierTime();
    } else {
      const auto pdef = planner->getProblemDefinition();
      if (pdef->hasExactSolution()) {
        const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
        if (path->getStateCount() > 0)
          points.push_back(of::toVector(path->getState(path->getStateCount() - 1)));
        auto it = run.find("time REAL");
        first = it != run.end() ? std::stod(it->second)
                                : std::chrono::duration<double>(Clock::now() - run_start).count();
      }
    }
    if (first >= 0.) first_times[planner->getName()].push_back(first);
    run["frontiers INTEGER"] = std::to_string(points.size());
    run["frontier recall REAL"] = fixed(scorer.recall(points), 6);
    // Unsolved runs count the time limit, as OMPL does for "time".
    run["first frontier time REAL"] = fixed(first >= 0. ? first : time, 6);
  });
  ompl::tools::Benchmark::Request req(time, 4096., runs, 0.01, false, false, false);
  bench.benchmark(req);
  if (!std::filesystem::path(out).parent_path().empty())
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  const std::string tmp = tmrrt::cli::temporaryPath(out);  // renamed into place when complete
  if (!bench.saveResultsToFile(tmp.c_str())) {
    tmrrt::cli::discardFile(tmp);
    throw std::runtime_error("cannot write '" + out + "'");
  }
  tmrrt::cli::commitFile(tmp, out);

  // Mean over the benchmark's runs of frontiers found and recall at the time limit.
  std::map<std::string, std::pair<double, double>> per_run;  // frontiers, recall
  for (const auto& exp : bench.getRecordedExperimentData().planners) {
    double n = 0., rec = 0.;
    for (const auto& r : exp.runs) {
      n += std::stod(r.at("frontiers INTEGER"));
      rec += std::stod(r.at("frontier recall REAL"));
    }
    const double k = std::max<std::size_t>(1, exp.runs.size());
    std::string name = exp.name;  // the Benchmark prefixes "geometric_"
    const std::string prefix = "geometric_";
    if (name.rfind(prefix, 0) == 0) name = name.substr(prefix.size());
    per_run[name] = {n / k, rec / k};
  }

  // --- table ----------------------------------------------------------------------------------
  std::cout << "map " << map_file << ": " << map->width() << " x " << map->height() << " cells at "
            << res << " m; explored within " << fixed(known_radius, 2) << " m of ("
            << fixed(start.x(), 2) << ", " << fixed(start.y(), 2)
            << "): " << map->count(m2::Cell::Free) << " free cells, " << clusters.size()
            << " frontier clusters (" << goal->frontierCells().size() << " cells)\n"
            << "range " << range << " m, " << runs << " run(s), " << time
            << " s per benchmark run, seed " << seed << "; recall: a cluster counts when a detected"
            << " point's cell centre lies within " << recall_radius << " m (2 cells) of one of its"
            << " cells\n\n";
  auto mean = [](const std::vector<double>& v) {
    return v.empty() ? -1.
                     : std::accumulate(v.begin(), v.end(), 0.) / static_cast<double>(v.size());
  };
  std::cout << std::left << std::setw(24) << "planner" << std::right << std::setw(11) << "ext/s"
            << std::setw(11) << "insert/s" << std::setw(12) << "first [ms]";
  for (double t : kCheckpoints) std::cout << std::setw(9) << "R@" + fixed(1e3 * t, 0) + "ms";
  std::cout << std::setw(11) << "frontiers" << std::setw(9) << "R@limit"
            << "\n";
  auto row = [&](const std::string& name, const DetectorFigures* f) {
    std::cout << std::left << std::setw(24) << name << std::right;
    if (f != nullptr) {
      std::cout << std::setw(11) << fixed(f->iterations_per_s, 0) << std::setw(11)
                << (f->insertions_per_s > 0. ? fixed(f->insertions_per_s, 0) : std::string("-"))
                << std::setw(12)
                << (f->first_found > 0 ? fixed(1e3 * f->first_frontier_s, 3) : std::string("none"));
      for (double r : f->recall) std::cout << std::setw(9) << fixed(r, 3);
    } else {
      const double m = mean(first_times[name]);
      std::cout << std::setw(11) << "-" << std::setw(11) << "-" << std::setw(12)
                << (m >= 0. ? fixed(1e3 * m, 3) : std::string("none"));
      for (int k = 0; k < kCheckpointCount; ++k) std::cout << std::setw(9) << "-";
    }
    std::cout << std::setw(11) << fixed(per_run[name].first, 1) << std::setw(9)
              << fixed(per_run[name].second, 3) << "\n";
  };
  for (const auto& [name, f] : figures) row(name, &f);
  row("RRT", nullptr);
  row("RRTConnect", nullptr);
  std::cout << "\n(iter/s, insert/s, first and R@ms: plain C++ API, mean of " << runs
            << " run(s); first for RRT/RRTConnect = their solve time in the benchmark; frontiers "
               "and R@limit: benchmark runs of "
            << time << " s, RRT/RRTConnect stop at their first solution)\n"
            << "validity checker: raster " << fixed(ns_raster, 1) << " ns/check, OcTree "
            << fixed(ns_octree, 1) << " ns/check, OcTree/raster time ratio "
            << fixed(ns_octree / ns_raster, 2) << " (default backend: "
            << (of::kDefaultBackend == of::CheckerBackend::Raster ? "raster" : "OcTree") << ")\n"
            << "wrote " << out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "ompl_frontier_benchmark: " << e.what() << "\n";
    return 1;
  }
}
