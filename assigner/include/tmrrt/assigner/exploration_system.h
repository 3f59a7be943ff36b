// The TM-RRT exploration pipeline (Lau et al., IEEE RA-L 2022, Fig. 2) as one ROS-free class,
// driven only through a RobotInterface:
//
//   robots' maps -> merge (octomap_merge) -> cleanup -> global RRT detector on the cleaned merged
//   map + one local RRT detector per robot -> frontier filter (mean shift, drop rules) ->
//   assignment strategy (tmrrt | rrt | greedy | utility | coordinated) -> goals to the robots'
//   navigators.
//
// Time comes from RobotInterface::now() only; nothing reads a wall clock or a global, so the same
// object runs in the simulator (tmrrt_explore) and inside the ROS nodelets. The driver calls
// cycle() at exploration.cycle_rate; merging and detection run at their own rates within it
// (pipeline.merge_rate, pipeline.*_iterations_per_s), measured on the interface clock.
//
// Single-threaded: the detectors read the merger's cleaned map in place between merges.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/assigner/goal_progress.h"
#include "tmrrt/assigner/invalid_lifetimes.h"
#include "tmrrt/assigner/localisation_monitor.h"
#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/assigner/solo_explorer.h"
#include "tmrrt/assigner/strategy.h"
#include "tmrrt/assigner/termination.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::octomap_merge {
class MapMerger;
struct MergeResult;
}  // namespace tmrrt::octomap_merge
namespace tmrrt::ompl_frontier {
class RRTFrontier;
}

namespace tmrrt::assigner {

/// \brief Counters of one episode (what the metrics of the simulator report).
struct ExplorationCounters {
  std::size_t cycles{0};
  std::size_t merges{0};
  std::size_t goals_sent{0};
  std::size_t reassignments{0};       ///< busy robots given a new goal (interruption)
  std::size_t timeouts{0};            ///< goals given up because t_ge passed (or no progress)
  std::size_t navigator_failures{0};  ///< goals the navigator ABORTED / REJECTED / LOST
  std::size_t send_failures{0};       ///< goals that could not be sent (no navigator)
  std::size_t robots_lost{0};         ///< times a robot was declared lost
  std::size_t mislocalisations{0};    ///< ... of them because its map updates contradicted its map
  std::size_t robots_recovered{0};    ///< times a lost robot came back
  std::size_t solo_goals{0};          ///< goals of robots not placed yet (solo_explorer.h)
  std::size_t livelocks{0};  ///< goal spots listed invalid by the livelock guard (goal_progress.h)
  std::size_t swept_frontiers{0};  ///< frontiers the exhaustive sweep found the detectors missed
};

/// \brief What one cycle did (for logs and the ROS wrapper's topics).
struct CycleReport {
  double time{0.};           ///< [s]
  bool merged{false};        ///< a merge ran in this cycle
  std::size_t detected{0};   ///< frontier points detected in this cycle
  std::size_t frontiers{0};  ///< filtered frontiers
  std::vector<Decision> decisions;
  std::vector<std::size_t> left_out;  ///< robots not in the merged map
};

/// \brief Per-robot state of the pipeline, visible for logs, tests and markers.
struct RobotView {
  std::string name;
  bool lost{false};  ///< no fresh pose for pipeline.robot_timeout, no navigator, or mislocalised
  /// Its map updates contradict its map (LocalisationMonitor): the merger holds its last
  /// consistent map, its pose is unknown.
  bool mislocalised{false};
  std::optional<Pose2D> world_pose;  ///< [m, rad] merged frame; nullopt when unknown
  RobotState state;                  ///< as the strategy sees it
};

class ExplorationSystem {
 public:
  /// Builds the merger, detectors, filter and the strategy named by exploration.strategy.
  /// Throws ParamError on a bad configuration and std::invalid_argument on an unknown strategy.
  /// `seed` drives every random choice (detector sampling, robot shuffling).
  ExplorationSystem(RobotInterface& robots, const PipelineConfig& config, std::uint32_t seed);
  /// The same with a strategy object (e.g. loaded by pluginlib); configure() is called here.
  ExplorationSystem(RobotInterface& robots, const PipelineConfig& config, std::uint32_t seed,
                    std::unique_ptr<AssignmentStrategy> strategy);
  ~ExplorationSystem();
  ExplorationSystem(const ExplorationSystem&) = delete;
  ExplorationSystem& operator=(const ExplorationSystem&) = delete;

  /// One full cycle at robots.now(): the four stages below in order.
  CycleReport cycle();

  // --- the stages (public so that benchmarks can time them separately) -------------------------
  /// Read the robots' maps and poses, merge and clean up when merge_rate says so. Returns true if
  /// a merge ran.
  bool updateMaps(double now);
  /// Run the detectors for the iterations due since the last call; returns the points found.
  std::vector<Eigen::Vector2d> detect(double now);
  /// Cluster and filter the points; returns the filtered frontiers.
  const std::vector<Frontier>& filter(const std::vector<Eigen::Vector2d>& points, double now);
  /// Monitor and assign; executes the decisions on the robots.
  std::vector<Decision> assign(double now);

  /// The exploration is done: for exploration.settle_time, after the first merged map, no robot
  /// worked on a goal, the strategy had no frontier it could still assign
  /// (AssignmentStrategy::openFrontiers), and the exhaustive frontier sweep found no frontier the
  /// detectors had missed.
  bool done() const { return termination_.done(); }
  /// Time the system declared itself done [s]; < 0 while not done.
  double doneTime() const { return done_time_; }

  /// Restart: forget maps, trees, frontiers, invalid list and memories (ROS `reset` service).
  void reset();

  // --- views --------------------------------------------------------------------------------
  const PipelineConfig& config() const { return config_; }
  const AssignmentStrategy& strategy() const { return *strategy_; }
  const ExplorationCounters& counters() const { return counters_; }
  /// The merged map (world frame) and the cleaned one the detectors use (== merged without
  /// cleanup).
  const map2d::Map2D& mergedMap() const;
  const map2d::Map2D& cleanedMap() const;
  const octomap_merge::MergeResult& mergeResult() const;
  const octomap_merge::MapMerger& merger() const { return *merger_; }
  const LocalisationMonitor& localisationMonitor() const { return monitor_; }
  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  const std::vector<Eigen::Vector2d>& invalidFrontiers() const { return invalid_; }
  const std::vector<Eigen::Vector2d>& lastDetections() const { return last_detections_; }
  std::vector<RobotView> robots() const;
  const ompl_frontier::RRTFrontier* globalDetector() const { return global_.get(); }
  const ompl_frontier::RRTFrontier* localDetector(std::size_t i) const;
  /// Robot i's goal as sent, in the world frame; nullopt when it has none.
  std::optional<Eigen::Vector2d> currentGoal(std::size_t i) const;

 private:
  void configureStrategy(std::unique_ptr<AssignmentStrategy> strategy);
  void refreshRobots(double now);
  /// A frontier is held off only by an invalid entry that will expire (it will be tried again).
  bool frontierAwaitsRetry() const;
  /// Can a LiDAR still map something at p [m, world]? The unknown area it would see from p within
  /// exploration.info_radius, counting only cells 0.1 m deep in the unknown
  /// (visibleDeepUnknownArea), is at least filter.min_info_gain.
  bool explorable(const Eigen::Vector2d& p) const;
  /// Is a frontier cluster of the cleaned merged map left that one of `robots` can drive up to
  /// (through gaps of 0.3 m or more), with a cell where explorable() holds? Looked for at most
  /// every frontier_sweep_period. While there is none, and no busy robot's goal is explorable,
  /// nothing holds termination off.
  bool mappableFrontierLeft(double now, const std::vector<RobotState>& robots);
  /// pipeline.frontier_sweep_period: search the cleaned merged map for frontier clusters with no
  /// filtered frontier near them; one point of each that passes the filter's rules goes to the
  /// next filter update. Returns how many are waiting.
  std::size_t sweepForMissedFrontiers(double now);
  void execute(const std::vector<Decision>& decisions);
  /// Robots not placed in the merged map explore their own map (pipeline.solo.enabled).
  void exploreSolo(double now);
  std::shared_ptr<const map2d::Map2D> cleanedSnapshot() const;

  RobotInterface& robots_;
  PipelineConfig config_;
  std::uint32_t seed_;
  std::mt19937 rng_;
  std::unique_ptr<octomap_merge::MapMerger> merger_;
  std::unique_ptr<ompl_frontier::RRTFrontier> global_;
  std::vector<std::unique_ptr<ompl_frontier::RRTFrontier>> locals_;
  FrontierFilter filter_;
  std::unique_ptr<AssignmentStrategy> strategy_;

  std::vector<RobotState> states_;  ///< strategy bookkeeping, index = robot
  std::vector<bool> lost_;          ///< per robot
  std::vector<std::optional<Pose2D>> world_poses_;
  std::vector<const map2d::Map2D*> fed_maps_;  ///< map pointer last handed to the merger
  LocalisationMonitor monitor_;                ///< pipeline.relocalisation_*
  SoloExplorer solo_{SoloParams{}, 0};         ///< pipeline.solo_*
  std::vector<Frontier> frontiers_;
  std::vector<Eigen::Vector2d> invalid_;
  InvalidLifetimes lifetimes_;    ///< pipeline.invalid_ttl / invalid_retries of invalid_'s entries
  GoalProgressMonitor progress_;  ///< pipeline.livelock_*
  std::vector<Eigen::Vector2d> swept_;  ///< frontiers the last sweep found, for the next filter
  double last_sweep_{-1e300};           ///< [s]
  double mappable_checked_{-1e300};     ///< [s] when mappableFrontierLeft() last looked
  bool mappable_left_{true};            ///< what it found
  std::vector<Eigen::Vector2d> last_detections_;
  ExplorationCounters counters_;
  double last_merge_{-1e300};  ///< [s]
  double last_detect_{-1.};    ///< [s]
  double global_budget_{0.};   ///< fractional iterations carried over
  std::vector<double> local_budget_;
  bool have_map_{false};
  Termination termination_;
  double done_time_{-1.};
};

}  // namespace tmrrt::assigner
