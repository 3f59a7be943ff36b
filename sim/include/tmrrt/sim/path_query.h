// A plan asked for from outside the navigator (a make_plan service): the robot's costmap and the
// navigator's planner, without touching the navigator's goal or path.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "tmrrt/sim/costmap.h"

namespace tmrrt::sim {

/// \brief The answer to a plan request.
struct PathQuery {
  bool found{false};
  /// Start, the planning-cell centres in between, then the goal (or, with a tolerance, the centre
  /// of the reachable cell that replaced it); map frame [m]. Empty when no plan exists.
  std::vector<Eigen::Vector2d> path;
  bool substituted{false};  ///< the goal was unreachable and replaced within the tolerance
  double length{0.};        ///< [m] along `path`
};

/// Plans from `start` to `goal` (map frame [m]) on `costmap` as the navigator plans: the same
/// planning costs, the other robots in its costmap (`robots`, centres [m], discs of
/// `robot_radius` [m]) avoided; with `tolerance` [m] > 0 an unreachable goal is replaced by the
/// reachable planning cell nearest to it within that distance. Refreshes the costmap first.
PathQuery planPath(Costmap& costmap, const std::vector<Eigen::Vector2d>& robots,
                   double robot_radius, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                   double tolerance);

}  // namespace tmrrt::sim
