// TM-RRT's goal assigner: Lau, Lim, Ngo, Tan, Koh, "Temporal Memory-based RRT Exploration"
// (IEEE RA-L 2022). Revenue with relative position (Eqs. 1-3), adaptive duration (Eqs. 4-5), the
// monitor of Algorithm 1 and the memory-based assigner of Algorithm 2.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/path_cost.h"
#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// \brief TM-RRT assignment strategy ("tmrrt").
///
/// monitor() (Algorithm 1), per robot with an open goal: now >= t_ge while the navigator still
/// works on it -> the goal goes to the invalid list and the goal is cancelled (robot idle); the
/// navigator reported ABORTED / REJECTED / LOST -> the goal goes to the invalid list and the robot
/// is released (idle).
///
/// assign() (Algorithm 2): robots in an order shuffled with input.rng. A busy robot is skipped
/// while it is within non_interrupt_time of its goal start, or when near_factor * h_rad < |x_r -
/// x_g'| <= far_factor * rp_dist. Otherwise its frontiers are ranked by R = lambda h I f - C
/// (descending) and the first that passes the three memory checks - not within invalid_distance of
/// an invalid point, not within own_history_radius of the robot's own goal history, not within
/// other_history_radius of another robot's history or current goal - is sent with t_ge = now + k
/// and added to the robot's history. f uses the other robots' current goals (an idle robot's goal
/// is its position) including goals assigned earlier in the same cycle; a frontier is given to at
/// most one robot per cycle. With tmrrt.memory: fallback (the default) an idle robot whose every
/// candidate the histories refuse takes the best one not on the invalid list, whose entries then
/// expire; tmrrt.memory: paper refuses them for good, as published.
class TmrrtStrategy : public AssignmentStrategy {
 public:
  TmrrtStrategy() = default;
  std::string name() const override { return "tmrrt"; }
  void configure(const ExplorationParams& params) override;
  void reset() override;
  std::vector<Decision> monitor(const AssignmentInput& input) override;
  std::vector<Decision> assign(const AssignmentInput& input) override;
  /// Frontiers that pass the memory checks for at least one robot: with the paper's memory a
  /// frontier in some robot's history is refused to everyone for the rest of the episode, so it
  /// must not hold off termination. With tmrrt.memory: fallback every frontier not on the
  /// invalid list.
  std::size_t openFrontiers(const AssignmentInput& input) const override;
  /// The paper's memory keeps its invalid entries for good.
  bool invalidEntriesExpire() const override { return p_.memory == TmrrtMemory::Fallback; }
  /// Remove the lost robot's open goal from its history (the other-memory check would refuse it
  /// to every other robot for the rest of the episode).
  void releaseRobot(std::size_t robot, const Eigen::Vector2d& goal) override;

  /// R of every frontier of `input` for robot `robot`, given the current goal of every robot
  /// (`goals[robot]` is ignored). -inf where C is infinite (unreachable in path mode).
  std::vector<double> revenues(const AssignmentInput& input, std::size_t robot,
                               const std::vector<Eigen::Vector2d>& goals);
  /// The three memory checks of Algorithm 2 for `candidate` and robot `robot`.
  bool passesMemory(const AssignmentInput& input, std::size_t robot,
                    const Eigen::Vector2d& candidate) const;
  /// Goal history per robot (the goals sent, oldest first).
  const std::vector<std::vector<Eigen::Vector2d>>& histories() const { return history_; }
  const TmrrtParams& params() const { return p_; }

 private:
  TmrrtParams p_;
  double invalid_distance_{0.5};  ///< [m]
  NavigationCost cost_;
  std::vector<std::vector<Eigen::Vector2d>> history_;
};

}  // namespace tmrrt::assigner
