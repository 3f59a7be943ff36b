// Helpers of the assigner tests: small maps and robot states.
#pragma once

#include <memory>
#include <random>
#include <string>

#include <Eigen/Core>

#include "tmrrt/assigner/strategy.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner::test {

using map2d::Cell;

/// A w x h map of `fill`, resolution `res` [m], origin (0, 0).
inline std::shared_ptr<map2d::Map2D> makeMap(int w, int h, double res, Cell fill) {
  map2d::GridInfo info;
  info.width = w;
  info.height = h;
  info.resolution = res;
  return std::make_shared<map2d::Map2D>(info, fill);
}

/// Set the cells whose centres lie in [x0, x1) x [y0, y1) [m].
inline void fillRect(map2d::Map2D& m, double x0, double y0, double x1, double y1, Cell c) {
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) {
      const Eigen::Vector2d p = m.cellToWorld(x, y);
      if (p.x() >= x0 && p.x() < x1 && p.y() >= y0 && p.y() < y1) m.set(x, y, c);
    }
  }
}

/// A 10 x 6 m map at 0.05 m: a room [1, 9] x [1, 5] m mapped free, walls 1 cell thick around it,
/// the rest unknown.
inline std::shared_ptr<map2d::Map2D> roomMap() {
  auto m = makeMap(200, 120, 0.05, Cell::Unknown);
  fillRect(*m, 0.95, 0.95, 9.05, 5.05, Cell::Occupied);
  fillRect(*m, 1.0, 1.0, 9.0, 5.0, Cell::Free);
  return m;
}

/// A new map object equal to `m` (a robot's next map snapshot).
inline std::shared_ptr<map2d::Map2D> copyMap(const map2d::Map2D& m) {
  return std::make_shared<map2d::Map2D>(m);
}

inline RobotState idleRobot(double x, double y, const std::string& name = "robot") {
  RobotState r;
  r.name = name;
  r.pose.x = x;
  r.pose.y = y;
  return r;
}

/// A robot working on `goal` since `start` [s] (navigator ACTIVE, reported at `start`).
inline RobotState busyRobot(double x, double y, const Eigen::Vector2d& goal, double start,
                            double deadline = std::numeric_limits<double>::infinity()) {
  RobotState r = idleRobot(x, y);
  r.has_goal = true;
  r.goal = goal;
  r.goal_start = start;
  r.goal_deadline = deadline;
  r.status = GoalStatus::Active;
  r.status_stamp = start;
  return r;
}

inline Frontier frontier(double x, double y, double gain) {
  return {Eigen::Vector2d(x, y), gain};
}

/// Decisions of one type.
inline std::vector<Decision> ofType(const std::vector<Decision>& ds, Decision::Type t) {
  std::vector<Decision> out;
  for (const auto& d : ds) {
    if (d.type == t) out.push_back(d);
  }
  return out;
}

}  // namespace tmrrt::assigner::test
