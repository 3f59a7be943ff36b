#include "tmrrt/sim/path_query.h"

#include <algorithm>
#include <cmath>

#include "tmrrt/sim/grid_planner.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::sim {

PathQuery planPath(Costmap& costmap, const std::vector<Eigen::Vector2d>& robots,
                   double robot_radius, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                   double tolerance) {
  PathQuery q;
  if (!start.allFinite() || !goal.allFinite() || !std::isfinite(tolerance)) return q;
  costmap.refresh();
  const int s = costmap.planCellOf(start.x(), start.y());
  const int g = costmap.planCellOf(goal.x(), goal.y());
  if (s < 0 || g < 0) return q;  // off the map: the navigator rejects such goals too
  std::vector<int> cells;
  GridPlanner planner;
  costmap.pushTemporaryObstacles(robots, robot_radius);
  q.found = planner.plan(costmap, s, g, cells, std::max(0., tolerance) / costmap.planResolution());
  costmap.popTemporaryObstacles();
  if (!q.found || cells.empty()) {
    q.found = false;
    return q;
  }
  q.substituted = cells.back() != g;
  q.path.push_back(start);
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    double x, y;
    costmap.planCellCentre(cells[i], x, y);
    q.path.emplace_back(x, y);
  }
  Eigen::Vector2d end = goal;
  if (q.substituted) costmap.planCellCentre(cells.back(), end.x(), end.y());
  q.path.push_back(end);
  for (std::size_t i = 1; i < q.path.size(); ++i) q.length += (q.path[i] - q.path[i - 1]).norm();
  return q;
}

PathQuery Simulation::planPath(std::size_t robot, const Eigen::Vector2d& start,
                               const Eigen::Vector2d& goal, double tolerance) {
  SimRobot& r = *robots_.at(robot);
  // A plan from `start` puts the robot there: a robot remembered where its inflation covers the
  // start is not (the navigator leaves such a pocket by its escape; a query has no robot there).
  const double clear = 2. * config_.robot.radius + config_.navigator.inflation_margin;
  std::vector<Eigen::Vector2d> others;
  for (const auto& c : r.navigator.robotsInCostmap())
    if ((c - start).norm() >= clear) others.push_back(c);
  return sim::planPath(r.costmap, others, config_.robot.radius, start, goal, tolerance);
}

}  // namespace tmrrt::sim
