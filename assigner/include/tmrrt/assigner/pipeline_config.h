// The whole configuration of one exploration system: the decision logic (ExplorationParams), the
// map merger and cleanup (octomap_merge::MergeParams) and the pipeline's own rates and fault
// handling. One YAML file holds all three (config/sim.yaml): the sections `merge:` and `pipeline:`
// are read here, everything else by loadParams()'s rules. The ROS nodelets read the same keys from
// rosparam, so names, defaults and validation are identical by construction.
#pragma once

#include <string>

#include "tmrrt/assigner/params.h"
#include "tmrrt/assigner/solo_explorer.h"
#include "tmrrt/octomap_merge/params.h"

namespace tmrrt::assigner {

/// Where the robots' transforms to the merged frame come from.
enum class PoseMode {
  Known,     ///< RobotInterface::initialPose (the reference merger's init_pose parameters)
  Estimate,  ///< feature-based estimation by the merger, even when initial poses are known
};

/// \brief Rates and fault handling of the pipeline (ExplorationSystem).
struct PipelineParams {
  double merge_rate{4.0};  ///< map merges per second [Hz] (reference merger: 4)
  /// RRT iterations per second of the global detector [1/s] (reference: 100 Hz, one each).
  double global_iterations_per_s{100.0};
  double local_iterations_per_s{100.0};  ///< ... of each robot's local detector [1/s]
  PoseMode poses{PoseMode::Known};
  /// A robot whose pose has not been updated for this long [s] is treated as lost: skipped by
  /// the assigner, its goal released for the others, its map kept in the merge.
  double robot_timeout{5.0};
  /// An invalid frontier (a goal the navigator aborted) is forgotten after this long [s], so that
  /// a frontier that was unreachable only for a while (a robot in the doorway, a map still
  /// unresolved) can be assigned again. 0 = never (the paper: the invalid list only grows; so does
  /// TM-RRT's with tmrrt.memory: paper, whatever this says).
  double invalid_ttl{60.0};
  /// With invalid_ttl > 0: how many times a spot (within invalid_distance) is forgotten and tried
  /// again; each time it fails again its TTL doubles, after that many retries it stays invalid for
  /// good. While a frontier is held off only by an entry that will expire, the system is not done.
  int invalid_retries{1};
  /// Livelock guard (goal_progress.h): a goal spot (within invalid_distance) whose goals ended
  /// livelock_strikes times without the unknown area around it falling by livelock_min_progress
  /// (a share) goes on the invalid list. 0 strikes = off.
  int livelock_strikes{3};
  double livelock_min_progress{0.1};
  /// A goal whose robot has come no 0.5 m nearer to it (straight line) for this long [s] is
  /// cancelled, for every strategy (a strike on its spot unless the area there shrank): the
  /// navigator still drives, on a route that a drifting map closes and opens again. 0 = off.
  double livelock_approach_timeout{120.0};
  /// Before the system declares itself done (and while no frontier is open), the cleaned merged
  /// map is searched exhaustively for frontier clusters that the detectors and the filter have no
  /// frontier near, at most every frontier_sweep_period [s]; one point of each that passes the
  /// filter is handed to the filter. 0 = off.
  double frontier_sweep_period{1.0};
  /// Localisation-failure monitor (localisation_monitor.h, doc/assigner.md "Localisation
  /// failures"). Each new map of a robot is compared with its map of relocalisation_window
  /// earlier: at least relocalisation_contradictions flips (occupied <-> free) with no wall within
  /// relocalisation_wall_margin, of which no pose correction of up to relocalisation_max_yaw about
  /// the robot and relocalisation_max_shift explains relocalisation_min_explained, declare the
  /// robot lost: its goal is cancelled and released, and the merger holds its newest map at least
  /// relocalisation_rollback older than that update instead of the new ones. It is taken back
  /// once its map passes the same test against the held one on every update for
  /// relocalisation_recover_time.
  bool relocalisation_check{true};
  double relocalisation_window{3.0};         ///< [s], >= 0
  int relocalisation_contradictions{50};     ///< [cells], >= 1
  double relocalisation_wall_margin{0.1};    ///< [m], in [0, 1]
  double relocalisation_max_yaw{0.3};        ///< [rad], in [0, 1]
  double relocalisation_max_shift{0.4};      ///< [m], in [0, 2]
  double relocalisation_min_explained{0.5};  ///< share of the flips, in [0, 1]
  /// When fewer than relocalisation_min_near of the flips are next to a wall without correction,
  /// the correction must explain relocalisation_min_explained_far; both in [0, 1].
  double relocalisation_min_near{0.1};
  double relocalisation_min_explained_far{0.7};
  double relocalisation_rollback{3.0};       ///< [s], >= 0
  double relocalisation_recover_time{10.0};  ///< [s], >= 0
  /// Solo exploration (solo_explorer.h): a robot whose map frame is not placed in the merged map
  /// (poses: estimate, no accepted estimate yet) drives to the nearest frontier of its own map
  /// (clusters of >= solo_min_frontier_cells, farther than solo_min_goal_distance, not within
  /// solo_blacklist_radius of a goal it failed or did not reach in solo_goal_timeout), so that its
  /// map grows until it can be placed. Never used with known poses.
  /// Keys pipeline.solo_exploration (enabled), solo_min_frontier_cells (>= 1), solo_goal_timeout
  /// (> 0 s), solo_blacklist_radius and solo_min_goal_distance (in [0, 5] m).
  SoloParams solo;

  void validate() const;  ///< throws ParamError naming the key ("pipeline.merge_rate")
};

/// \brief Everything one exploration system reads.
struct PipelineConfig {
  ExplorationParams exploration;
  octomap_merge::MergeParams merge;
  PipelineParams pipeline;
};

/// Parse YAML text; unknown keys, wrong types and out-of-range values throw ParamError naming the
/// key (and `file`).
PipelineConfig pipelineConfigFromYamlString(const std::string& yaml, const std::string& file = "");
/// Load a YAML file (ParamError with the file name when it cannot be read or parsed).
PipelineConfig loadPipelineConfig(const std::string& path);
/// Apply one override "key=value" (dotted key, e.g. "tmrrt.rp_dist=13") to YAML text; throws
/// ParamError when the override is not of that form.
std::string applyOverride(const std::string& yaml, const std::string& assignment);

}  // namespace tmrrt::assigner
