// When a simulated episode is over and what it measured, for any exploration stack: the project's
// pipeline (exploration_status), a stack that publishes a done topic, or one that says nothing and
// is judged by coverage and the time limit alone.
#pragma once

#include <cstdint>
#include <string>

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include "tmrrt/explore/summary.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::plugins::sim {

/// \brief The end conditions and the outputs of an episode (tmrrt_sim_node's parameters).
struct JudgeParams {
  /// End once coverage reached 99 % and `settle` [s] more passed (tmrrt_explore --stop-at-99's
  /// rule, for stacks that never say they are done).
  bool stop_at_99{false};
  double settle{0.};          ///< [s, simulated]
  std::string done_topic;     ///< std_msgs/Bool: true ends the episode ("" = none)
  std::string result_file;    ///< tmrrt_explore's summary.json, one run ("" = none)
  std::string coverage_file;  ///< tmrrt_explore's coverage.csv ("" = none)
};

/// \brief Decides when the episode ends (the pipeline's exploration_status says done, a true on
/// done_topic, 99 % + settle with stop_at_99, or the simulation's time cap) and writes the result
/// from the simulator's own measurements: coverage, T_90 / T_99, distances, the coverage curve and
/// the goals its action servers received (countGoal), so a stack that reports nothing is measured
/// like the project's pipeline.
class EpisodeJudge {
 public:
  EpisodeJudge(ros::NodeHandle& nh, const JudgeParams& params, tmrrt::explore::BatchInfo info,
               std::uint64_t seed);

  /// A goal arrived at a robot's move_base action server.
  void countGoal() { ++goals_; }
  /// Why the episode is over ("pipeline done", "done topic", "99 % coverage",
  /// "time limit"), or "" while it goes on. Marks the simulation done when the stack said so.
  std::string over(tmrrt::sim::Simulation& sim);
  /// Write the result (and the curve); `wall_s` [s] is the episode's wall-clock duration.
  tmrrt::explore::EpisodeResult finish(const tmrrt::sim::Simulation& sim, const std::string& why,
                                       double wall_s) const;

 private:
  void onStatus(const std_msgs::String::ConstPtr& msg);
  void onDone(const std_msgs::Bool::ConstPtr& msg);

  JudgeParams params_;
  tmrrt::explore::BatchInfo info_;
  std::uint64_t seed_;
  ros::Subscriber status_sub_, done_sub_;
  std::size_t goals_{0}, timeouts_{0};
  bool pipeline_done_{false}, topic_done_{false};
  double done_time_{
      -1.};  ///< [s] reported by the pipeline (its done_time) or when the topic said so
};

}  // namespace tmrrt::plugins::sim
