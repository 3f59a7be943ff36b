// Per-episode figures of a simulation.
#pragma once

#include <string>
#include <vector>

namespace tmrrt::sim {

/// \brief Episode metrics. Times are simulated seconds; -1 when the event did not happen.
struct EpisodeMetrics {
  double time{0.};  ///< simulated time so far [s]
  /// Share of the explorable area some robot's LiDAR swept (CoverageTracker) [0, 1].
  double coverage{0.};
  double seen_coverage{0.};   ///< union coverage of every cell a reachable pose sees [0, 1]
  double t90{-1.}, t99{-1.};  ///< first time coverage reached 90 % / 99 % [s]
  double done_time{-1.};      ///< when the exploration system declared itself done [s]
  std::vector<double> robot_coverage;  ///< each robot's own coverage
  std::vector<double> distance;        ///< per robot [m]
  double total_distance{0.};           ///< [m]
  /// Explorable cells observed by more than one robot, over those observed by any:
  /// sum of the robots' observed cells / observed cells - 1, in [0, robots - 1].
  double overlap{0.};
  std::size_t goals_sent{0}, goals_succeeded{0}, goals_aborted{0}, goals_rejected{0},
      goals_preempted{0};
  std::size_t goals_timed_out{0};  ///< reported by the exploration system
  /// Of goals_aborted: no plan for the planner's patience / no progress; the rest are faults.
  std::size_t goals_aborted_no_plan{0}, goals_aborted_no_progress{0};
  bool stuck{false};  ///< time cap reached without 99 %
  std::size_t observable_cells{0};
  std::size_t seen_cells{0};   ///< cells some reachable pose sees (>= observable_cells)
  double lower_bound{0.};      ///< [s] earliest time every observable cell could be seen
  double t99_over_bound{-1.};  ///< T_99 / lower_bound, -1 without T_99
  std::vector<std::pair<double, double>> coverage_curve;  ///< (time [s], coverage) samples

  /// One JSON object (no curve unless `with_curve`).
  std::string toJson(bool with_curve = false) const;
};

}  // namespace tmrrt::sim
