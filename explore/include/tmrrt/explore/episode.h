// One exploration episode in the simulator: a Simulation (sim/) driven by an ExplorationSystem
// (assigner/) through the robot interface, with the pipeline cycling at exploration.cycle_rate on
// the simulated clock. Used by tmrrt_explore, the benchmarks and the end-to-end tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/leftover.h"
#include "tmrrt/sim/metrics.h"
#include "tmrrt/sim/scenario.h"

namespace tmrrt::explore {

/// \brief What to run.
struct EpisodeSpec {
  std::string map;       ///< map_server YAML path or a name in maps_dir
  std::string maps_dir;  ///< where map names are looked up
  std::size_t robots{3};
  std::string starts{"close"};  ///< start set of the map: close | far
  assigner::PipelineConfig config;
  sim::SimConfig sim;  ///< starts are filled from the map's start set
  std::uint64_t seed{1};
  std::string faults;        ///< fault schedule (see fault_schedule.h); "" = none
  std::string png;           ///< picture of the end of the episode ("" = none)
  std::string pipeline_png;  ///< the pipeline's view at the end (pipeline_render.h; "" = none)
  std::string aborts_csv;    ///< every aborted goal: time, robot, goal, cause ("" = none)
  std::string video;         ///< video of the episode ("" = none)
  double video_period{2.};   ///< [s] of simulated time per frame
};

/// \brief What an episode produced (the fields of summary.json's "runs").
/// \brief How one robot's map frame was placed in the merged map (known or estimated pose).
struct RobotPlacement {
  std::string
      source;  ///< octomap_merge::PoseSource at the end: known, reference, estimated, pending
  double merged_at_s{-1.};  ///< first time its map was in the merged map [s]; -1 = never
  /// Error of its final transform against the truth, at its final position [m] / [deg]; NaN
  /// while it is not placed. The merged frame is aligned to the truth on the first robot with a
  /// known pose or the reference robot (0 for known poses).
  double error_m{NAN}, error_deg{NAN};
};

struct EpisodeResult {
  std::uint64_t seed{0};
  sim::EpisodeMetrics metrics;
  bool completed{false};  ///< reached 99 % coverage
  bool stuck{false};      ///< hit the time cap without 99 % coverage
  double done_s{-1.};     ///< when the system declared itself done [s]
  std::size_t goals{0}, aborted{0}, timeouts{0};
  std::size_t invalid_left{0};  ///< invalid frontiers still listed at the end
  std::size_t livelocks{0};     ///< goal spots the livelock guard listed invalid
  std::size_t swept{0};         ///< frontiers the exhaustive sweep found that the detectors missed
  double wall_s{0.};            ///< wall-clock duration of the episode [s] (measured by the caller)
  std::vector<std::string> log;  ///< notable events (faults noticed, robots lost/recovered)
  std::vector<RobotPlacement> placements;  ///< one per robot
  double all_merged_s{-1.};  ///< first time every robot's map was in the merged map [s]; -1 = never
  Leftover leftover;         ///< what was left unexplored at the end, and why
  /// Why the run failed ("" = it ran; a failed run's figures are not measurements and the
  /// statistics leave it out).
  std::string error;

  /// The system declared itself done before coverage reached 99 %.
  bool endedEarly() const { return done_s >= 0. && !(metrics.t99 >= 0. && metrics.t99 <= done_s); }
};

/// Run one episode to the system's "done", to 99 % coverage when `stop_at_99` is set, or to the
/// time cap. `on_cycle` (optional) is called after every pipeline cycle.
EpisodeResult runEpisode(const EpisodeSpec& spec, bool stop_at_99 = false,
                         const std::function<void(double)>& on_cycle = nullptr);

/// Split a combined YAML configuration into the exploration part and the optional `sim:` section.
void splitConfig(const std::string& yaml, const std::string& file, assigner::PipelineConfig& config,
                 sim::SimConfig& sim);

}  // namespace tmrrt::explore
