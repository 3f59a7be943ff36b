// Exploration for a robot whose map frame is not placed in the merged map yet (unknown initial
// pose, no accepted estimate): the nearest frontier of its own map, goals in its own map frame,
// so that its map grows until the merger can place it (stand-alone frontier exploration, as
// explore_lite does on each robot of a map-merging fleet). Without it such a robot stands still,
// and a map the merger cannot place (a robot in one of several identical rooms) never grows.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Parameters (PipelineParams::solo, validated there as pipeline.solo_*).
struct SoloParams {
  bool enabled{true};             ///< pipeline.solo_exploration
  int min_frontier_cells{8};      ///< a frontier cluster needs this many cells (8-connected)
  double goal_timeout{30.};       ///< [s] a goal not reached by then is given up and blacklisted
  double blacklist_radius{0.5};   ///< [m] targets this close to a failed goal are skipped
  double min_goal_distance{0.5};  ///< [m] targets this close to the robot are skipped
};

/// Frontier targets of a map: its frontier clusters of at least `min_cells` cells
/// (ompl_frontier::extractFrontiers: free cells with an unknown 8-neighbour, 8-connected), each as
/// its cell centre nearest to `from` [m, map frame], nearest first.
std::vector<Eigen::Vector2d> frontierTargets(const map2d::Map2D& map, const Eigen::Vector2d& from,
                                             int min_cells);

/// \brief One goal at a time per robot, chosen in the robot's own map frame.
class SoloExplorer {
 public:
  SoloExplorer(const SoloParams& params, std::size_t robots);

  /// One step for robot `i`, not placed, at `position` [m] in its map frame, with its navigator's
  /// `status` (reported at `status_stamp` [s]) at time `now` [s]: the goal to send now (map
  /// frame), or nullopt to keep the current one (or when no target is left).
  std::optional<Eigen::Vector2d> step(std::size_t i, const map2d::Map2D& own,
                                      const Eigen::Vector2d& position, GoalStatus status,
                                      double status_stamp, double now);
  /// Robot `i` has a solo goal in flight.
  bool active(std::size_t i) const { return robots_.at(i).has_goal; }
  /// Robot `i` was placed: the pipeline's strategy takes over (its next goal replaces this one).
  void release(std::size_t i) { robots_.at(i).has_goal = false; }
  /// Goals sent so far, over all robots.
  std::size_t goalsSent() const { return sent_; }

 private:
  struct Robot {
    bool has_goal{false};
    Eigen::Vector2d goal{0., 0.};
    double sent_at{-1.};
    std::vector<Eigen::Vector2d> blacklist;  ///< failed goals [m, map frame]
  };
  SoloParams params_;
  std::vector<Robot> robots_;
  std::size_t sent_{0};
};

}  // namespace tmrrt::assigner
