// explore_lite (m-explore, Hörner 2016) run independently on every robot: greedy frontier
// exploration without coordination.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/frontier_search.h"
#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// \brief explore_lite on every robot ("greedy").
///
/// Each robot plans at planner_frequency, and at once after its goal SUCCEEDED or failed, on its
/// own map when RobotState::own_map is given (world frame), else on the merged map: frontiers by
/// searchFrontiers (BFS from the robot through free cells, size >= min_frontier_size), those on the
/// robot's blacklist dropped (within 5 cells per axis of a blacklisted goal), cost =
/// potential_scale
/// * min_distance - gain_scale * size, goal = the min-cost frontier's centroid (or, when that lies
/// off the frontier - a ring of frontier around the robot in an open hall - or next to an
/// obstacle, one of its cells: goalOf). The same goal
/// (exact equality, as explore_lite) is not re-sent; progress = the frontier's min_distance
/// decreasing; a goal without progress for progress_timeout is blacklisted and the robot re-plans;
/// a goal the navigator ABORTED (or REJECTED / LOST) is blacklisted. A frontier whose goal is
/// blacklisted is tried once more at its nearest clear cell (targetOf) before it is skipped.
/// Blacklists are per robot and never shared (no MarkInvalid decisions); the filter's frontiers are
/// not used. The pipeline's invalid list (input.invalid: its livelock guard, goal_progress.h) is
/// honoured like the blacklist: a frontier whose centroid is within invalid_distance of an entry is
/// skipped.
class GreedyStrategy : public AssignmentStrategy {
 public:
  GreedyStrategy() = default;
  std::string name() const override { return "greedy"; }
  void configure(const ExplorationParams& params) override;
  void reset() override;
  std::vector<Decision> assign(const AssignmentInput& input) override;
  /// frontierCount(): greedy's own frontiers (it ignores input.frontiers).
  std::size_t openFrontiers(const AssignmentInput&) const override { return frontierCount(); }
  /// False: greedy searches each robot's map itself, so the pipeline runs no RRT detector for it
  /// and its "done" does not wait for frontiers of the merged map that greedy never looks at.
  bool usesDetectedFrontiers() const override { return false; }

  /// The frontiers robot i found at its last planning, blacklisted ones removed.
  std::size_t frontierCount(std::size_t i) const;
  /// Sum of frontierCount over the robots (0: greedy has nothing left to explore).
  std::size_t frontierCount() const;
  const std::vector<Eigen::Vector2d>& blacklist(std::size_t i) const {
    return robots_.at(i).blacklist;
  }
  /// explore_lite's frontierCost [m-equivalent].
  double frontierCost(const GridFrontier& f) const;

 private:
  struct RobotMemory {
    std::vector<Eigen::Vector2d> blacklist;
    bool has_prev_goal{false};
    Eigen::Vector2d prev_goal{0., 0.};
    double prev_distance{std::numeric_limits<double>::infinity()};        ///< [m]
    double last_progress{0.};                                             ///< [s]
    double next_plan{-std::numeric_limits<double>::infinity()};           ///< [s]
    double handled_goal_start{-std::numeric_limits<double>::infinity()};  ///< result handled
    std::size_t frontiers{0};
  };
  bool onBlacklist(const RobotMemory& m, const Eigen::Vector2d& p, double resolution) const;
  /// The goal for frontier f: its centroid, or when that lies more than 1 m from every cell of f
  /// (a ring or a wide arc) or within 0.3 m of an occupied cell of `map`, the cell of f clear of
  /// obstacles and at least 1 m from the robot that is nearest to the robot's previous goal (to
  /// the robot, at first).
  Eigen::Vector2d goalOf(const GridFrontier& f, const Eigen::Vector2d& robot, const RobotMemory& m,
                         const map2d::Map2D& map) const;
  /// What to send for frontier f: goalOf, or when that (or f's centroid) is blacklisted f's cell
  /// nearest to the robot clear of obstacles; nullopt when that is blacklisted too.
  std::optional<Eigen::Vector2d> targetOf(const GridFrontier& f, const Eigen::Vector2d& robot,
                                          const RobotMemory& m, const map2d::Map2D& map) const;
  void plan(const AssignmentInput& input, std::size_t i, std::vector<Decision>& out);

  GreedyParams p_;
  double invalid_distance_{0.5};  ///< [m]
  std::vector<RobotMemory> robots_;
};

}  // namespace tmrrt::assigner
