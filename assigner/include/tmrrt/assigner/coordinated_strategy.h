// The project's own strategy ("coordinated"): every robot decided together, on path costs, for the
// frontier segments of the cleaned merged map and the unknown area a LiDAR would see there, with
// goals kept until they pay. Its equations and the reason for each ingredient: doc/assigner.md,
// "coordinated".
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/frontier_targets.h"
#include "tmrrt/assigner/path_cost.h"
#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// \brief The coordinated strategy ("coordinated").
///
/// Targets: frontierTargets() of the cleaned merged map (the filter's frontiers with frontiers:
/// detected) seeing at least min_gain, those near the invalid list dropped; U_t = visible unknown
/// area [m^2]. Every replan_period (and kIdleReplan after a robot became idle), for all robots with
/// a pose: C_rt = path length from robot r to t on the cleaned map (cost: euclidean, the straight
/// line) and S_rt = gain_weight U_t - C_rt (+ switch_margin when t is r's current target).
/// assignment: minpos (default) gives r the target where the fewest other robots are nearer by
/// path (its own target counted switch_margin nearer), ties to the highest S_rt; joint assigns the
/// best (r, t) pair, discounts U_t' <- U_t' (1 - P(|t - t'|)), P(d) = max(0, 1 - d / sensor_range),
/// and so on; independent gives each robot its best S_rt. A goal within 1 m of its target is not
/// re-sent; a busy robot whose target is gone and that gets none is cancelled. A goal the navigator
/// failed, reached with its target still there, or with no progress of its path cost for
/// progress_timeout, goes on the invalid list. Equations and reasons: doc/assigner.md.
class CoordinatedStrategy : public AssignmentStrategy {
 public:
  CoordinatedStrategy() = default;
  std::string name() const override { return "coordinated"; }
  void configure(const ExplorationParams& params) override;
  void reset() override;
  std::vector<Decision> monitor(const AssignmentInput& input) override;
  std::vector<Decision> assign(const AssignmentInput& input) override;
  /// The targets of the last re-plan that see at least min_gain, are not on the invalid list and
  /// some robot can reach.
  std::size_t openFrontiers(const AssignmentInput& input) const override;
  /// With frontiers: exhaustive it finds its targets in the map itself.
  bool usesDetectedFrontiers() const override {
    return p_.frontiers == CoordinatedFrontiers::Detected;
  }

  /// A target seeing at least min_gain lies within invalid_distance of `p`.
  std::optional<bool> frontierAt(const Eigen::Vector2d& p) const override;

  /// The targets of the last replan (world frame).
  const std::vector<FrontierTarget>& targets() const { return targets_; }

 private:
  struct Progress {
    double best_cost{std::numeric_limits<double>::infinity()};  ///< [m] to the goal so far
    double since{0.};                                           ///< [s] last improvement
    double goal_start{-1.};
  };
  /// Refresh targets_ for this input (exhaustive: from the map, cached per map revision).
  void refreshTargets(const AssignmentInput& input);
  /// Index of the target within `radius` of `goal`, or -1.
  int targetNear(const Eigen::Vector2d& goal, double radius) const;
  /// Within invalid_distance of an entry of the invalid list.
  bool isInvalid(const AssignmentInput& input, const Eigen::Vector2d& p) const;
  /// Progress of robot i's goal: its path cost now against the best so far.
  void trackProgress(const AssignmentInput& input, std::size_t i);
  double cost(const AssignmentInput& input, std::size_t robot, const Eigen::Vector2d& to);

  CoordinatedParams p_;
  double invalid_distance_{0.5};  ///< [m]
  NavigationCost cost_;
  std::vector<FrontierTarget> targets_;
  const map2d::Map2D* targets_map_{nullptr};  ///< map object and revision targets_ were made for
  std::uint64_t targets_revision_{0};
  double last_replan_{-std::numeric_limits<double>::infinity()};  ///< [s]
  std::vector<Progress> progress_;
  std::size_t open_{0};
};

}  // namespace tmrrt::assigner
